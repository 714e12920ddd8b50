#pragma once
/// TagDetector: finds the world's tag36h11 AprilTags in a Kinect RGB frame, with their poses.
///
/// Wraps the apriltag C library; apriltag types stay in the .cpp. Conventions of the output:
/// - Pixel coordinates are CameraModel's (OpenCV's): (0, 0) is the centre of the top-left pixel,
///   x right, y down. apriltag itself puts pixel centres at +0.5; the detector shifts its output
///   by -0.5 and gives the pose estimate the principal point in apriltag's coordinates. On a
///   sharp synthetic edge the corners still come out about 0.125 px up-left of the true edge
///   (a known bias of apriltag's edge refinement, AprilRobotics/apriltag#334).
/// - corners_px are the corners of the black square (8 of the 10 printed cells), in apriltag's
///   order: counter-clockwise in the tag's own frame, which on the upright tag seen in the
///   (y-down) image is bottom-left, bottom-right, top-right, top-left — i.e. they turn
///   clockwise on screen. World's Tag::corners() order (TL, TR, BR, BL) is
///   corners_px[3], [2], [1], [0].
/// - The pose comes from apriltag's estimate_tag_pose algorithm (tag_pose.h: the same steps on
///   Eigen matrices) with tagsize = Tag::black_size() of the world's tag with that id;
///   position_optical is the tag centre in the optical frame (z forward, x right, y down),
///   distance its norm, bearing atan2(-x, z) (left positive, as the laser scan).
/// Detections are dropped when their hamming distance exceeds max_hamming, when the id is not
/// a tag of the world, and when the estimated distance exceeds max_distance (the sensing range
/// the geometric sensor applies too, so both backends see the same tags).

#include <array>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "engine/config/config.h"
#include "engine/sensors/camera_model.h"
#include "engine/sensors/rgbd_source.h"
#include "engine/sensors/tag_regions.h"
#include "engine/world/world.h"

namespace sar::sensors {

/// Corrected bits accepted by default: 2 lets through too many false decodes (apriltag's note).
inline constexpr int kDefaultMaxHamming = 1;
/// Tag sensing range, m: the paper's 5 m Kinect range, shared with TagVisibilityParams so the
/// rendered and geometric sensors agree (the detector itself finds 0.4 m tags beyond 10 m).
inline constexpr double kTagMaxDistance = 5.0;

/// One world tag found in an image.
struct TagDetection {
  int id = -1;    ///< tag36h11 id
  int pair = -1;  ///< index into World::pairs, -1 when the tag is unpaired
  world::TagRole role = world::TagRole::Feature;  ///< its half of the pair
  Eigen::Vector2d center_px{0.0, 0.0};            ///< projected centre (homography), pixels
  /// Black-square corners, apriltag order (above); zero until set (Eigen leaves a vector's
  /// value-initialisation undefined).
  std::array<Eigen::Vector2d, 4> corners_px{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                            Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  double distance = 0.0;  ///< m, optical centre to tag centre, from the pose
  double bearing = 0.0;   ///< rad, left positive: atan2(-x, z) in the optical frame
  Eigen::Vector3d position_optical{0.0, 0.0, 0.0};  ///< tag centre in the optical frame, m
  double decision_margin = 0.0;                     ///< apriltag's mean bit contrast of the decode
  int hamming = 0;                                  ///< bits corrected
  /// The tag's centre on the floor plane in world coordinates, estimated from position_optical
  /// and the pose the frame was taken from (experiment/step_sensing.h sets it; NaN until then).
  Eigen::Vector2d floor_position{std::numeric_limits<double>::quiet_NaN(),
                                 std::numeric_limits<double>::quiet_NaN()};
  /// False when a fault made it (a false positive, or a tag reported by another id;
  /// detection_faults.h): the tag with this id is not where it is reported.
  bool genuine = true;
};

/// Acceptance limits applied after decoding.
struct TagDetectorLimits {
  int max_hamming = kDefaultMaxHamming;   ///< drop decodes that corrected more bits
  double max_distance = kTagMaxDistance;  ///< m, drop tags estimated farther (infinity: none)
};

/// The AprilTag detector of one sensor; owns apriltag's detector, family and a grey buffer.
class TagDetector {
 public:
  /// Creates the detector; throws sar::Error for a family other than tag36h11.
  explicit TagDetector(const DetectorConfig& config = {}, const TagDetectorLimits& limits = {});
  /// Destroys the apriltag detector and family.
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;
  /// Moves the apriltag objects; the moved-from detector must not be used.
  TagDetector(TagDetector&&) noexcept;
  /// Moves the apriltag objects; the moved-from detector must not be used.
  TagDetector& operator=(TagDetector&&) noexcept;

  /// The world tags visible in frame's RGB image, in apriltag's order.
  std::vector<TagDetection> detect(const RgbdFrame& frame, const CameraModel& camera,
                                   const world::World& world);
  /// As detect(), into out (cleared first) to reuse its storage.
  void detect(const RgbdFrame& frame, const CameraModel& camera, const world::World& world,
              std::vector<TagDetection>& out);
  /// As detect(), searching only where a tag of the world can be for a base at `base`
  /// (tag_regions.h): the regions around the tags that face the camera within range, or
  /// nothing when there are none. The frame must be the one drawn at `base`.
  void detect(const RgbdFrame& frame, const CameraModel& camera, const world::World& world,
              const Pose2& base, std::vector<TagDetection>& out);
  /// As detect() at `base`, in regions made by regions() for that base (a source that draws
  /// only the regions needs them before the frame exists). Only the regions' grey is read.
  void detect(const RgbdFrame& frame, const CameraModel& camera, const world::World& world,
              const TagRegions& regions, std::vector<TagDetection>& out);
  /// Where detect() at `base` searches: tag_regions() with the detector's range and its
  /// decimation grid; out is reused.
  void regions(const CameraModel& camera, const Pose2& base, const world::World& world,
               TagRegions& out) const;
  /// The limits it applies.
  const TagDetectorLimits& limits() const;

 private:
  /// Searches the regions, or the whole frame when regions is null or says so.
  void detect_in(const TagRegions* regions, const RgbdFrame& frame, const CameraModel& camera,
                 const world::World& world, std::vector<TagDetection>& out);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Indices of the world's pairs with both tags among the detections, ascending.
std::vector<int> pairs_in_view(const std::vector<TagDetection>& detections,
                               const world::World& world);
/// As pairs_in_view(), into out (cleared first) to reuse its storage.
void pairs_in_view(const std::vector<TagDetection>& detections, const world::World& world,
                   std::vector<int>& out);

}  // namespace sar::sensors
