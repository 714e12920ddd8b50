#include "app/cli/sensing.h"

#include "engine/sensors/geometric_sensors.h"
#include "engine/sensors/rendered_sensors.h"

namespace sar::cli {

void add_sim_options(CLI::App& app, SimOptions& options) {
  app.add_option("--sensors", options.sensors, "Sensor backend")
      ->check(CLI::IsMember({"rendered", "geometric"}))
      ->capture_default_str();
  app.add_option("--seed", options.seed, "Random seed (Kinect noise, policies)")->capture_default_str();
}

SensorStack::SensorStack(const Scene& scene, const SimOptions& options) {
  if (options.sensors == "rendered") {
    render_.emplace(scene);
    auto rendered = std::make_unique<sensors::RenderedSensors>(render_->kinect_source(), scene.world,
                                                               render_->camera(), scene.config, options.seed);
    rendered_ = rendered.get();
    sensors_ = std::move(rendered);
  } else {
    sensors_ = std::make_unique<sensors::GeometricSensors>(
        scene.world, sensors::CameraModel::from_config(scene.config.kinect), scene.config, options.seed);
  }
}

const sensors::RgbdFrame* SensorStack::last_frame() const {
  return rendered_ != nullptr ? &rendered_->last_frame() : nullptr;
}

}  // namespace sar::cli
