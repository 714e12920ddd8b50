#pragma once
/// GeometricSensors: the fast backend — the same SensorFrame from exact 2D ray casting and a tag
/// visibility model matched to the detector, with no rendering at all.

#include <cstdint>
#include <optional>

#include "engine/config/config.h"
#include "engine/sensors/kinect_noise.h"
#include "engine/sensors/sensor_frame.h"
#include "engine/sensors/tag_visibility.h"
#include "engine/world/ray_cast.h"
#include "engine/world/world.h"

namespace sar::sensors {

/// Ray-cast scan (one beam per image column, the Kinect's depth and range limits applied as the
/// rendered pipeline does) and the tags the detector is expected to decode: the Visible ones and
/// the Borderline ones the decision rule accepts (tag_visibility.h).
class GeometricSensors : public Sensors {
 public:
  /// noise_seed is used when config.kinect.noise is on.
  GeometricSensors(const world::World& world, const CameraModel& camera, const Config& config,
                   std::uint64_t noise_seed);

  void capture(const Pose2& pose, SensorFrame& frame) override;
  const char* name() const override { return "geometric"; }
  std::string random_state() const override { return noise_state(noise_); }
  void restore_random_state(const std::string& state) override {
    restore_noise_state(noise_, state);
  }

  /// The visibility thresholds in use (detector-matched minimum size, the default bands).
  const TagVisibilityParams& visibility() const { return visibility_; }
  /// The rule that decides Borderline tags (detector-matched minimum size).
  const TagDecisionParams& decision() const { return decision_; }

 private:
  void detect_tags(const Pose2& pose, std::vector<TagDetection>& out) const;

  const world::World& world_;
  CameraModel camera_;
  ScanConfig scan_config_;
  ScanGeometry scan_;
  world::RayCaster caster_;
  TagVisibilityParams visibility_;
  TagDecisionParams decision_;
  std::optional<KinectNoise> noise_;
  std::vector<double> cos_, sin_;  ///< of each beam's bearing, computed once
};

}  // namespace sar::sensors
