#pragma once
/// Robot: the TurtleBot 2 as a Simbody multibody system, driven through discrete actions.
/// (C++17-clean and Simbody-free: the Simbody model lives behind a pimpl in robot.cpp.)

#include <array>
#include <functional>
#include <memory>

#include "engine/config/config.h"
#include "engine/core/error.h"
#include "engine/core/pose2.h"
#include "engine/sim/action.h"
#include "engine/sim/bumps.h"
#include "engine/sim/drive_command.h"
#include "engine/world/world.h"

namespace sar::sim {

/// What executing one action did.
struct ActionResult {
  Action action = Action::Forward;
  double distance = 0.0;   ///< m travelled by the base centre (path length)
  double turned = 0.0;     ///< rad, signed yaw change (left positive)
  double sim_time = 0.0;   ///< s of simulated time the action took
  Bumps bumped;            ///< arcs pressed at any moment of the action
  bool timed_out = false;  ///< the controller gave up before reaching the target
  Pose2 end_pose;          ///< where the base came to rest
};

/// Everything that decides how the robot moves on from a moment between actions: the Simbody
/// state, the drive command held outside it, and the integrator's next step size (the only memory
/// RK3 carries from one internal step to the next). Restoring it continues bit for bit.
struct RobotState {
  std::array<double, 3> q{};  ///< yaw (unwrapped, rad), x, y (m)
  std::array<double, 3> u{};  ///< yaw rate (rad/s), x and y velocity (m/s, ground frame)
  double time = 0.0;          ///< s of simulated time since reset()
  DriveCommand command;       ///< what the drive tracks
  double step_size = 0.0;     ///< s, the integrator's predicted next step
};

/// The physics diverged during an action: Simbody's integrator could not advance (its
/// Integrator::StepFailed), the state became non-finite or implausibly fast (over 10 m/s or
/// 50 rad/s), or the base centre ended up inside an obstacle or outside the world (tunnelling).
/// The robot's state means nothing afterwards: reset() it. It is a warning and an episode reset,
/// not an abort (EpisodeRunner::step; docs/architecture.md §12).
class PhysicsDiverged : public RuntimeFailure {
 public:
  using RuntimeFailure::RuntimeFailure;
};

/// Called with the base pose and the simulated time at every Kinect frame of an action.
using SensorCallback = std::function<void(const Pose2& pose, double sim_time)>;

/// The base on a planar mobilizer with mass and inertia of a TurtleBot 2, compliant contact
/// against every obstacle of the world, and a differential-drive force tracking (v, omega) with
/// no lateral slip. The pose always comes from the Simbody state. One Robot per episode runner:
/// reset() starts a new episode without rebuilding the system.
class Robot {
 public:
  /// Builds the Simbody system for world (kept by reference: must outlive the Robot) and config.
  Robot(const world::World& world, const Config& config);
  ~Robot();
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  /// Puts the base at rest at pose, sim time 0.
  void reset(const Pose2& pose);
  /// The base pose from the Simbody state.
  Pose2 pose() const;
  /// Simulated seconds since reset().
  double time() const;
  /// Base velocity in its own frame: forward (m/s), lateral (m/s), yaw rate (rad/s).
  Eigen::Vector3d velocity() const;
  /// Bumper arcs whose contact force exceeds sim.bump_force right now.
  Bumps bumps() const;
  /// Total contact force on the base right now (N, world frame, floor plane).
  Eigen::Vector2d contact_force() const;

  /// The state between actions, for a checkpoint.
  RobotState state() const;
  /// Continues from a state(); throws sar::Error when it holds a non-finite number or a step size
  /// that is not positive.
  void restore(const RobotState& state);

  /// Runs the action closed-loop in sim time until it is done, a bumper is pressed, or it times
  /// out. on_sensor (optional) is called every sim.sensor_period and once at the end. Throws
  /// PhysicsDiverged when the physics diverges.
  ActionResult execute(Action action, const SensorCallback& on_sensor = {});

  /// Low level, for teleoperation and tests: hold a (v, omega) command for dt seconds. Throws
  /// PhysicsDiverged when the physics diverges.
  void drive(double v, double omega, double dt);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sar::sim
