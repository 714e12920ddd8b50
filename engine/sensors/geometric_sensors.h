#pragma once
/// GeometricSensors: the fast backend — the same SensorFrame from exact 2D ray casting and a tag
/// visibility model matched to the detector, with no rendering at all.

#include <cstdint>
#include <optional>

#include "engine/config/config.h"
#include "engine/sensors/detection_faults.h"
#include "engine/sensors/detection_rates.h"
#include "engine/sensors/kinect_noise.h"
#include "engine/sensors/sensor_frame.h"
#include "engine/sensors/tag_visibility.h"
#include "engine/world/ray_cast.h"
#include "engine/world/world.h"

namespace sar::sensors {

/// Ray-cast scan (one beam per image column, the Kinect's depth and range limits applied as the
/// rendered pipeline does) and the tags the detector is expected to decode: the Visible ones and
/// the Borderline ones the decision rule accepts (tag_visibility.h). With kinect.rgb at a level
/// other than clean, each of those is detected with the rate the rendered detector was measured
/// to have at its distance, angle and the base's motion (detection_rates.h), divided by the
/// clean camera's rate there when that is at least 0.2 (the rule already stands for the clean
/// camera's misses); then the detection faults (detection_faults.h).
class GeometricSensors : public Sensors {
 public:
  /// noise_seed seeds the Kinect noise, the detection draws and the faults. rates (not owned,
  /// must outlive this) is required when kinect.rgb's level is not clean; throws
  /// sar::InputError when it is missing or lacks the level.
  GeometricSensors(const world::World& world, const CameraModel& camera, const Config& config,
                   std::uint64_t noise_seed, const DetectionRates* rates = nullptr);

  void capture(const Pose2& pose, SensorFrame& frame) override;
  const char* name() const override { return "geometric"; }
  std::string random_state() const override;
  void restore_random_state(const std::string& state) override;

  /// The visibility thresholds in use (detector-matched minimum size, the default bands).
  const TagVisibilityParams& visibility() const { return visibility_; }
  /// The rule that decides Borderline tags (detector-matched minimum size).
  const TagDecisionParams& decision() const { return decision_; }

 private:
  void detect_tags(const Pose2& pose, std::vector<TagDetection>& out);

  const world::World& world_;
  CameraModel camera_;
  ScanConfig scan_config_;
  ScanGeometry scan_;
  world::RayCaster caster_;
  TagVisibilityParams visibility_;
  TagDecisionParams decision_;
  std::optional<KinectNoise> noise_;
  std::vector<double> cos_, sin_;          ///< of each beam's bearing, computed once
  const DetectionRates* rates_ = nullptr;  ///< drawn from when the level is not clean
  bool clean_measured_ = false;            ///< rates_ has the clean level too
  /// Below this clean rate the level's rate is used as it is (too few clean detections to
  /// condition on).
  static constexpr double kMinCleanRate = 0.2;
  std::string level_;
  std::uint64_t draw_seed_;
  std::uint64_t frames_ = 0;  ///< frames whose detections were drawn from rates_
  DetectionFaults faults_;
};

}  // namespace sar::sensors
