#include "engine/sensors/geometric_sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/stage_clock.h"

namespace sar::sensors {

GeometricSensors::GeometricSensors(const world::World& world, const CameraModel& camera,
                                   const Config& config, std::uint64_t noise_seed)
    : world_(world),
      camera_(camera),
      scan_config_(config.scan),
      scan_(camera, config.scan),
      caster_(world) {
  visibility_.min_side_px = min_side_px_for(config.detector);
  decision_ = decision_params_for(config.detector);
  if (config.kinect.noise) noise_.emplace(noise_seed);
  LaserScan scan;
  scan_.init(scan);
  for (const double bearing : scan.bearings) {
    cos_.push_back(std::cos(bearing));
    sin_.push_back(std::sin(bearing));
  }
}

void GeometricSensors::capture(const Pose2& pose, SensorFrame& frame) {
  const StageScope scan_stage(Stage::Scan);
  frame.pose = pose;
  LaserScan& scan = frame.scan;
  if (scan.ranges.size() != static_cast<std::size_t>(scan_.beams())) scan_.init(scan);
  const Eigen::Isometry3d cam = camera_.world_from_optical(pose);
  const Eigen::Vector2d origin = cam.translation().head<2>();
  const Eigen::Vector2d forward = cam.linear().col(2).head<2>().normalized();
  const Eigen::Vector2d left(-forward.y(), forward.x());
  const double far = scan_config_.range_max + 1.0;
  for (int i = 0; i < scan_.beams(); ++i) {
    const double c = cos_[static_cast<std::size_t>(i)], s = sin_[static_cast<std::size_t>(i)];
    const Eigen::Vector2d dir = c * forward + s * left;
    float range = std::numeric_limits<float>::infinity();
    if (const auto hit = caster_.cast(origin, dir, far)) {
      // The Kinect measures z along the optical axis and limits it; the scan limits r.
      float z = static_cast<float>(hit->distance * c);
      if (noise_) z = noise_->perturb(z);
      const double zd = static_cast<double>(z), r = zd / c;
      if (zd < camera_.depth_min || r < scan_config_.range_min)
        range = -std::numeric_limits<float>::infinity();  // blind zone (REP 117)
      else if (zd <= camera_.depth_max && r <= scan_config_.range_max)
        range = static_cast<float>(r);
    }
    scan.ranges[static_cast<std::size_t>(i)] = range;
  }
  const StageScope tag_stage(Stage::Detect);
  detect_tags(pose, frame.tags);
  pairs_in_view(frame.tags, world_, frame.pairs);
}

void GeometricSensors::detect_tags(const Pose2& pose, std::vector<TagDetection>& out) const {
  out.clear();
  const Eigen::Isometry3d optical_from_world = camera_.world_from_optical(pose).inverse();
  for (const world::Tag& tag : world_.tags) {
    if (!expect_decoded(inspect_tag(world_, camera_, pose, tag, visibility_), decision_)) continue;
    TagDetection d;
    d.id = tag.id;
    d.pair = tag.pair;
    d.role = tag.role;
    d.position_optical = optical_from_world * tag.center;
    d.distance = d.position_optical.norm();
    d.bearing = std::atan2(-d.position_optical.x(), d.position_optical.z());
    d.center_px = *camera_.project(pose, tag.center);
    // Black-square corners in apriltag's order: bottom-left, bottom-right, top-right, top-left.
    const auto printed = tag.corners();  // TL, TR, BR, BL
    const int order[4] = {3, 2, 1, 0};
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d c =
          tag.center + 0.8 * (printed[static_cast<std::size_t>(order[k])] - tag.center);
      d.corners_px[static_cast<std::size_t>(k)] = *camera_.project(pose, c);
    }
    d.decision_margin = std::numeric_limits<double>::quiet_NaN();
    out.push_back(d);
  }
  std::sort(out.begin(), out.end(),
            [](const TagDetection& a, const TagDetection& b) { return a.id < b.id; });
}

}  // namespace sar::sensors
