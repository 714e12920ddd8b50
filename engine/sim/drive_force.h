#pragma once
/// DriveForce: the Kobuki's differential drive as a Simbody Force::Custom that tracks a commanded
/// (v, omega) held outside the State, with traction-limited wheels and no lateral slip.
/// Includes Simbody: only engine/sim translation units may include it.

#include "engine/sim/drive_command.h"
#include "engine/sim/simbody.h"

namespace sar::sim {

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
/// slip (Simbody's NoSlip1D fails when the base is wedged, docs/architecture.md §14), capped at
/// traction too.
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
