#pragma once
/// StepSensing: the act-and-sense stage of a step — the robot executes an action in Simbody while
/// the sensors take a frame every sensor period and at its end; the frames are kept, in order,
/// for the stages after it (the cost-map, displays).

#include <functional>
#include <span>
#include <vector>

#include "engine/config/config.h"
#include "engine/sensors/observation.h"
#include "engine/sensors/sensor_frame.h"
#include "engine/sim/robot.h"
#include "engine/world/world.h"

namespace sar::experiment {

/// Takes each frame of a step as soon as it is collected, while the backend may already draw the
/// next one (the episode runner's cost-map update).
using FrameSink = std::function<void(const sensors::SensorFrame&)>;

/// Couples a robot with a sensor backend; both must outlive it.
class StepSensing {
 public:
  StepSensing(sim::Robot& robot, sensors::Sensors& sensors, const Config& config);

  /// Executes action, sensing along the way, and fills out; each frame goes to sink once it is
  /// collected, and frames() holds them all afterwards. When the physics diverges it collects the
  /// frames still pending (not given to sink) and rethrows sim::PhysicsDiverged; out and frames()
  /// are then incomplete.
  sim::ActionResult step(sim::Action action, sensors::Observation& out, const FrameSink& sink = {});
  /// One frame at the robot's current pose (the start of an episode).
  void observe(sensors::Observation& out, const FrameSink& sink = {});
  /// The frames the last step() or observe() took, in order.
  std::span<const sensors::SensorFrame> frames() const {
    return {frames_.data(), static_cast<std::size_t>(taken_)};
  }
  /// The backend it senses with.
  sensors::Sensors& sensors() const { return sensors_; }

 private:
  void begin(sensors::Observation& out);
  /// Submits a frame at pose; collects the previous one once two are pending, so the backend
  /// works on the newer frame while the older one is merged and Simbody goes on.
  void take_frame(const Pose2& pose, sensors::Observation& out, const FrameSink& sink);
  /// Collects the oldest pending frame, merges it into out and hands it to sink.
  void collect(sensors::Observation& out, const FrameSink& sink);
  void finish(sensors::Observation& out, const FrameSink& sink);

  sim::Robot& robot_;
  sensors::Sensors& sensors_;
  int sectors_;
  Eigen::Vector2d mount_;  ///< the optical centre in the base frame (kinect.mount_x, mount_y)
  int pending_ = 0;        ///< frames submitted to sensors_ and not yet collected
  int taken_ = 0;          ///< frames collected this step: frames_[0 .. taken_)
  std::vector<sensors::SensorFrame> frames_;  ///< reused, so their buffers are too
  sensors::SensorFrame dropped_;              ///< where frames of a diverged step go
};

}  // namespace sar::experiment
