#pragma once
/// StepSensing: one step of DESIGN.md §1 up to the Observation — the robot executes an action in
/// Simbody while the sensors take a frame every sensor period and at its end.

#include <functional>
#include <vector>

#include "engine/config/config.h"
#include "engine/sensors/sensor_frame.h"
#include "engine/sim/robot.h"
#include "engine/world/world.h"

namespace sar::experiment {

/// What the learner sees after a step.
struct Observation {
  Pose2 pose;                                ///< base pose at the end of the step
  sim::Bumps bumps;                          ///< arcs pressed during the step
  sensors::LaserScan scan;                   ///< the last frame's scan
  std::vector<double> sectors;               ///< its sector means (config.scan.sectors)
  std::vector<sensors::TagDetection> tags;   ///< tags seen in any frame of the step (latest sighting)
  std::vector<int> pairs;                    ///< pairs with both tags in one frame, ascending
  int frames = 0;                            ///< Kinect frames taken during the step
};

/// Called with every frame of a step, in order, for the cost-map and displays: before step()
/// returns, though not necessarily before Simbody has gone past the frame's time.
using FrameCallback = std::function<void(const sensors::SensorFrame&)>;

/// Couples a robot with a sensor backend; both must outlive it.
class StepSensing {
 public:
  StepSensing(sim::Robot& robot, sensors::Sensors& sensors, const Config& config);

  /// Executes action, sensing along the way, and fills out. When the physics diverges it collects
  /// the frames still pending and rethrows sim::PhysicsDiverged; out is then incomplete.
  sim::ActionResult step(sim::Action action, Observation& out, const FrameCallback& on_frame = {});
  /// One frame at the robot's current pose (the start of an episode).
  void observe(Observation& out, const FrameCallback& on_frame = {});
  /// The backend it senses with.
  sensors::Sensors& sensors() const { return sensors_; }

 private:
  void begin(Observation& out);
  /// Submits a frame at pose; collects the previous one once two are pending, so the backend
  /// works on the newer frame while the older one is merged and Simbody goes on.
  void take_frame(const Pose2& pose, Observation& out, const FrameCallback& on_frame);
  /// Collects the oldest pending frame and merges it into out.
  void collect(Observation& out, const FrameCallback& on_frame);
  void finish(Observation& out, const FrameCallback& on_frame);

  sim::Robot& robot_;
  sensors::Sensors& sensors_;
  int sectors_;
  int pending_ = 0;  ///< frames submitted to sensors_ and not yet collected
  sensors::SensorFrame frame_;
};

}  // namespace sar::experiment
