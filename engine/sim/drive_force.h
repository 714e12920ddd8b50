#pragma once
/// DriveForce: the Kobuki's differential drive as a Simbody Force::Custom that tracks a commanded
/// (v, omega) held outside the State, with traction-limited wheels and no lateral slip.
/// Includes Simbody: only engine/sim translation units may include it.

#include "engine/sim/simbody.h"

namespace sar::sim {

/// The commanded body velocity, a first-order hold: it moves linearly from (v0, omega0) at t0 to
/// (v1, omega1) at t1 and stays there, so the wheel forces stay continuous in time (like the
/// Kobuki's velocity smoother). A command that jumps every control period costs RK3 about one
/// rejected step per jump; ramped, almost none. The force reads it, the State does not hold it:
/// whoever changes it calls integrator.reinitialize(Stage::Dynamics, false) (DESIGN.md §10).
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

/// Gains and limits of the drive.
struct DriveParams {
  double mass = 6.0;              ///< kg
  double yaw_inertia = 0.093;     ///< kg m^2 about the vertical axis
  double max_wheel_force = 17.7;  ///< N per wheel: traction m g / 2
  double wheel_base = 0.23;       ///< m between the wheels (Kobuki)
  double speed_gain = 20.0;       ///< 1/s: forward force = m gain (v_cmd - v)
  double turn_gain = 20.0;        ///< 1/s: yaw torque = I gain (omega_cmd - omega)
  double lateral_gain = 100.0;    ///< 1/s: lateral force = -m gain v_lateral (wheels do not skid)
};

/// Forward force and yaw torque of two wheel servos, each wheel's floor force saturated at its
/// share of traction m g (both scaled together, so a wheel slips against a wall rather than
/// pushing without limit), plus a stiff lateral damping that stands in for rolling without side
/// slip (Simbody's NoSlip1D fails when the base is wedged, DESIGN.md §10), capped at traction too.
class DriveForce : public SimTK::Force::Custom::Implementation {
 public:
  /// base: the planar mobilized body; command: read at every force evaluation.
  DriveForce(const SimTK::MobilizedBody& base, const DriveCommand& command,
             const DriveParams& params);

  /// Simbody callback: adds the wheel forces of this state to bodyForces.
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces,
                 SimTK::Vector& mobilityForces) const override;
  /// Simbody callback: the drive stores no energy.
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

 private:
  const SimTK::MobilizedBody& base_;
  const DriveCommand& command_;
  DriveParams params_;
};

}  // namespace sar::sim
