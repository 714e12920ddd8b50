#include "app/common/sensor_stack.h"

#include "engine/sensors/geometric_sensors.h"
#include "engine/sensors/rendered_sensors.h"

namespace sar::app {

SensorStack::SensorStack(const Scene& scene, const SimOptions& options) {
  if (options.sensors == "rendered") {
    render_.emplace(scene);
    auto rendered = std::make_unique<sensors::RenderedSensors>(
        render_->kinect_source(), scene.world, render_->camera(), scene.config, options.seed);
    rendered_ = rendered.get();
    sensors_ = std::move(rendered);
  } else {
    rates_ = detection_rates_for(scene.config);
    sensors_ = std::make_unique<sensors::GeometricSensors>(
        scene.world, sensors::CameraModel::from_config(scene.config.kinect), scene.config,
        options.seed, rates_.get());
  }
}

const sensors::RgbdFrame* SensorStack::last_frame() const {
  return rendered_ != nullptr ? &rendered_->last_frame() : nullptr;
}

}  // namespace sar::app
