#pragma once
/// RenderedSensors: the default backend — Kinect frames from an RgbdSource (OpenGL in render/),
/// depth -> scan as depthimage_to_laserscan, apriltag on the RGB image.

#include <cstdint>
#include <optional>

#include "engine/config/config.h"
#include "engine/sensors/kinect_noise.h"
#include "engine/sensors/rgbd_source.h"
#include "engine/sensors/sensor_frame.h"
#include "engine/world/world.h"

namespace sar::sensors {

/// Sensing from rendered frames; the RgbdSource (not owned) must outlive it.
class RenderedSensors : public Sensors {
 public:
  /// noise_seed is used when config.kinect.noise is on.
  RenderedSensors(RgbdSource& source, const world::World& world, const CameraModel& camera,
                  const Config& config, std::uint64_t noise_seed);

  void capture(const Pose2& pose, SensorFrame& frame) override;
  const char* name() const override { return "rendered"; }

  /// The last rendered frame (after noise), for display and PNG output.
  const RgbdFrame& last_frame() const { return rgbd_; }

 private:
  RgbdSource& source_;
  const world::World& world_;
  CameraModel camera_;
  ScanGeometry scan_;
  TagDetector detector_;
  std::optional<KinectNoise> noise_;
  RgbdFrame rgbd_;
};

}  // namespace sar::sensors
