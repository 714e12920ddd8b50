#pragma once
/// SensorStack: the sensor backend a run chose (--sensors, or the GUI's switch), with the GL
/// context it needs.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "app/common/render_session.h"
#include "app/common/scene.h"
#include "engine/sensors/rendered_sensors.h"
#include "engine/sensors/sensor_frame.h"

namespace sar::app {

/// The backend ("rendered" or "geometric") and the seed of its Kinect noise.
struct SimOptions {
  std::string sensors = "rendered";
  std::uint64_t seed = 1;
};

/// The sensors of a scene; the headless GL context exists only for the rendered backend.
class SensorStack {
 public:
  /// Builds the chosen backend; scene must outlive the stack.
  SensorStack(const Scene& scene, const SimOptions& options);

  sensors::Sensors& sensors() { return *sensors_; }
  /// The last rendered Kinect frame, or nullptr for the geometric backend.
  const sensors::RgbdFrame* last_frame() const;
  /// The Kinect's valid depth range, for colour-mapping saved frames.
  const sensors::CameraModel* camera() const { return render_ ? &render_->camera() : nullptr; }

 private:
  std::optional<RenderSession> render_;
  std::shared_ptr<const sensors::DetectionRates> rates_;  ///< the geometric backend's
  std::unique_ptr<sensors::Sensors> sensors_;
  const sensors::RenderedSensors* rendered_ = nullptr;
};

}  // namespace sar::app
