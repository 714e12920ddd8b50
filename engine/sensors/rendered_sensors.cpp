#include "engine/sensors/rendered_sensors.h"

#include <algorithm>

namespace sar::sensors {

RenderedSensors::RenderedSensors(RgbdSource& source, const world::World& world,
                                 const CameraModel& camera, const Config& config,
                                 std::uint64_t noise_seed)
    : source_(source), world_(world), camera_(camera), scan_(camera, config.scan),
      detector_(config.detector) {
  if (config.kinect.noise) noise_.emplace(noise_seed);
}

void RenderedSensors::capture(const Pose2& pose, SensorFrame& frame) {
  source_.capture(pose, rgbd_);
  if (noise_) noise_->apply(rgbd_.depth);
  frame.pose = pose;
  scan_.from_depth(rgbd_, frame.scan);
  detector_.detect(rgbd_, camera_, world_, frame.tags);
  std::sort(frame.tags.begin(), frame.tags.end(),
            [](const TagDetection& a, const TagDetection& b) { return a.id < b.id; });
  frame.pairs = pairs_in_view(frame.tags, world_);
}

}  // namespace sar::sensors
