#pragma once
/// StepSensing: the act-and-sense stage of a step — the robot executes an action in Simbody while
/// the sensors take a frame every sensor period and at its end; the frames are kept, in order,
/// for the stages after it (the cost-map, displays).

#include <span>
#include <vector>

#include "engine/config/config.h"
#include "engine/sensors/observation.h"
#include "engine/sensors/sensor_frame.h"
#include "engine/sim/robot.h"
#include "engine/world/world.h"

namespace sar::experiment {

/// Couples a robot with a sensor backend; both must outlive it.
class StepSensing {
 public:
  StepSensing(sim::Robot& robot, sensors::Sensors& sensors, const Config& config);

  /// Executes action, sensing along the way, and fills out; frames() holds the step's frames.
  /// When the physics diverges it collects the frames still pending and rethrows
  /// sim::PhysicsDiverged; out and frames() are then incomplete.
  sim::ActionResult step(sim::Action action, sensors::Observation& out);
  /// One frame at the robot's current pose (the start of an episode).
  void observe(sensors::Observation& out);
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
  void take_frame(const Pose2& pose, sensors::Observation& out);
  /// Collects the oldest pending frame and merges it into out.
  void collect(sensors::Observation& out);
  void finish(sensors::Observation& out);

  sim::Robot& robot_;
  sensors::Sensors& sensors_;
  int sectors_;
  int pending_ = 0;  ///< frames submitted to sensors_ and not yet collected
  int taken_ = 0;    ///< frames collected this step: frames_[0 .. taken_)
  std::vector<sensors::SensorFrame> frames_;  ///< reused, so their buffers are too
  sensors::SensorFrame dropped_;              ///< where frames of a diverged step go
};

}  // namespace sar::experiment
