#include "engine/sensors/geometric_sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/counter_rng.h"
#include "engine/core/error.h"
#include "engine/core/stage_clock.h"
#include "engine/sensors/camera_effects.h"

namespace sar::sensors {

GeometricSensors::GeometricSensors(const world::World& world, const CameraModel& camera,
                                   const Config& config, std::uint64_t noise_seed,
                                   const DetectionRates* rates)
    : world_(world),
      camera_(camera),
      scan_config_(config.scan),
      scan_(camera, config.scan),
      caster_(world),
      level_(config.kinect_rgb.level),
      draw_seed_(splitmix64(noise_seed ^ 0xD7A3D7A3ull)),
      faults_(config.detection, world, camera, noise_seed) {
  if (!resolve_rgb_effects(config.kinect_rgb).clean()) {
    if (rates == nullptr)
      throw InputError("kinect.rgb.level " + level_ +
                       ": the geometric backend needs the measured detection rates (sar "
                       "calibrate detector)");
    if (!rates->has_level(level_))
      throw InputError(rates->source() + ": level '" + level_ +
                       "' was not measured (sar calibrate detector --levels)");
    rates_ = rates;
    clean_measured_ = rates->has_level("clean");
  }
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
  faults_.finish(frame);
}

std::string GeometricSensors::random_state() const {
  return SensorStreams{noise_state(noise_), rates_ ? counter_state(draw_seed_, frames_) : "",
                       faults_.active() ? faults_.state() : ""}
      .join();
}

void GeometricSensors::restore_random_state(const std::string& state) {
  const SensorStreams s = SensorStreams::split(state);
  if (s.camera.empty() != (rates_ == nullptr))
    throw InputError("sensors: the saved state's detection draws do not fit kinect.rgb here");
  if (s.faults.empty() == faults_.active())
    throw InputError("sensors: the saved state's detection faults do not fit the config here");
  std::uint64_t key = draw_seed_, frames = 0;
  if (rates_ && !parse_counter_state(s.camera, key, frames))
    throw InputError("sensors: '" + s.camera + "' is not a detection draw state");
  DetectionFaults faults = faults_;
  if (faults_.active()) faults.restore(s.faults);
  restore_noise_state(noise_, s.noise);
  draw_seed_ = key;
  frames_ = frames;
  faults_ = faults;
}

void GeometricSensors::detect_tags(const Pose2& pose, std::vector<TagDetection>& out) {
  out.clear();
  const Eigen::Isometry3d optical_from_world = camera_.world_from_optical(pose).inverse();
  const std::uint64_t frame = rates_ ? frames_++ : 0;
  const MotionKind motion = motion_kind(this->motion());
  for (const world::Tag& tag : world_.tags) {
    const TagViewDetail detail = inspect_tag(world_, camera_, pose, tag, visibility_);
    if (!expect_decoded(detail, decision_)) continue;
    if (rates_) {
      // Decoded with the rendered detector's measured rate, one draw per tag and frame. The
      // decision rule above stands for the clean camera, so where the table measured clean
      // frames too the draw is the level's rate given a clean detection.
      double p = rates_->rate(level_, motion, detail.distance, detail.facing_angle, tag.size);
      if (clean_measured_) {
        const double clean =
            rates_->rate("clean", motion, detail.distance, detail.facing_angle, tag.size);
        if (clean > kMinCleanRate) p = std::min(1.0, p / clean);
      }
      if (counter_uniform(draw_seed_, frame * 1024 + static_cast<std::uint64_t>(tag.id)) >= p)
        continue;
    }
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
