#include "engine/sensors/tag_detector.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <utility>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/common/image_u8.h>
#include <apriltag/common/matd.h>
#include <apriltag/tag36h11.h>
}

#include "engine/core/error.h"
#include "engine/sensors/tag_pose.h"

namespace sar::sensors {
namespace {

/// apriltag's pixel (0, 0) spans [0, 1)^2, OpenCV's and CameraModel's is centred on (0, 0).
constexpr double kApriltagPixelOffset = 0.5;

}  // namespace

struct TagDetector::Impl {
  apriltag_family_t* family = nullptr;
  apriltag_detector_t* detector = nullptr;
  TagDetectorLimits limits;
  std::vector<std::uint8_t> grey;  ///< reused between frames; resized only when the size changes
  TagRegions regions;              ///< reused between frames

  Impl(const DetectorConfig& config, const TagDetectorLimits& l) : limits(l) {
    if (config.family != "tag36h11")
      throw LogicError("detector: family '" + config.family + "' is not supported (only tag36h11)");
    if (config.decimate < 1.0) throw LogicError("detector: decimate must be >= 1");
    if (config.threads < 1) throw LogicError("detector: threads must be >= 1");
    family = tag36h11_create();
    detector = apriltag_detector_create();
    // The decode table only needs the bits we accept; apriltag supports up to 3.
    const int bits = std::clamp(limits.max_hamming, 0, 3);
    apriltag_detector_add_family_bits(detector, family, bits);
    detector->quad_decimate = static_cast<float>(config.decimate);
    detector->quad_sigma = static_cast<float>(config.sigma);
    detector->nthreads = config.threads;
    detector->refine_edges = config.refine_edges ? 1 : 0;
    detector->debug = 0;
  }

  ~Impl() {
    apriltag_detector_destroy(detector);
    tag36h11_destroy(family);
  }

  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  /// Converts the frame's RGB to the reused grey buffer (OpenCV's BT.601 weights).
  void to_grey(const RgbdFrame& frame) {
    assert(frame.rgb.size() == static_cast<std::size_t>(frame.width) * frame.height * 3);
    grey.resize(static_cast<std::size_t>(frame.width) * frame.height);
    // cv::Mat only wraps the buffers; cvtColor writes in place since dst has the right shape.
    const cv::Mat rgb(frame.height, frame.width, CV_8UC3,
                      const_cast<std::uint8_t*>(frame.rgb.data()));
    cv::Mat dst(frame.height, frame.width, CV_8UC1, grey.data());
    cv::cvtColor(rgb, dst, cv::COLOR_RGB2GRAY);
  }

  /// Moves a detection found in a sub-image whose top-left pixel is (x0, y0) of the frame into
  /// the frame's coordinates: its centre, corners and homography (the pose is estimated from
  /// both), as if the full frame had been searched.
  static void shift(apriltag_detection_t* det, int x0, int y0) {
    const double dx = x0, dy = y0;
    det->c[0] += dx;
    det->c[1] += dy;
    for (auto& p : det->p) {
      p[0] += dx;
      p[1] += dy;
    }
    for (int col = 0; col < 3; ++col) {
      const double w = MATD_EL(det->H, 2, col);
      MATD_EL(det->H, 0, col) += dx * w;
      MATD_EL(det->H, 1, col) += dy * w;
    }
  }

  /// Searches one sub-image [x0, x0 + w) x [y0, y0 + h) of the grey frame, appending what it
  /// finds in frame coordinates.
  void search(std::uint8_t* pixels, int stride, int x0, int y0, int w, int h,
              const CameraModel& camera, const world::World& world,
              std::vector<TagDetection>& out) {
    image_u8_t image{w, h, stride, pixels + static_cast<std::ptrdiff_t>(y0) * stride + x0};
    zarray_t* detections = apriltag_detector_detect(detector, &image);
    for (int i = 0; i < zarray_size(detections); ++i) {
      apriltag_detection_t* det = nullptr;
      zarray_get(detections, i, &det);
      if (x0 != 0 || y0 != 0) shift(det, x0, y0);
      TagDetection d;
      if (convert(det, camera, world, d)) out.push_back(d);
    }
    apriltag_detections_destroy(detections);
  }

  /// Fills one detection from apriltag's, estimating the pose; false when it is to be dropped.
  bool convert(apriltag_detection_t* det, const CameraModel& camera, const world::World& world,
               TagDetection& out) const {
    if (det->hamming > limits.max_hamming) return false;
    const world::Tag* tag = world.find_tag(det->id);
    if (tag == nullptr) return false;
    // apriltag puts pixel centres at +0.5 (AprilRobotics/apriltag#121); the pose must use the
    // principal point in its coordinates, the output is shifted to CameraModel's.
    const Intrinsics& in = camera.intrinsics;
    TagPoseInput input;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) input.H(r, c) = MATD_EL(det->H, r, c);
    for (int i = 0; i < 4; ++i) {
      input.corners[i][0] = det->p[i][0];
      input.corners[i][1] = det->p[i][1];
    }
    input.tag_size = tag->black_size();
    input.fx = in.fx;
    input.fy = in.fy;
    input.cx = in.cx + kApriltagPixelOffset;
    input.cy = in.cy + kApriltagPixelOffset;
    const Eigen::Vector3d t = estimate_tag_pose(input).t;
    if (!(t.norm() <= limits.max_distance)) return false;

    out.id = det->id;
    out.pair = tag->pair;
    out.role = tag->role;
    const Eigen::Vector2d offset(kApriltagPixelOffset, kApriltagPixelOffset);
    out.center_px = Eigen::Vector2d(det->c[0], det->c[1]) - offset;
    for (std::size_t i = 0; i < 4; ++i)
      out.corners_px[i] = Eigen::Vector2d(det->p[i][0], det->p[i][1]) - offset;
    out.position_optical = t;
    out.distance = t.norm();
    out.bearing = std::atan2(-t.x(), t.z());
    out.decision_margin = static_cast<double>(det->decision_margin);
    out.hamming = det->hamming;
    return true;
  }
};

TagDetector::TagDetector(const DetectorConfig& config, const TagDetectorLimits& limits)
    : impl_(std::make_unique<Impl>(config, limits)) {}

TagDetector::~TagDetector() = default;
TagDetector::TagDetector(TagDetector&&) noexcept = default;
TagDetector& TagDetector::operator=(TagDetector&&) noexcept = default;

const TagDetectorLimits& TagDetector::limits() const { return impl_->limits; }

std::vector<TagDetection> TagDetector::detect(const RgbdFrame& frame, const CameraModel& camera,
                                              const world::World& world) {
  std::vector<TagDetection> out;
  detect(frame, camera, world, out);
  return out;
}

void TagDetector::detect(const RgbdFrame& frame, const CameraModel& camera,
                         const world::World& world, std::vector<TagDetection>& out) {
  detect_in(nullptr, frame, camera, world, out);
}

void TagDetector::detect(const RgbdFrame& frame, const CameraModel& camera,
                         const world::World& world, const Pose2& base,
                         std::vector<TagDetection>& out) {
  regions(camera, base, world, impl_->regions);
  detect_in(&impl_->regions, frame, camera, world, out);
}

void TagDetector::detect(const RgbdFrame& frame, const CameraModel& camera,
                         const world::World& world, const TagRegions& regions,
                         std::vector<TagDetection>& out) {
  detect_in(&regions, frame, camera, world, out);
}

void TagDetector::regions(const CameraModel& camera, const Pose2& base, const world::World& world,
                          TagRegions& out) const {
  TagRegionParams params;
  params.max_distance = impl_->limits.max_distance;
  // The thresholding tiles are 4 decimated pixels: regions on that grid see what the full
  // frame's tiles see.
  params.align = 4 * std::max(1, static_cast<int>(std::lround(impl_->detector->quad_decimate)));
  tag_regions(camera, base, world, params, out);
}

void TagDetector::detect_in(const TagRegions* regions, const RgbdFrame& frame,
                            const CameraModel& camera, const world::World& world,
                            std::vector<TagDetection>& out) {
  out.clear();
  if (frame.width <= 0 || frame.height <= 0) return;
  if (regions && !regions->full_frame && regions->regions.empty()) return;  // no tag in view
  // A source that made the grey image already (render/'s Kinect) saves the conversion.
  const bool has_grey = frame.grey.size() == static_cast<std::size_t>(frame.width) * frame.height;
  if (!has_grey) impl_->to_grey(frame);
  auto* pixels = const_cast<std::uint8_t*>(has_grey ? frame.grey.data() : impl_->grey.data());
  if (!regions || regions->full_frame) {
    impl_->search(pixels, frame.width, 0, 0, frame.width, frame.height, camera, world, out);
    return;
  }
  for (const PixelRect& r : regions->regions) {
    const int x1 = std::min(r.x1, frame.width), y1 = std::min(r.y1, frame.height);
    if (x1 > r.x0 && y1 > r.y0)
      impl_->search(pixels, frame.width, r.x0, r.y0, x1 - r.x0, y1 - r.y0, camera, world, out);
  }
}

std::vector<int> pairs_in_view(const std::vector<TagDetection>& detections,
                               const world::World& world) {
  std::vector<int> pairs;
  pairs_in_view(detections, world, pairs);
  return pairs;
}

void pairs_in_view(const std::vector<TagDetection>& detections, const world::World& world,
                   std::vector<int>& out) {
  const auto seen = [&](int id) {
    return std::any_of(detections.begin(), detections.end(),
                       [id](const TagDetection& d) { return d.id == id; });
  };
  out.clear();
  for (std::size_t p = 0; p < world.pairs.size(); ++p)
    if (seen(world.pairs[p].feature_id) && seen(world.pairs[p].target_id))
      out.push_back(static_cast<int>(p));
}

}  // namespace sar::sensors
