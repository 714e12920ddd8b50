#pragma once
/// DriveCommand: the (v, omega) the drive tracks, held outside the Simbody State (Simbody-free,
/// so a robot's snapshot can carry it).

namespace sar::sim {

/// The commanded body velocity, a first-order hold: it moves linearly from (v0, omega0) at t0 to
/// (v1, omega1) at t1 and stays there, so the wheel forces stay continuous in time (like the
/// Kobuki's velocity smoother). A command that jumps every control period costs RK3 about one
/// rejected step per jump; ramped, almost none. The force reads it, the State does not hold it:
/// whoever changes it calls integrator.reinitialize(Stage::Dynamics, false)
/// (docs/architecture.md §14).
struct DriveCommand {
  double t0 = 0.0, t1 = 0.0;          ///< s, the ramp
  double v0 = 0.0, v1 = 0.0;          ///< m/s forward, at t0 and from t1 on
  double omega0 = 0.0, omega1 = 0.0;  ///< rad/s (left positive), at t0 and from t1 on

  /// The commanded forward speed and yaw rate at time t.
  void at(double t, double& v, double& omega) const {
    const double span = t1 - t0;
    const double a = t >= t1 || span <= 0.0 ? 1.0 : (t <= t0 ? 0.0 : (t - t0) / span);
    v = v0 + a * (v1 - v0);
    omega = omega0 + a * (omega1 - omega0);
  }
  /// Ramps from the command in force at `now` to (v, omega), reached at `until`.
  void ramp_to(double now, double until, double v, double omega) {
    at(now, v0, omega0);
    t0 = now;
    t1 = until;
    v1 = v;
    omega1 = omega;
  }
  /// Holds (v, omega) from now on: a jump, unless it equals the command in force.
  void hold(double v, double omega) {
    t0 = t1 = 0.0;
    v0 = v1 = v;
    omega0 = omega1 = omega;
  }
};

}  // namespace sar::sim
