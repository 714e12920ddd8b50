#include "engine/sim/drive_force.h"

#include <algorithm>
#include <cmath>

namespace sar::sim {

DriveForce::DriveForce(const SimTK::MobilizedBody& base, const DriveCommand& command,
                       const DriveParams& params)
    : base_(base), command_(command), params_(params) {}

void DriveForce::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                           SimTK::Vector_<SimTK::Vec3>& /*particleForces*/,
                           SimTK::Vector& /*mobilityForces*/) const {
  const SimTK::UnitVec3& heading = base_.getBodyRotation(state).x();  // body x axis in Ground
  const double hx = heading[0], hy = heading[1];
  const SimTK::Vec3& v = base_.getBodyOriginVelocity(state);
  const double omega = base_.getBodyAngularVelocity(state)[2];
  const double forward = v[0] * hx + v[1] * hy;
  const double lateral = -v[0] * hy + v[1] * hx;

  // Wheel servos: the force and torque they want, split over the two wheels.
  double v_cmd = 0.0, omega_cmd = 0.0;
  command_.at(state.getTime(), v_cmd, omega_cmd);
  const double force = params_.mass * params_.speed_gain * (v_cmd - forward);
  const double torque = params_.yaw_inertia * params_.turn_gain * (omega_cmd - omega);
  const double half = 0.5 * force, diff = torque / params_.wheel_base;
  const double worst = std::max(std::abs(half + diff), std::abs(half - diff));
  const double scale = worst > params_.max_wheel_force ? params_.max_wheel_force / worst : 1.0;

  const double cap = 2.0 * params_.max_wheel_force;
  const double side = std::clamp(-params_.mass * params_.lateral_gain * lateral, -cap, cap);

  const double f_forward = scale * force;
  const double fx = f_forward * hx - side * hy;
  const double fy = f_forward * hy + side * hx;
  base_.applyBodyForce(
      state, SimTK::SpatialVec(SimTK::Vec3(0.0, 0.0, scale * torque), SimTK::Vec3(fx, fy, 0.0)),
      bodyForces);
}

SimTK::Real DriveForce::calcPotentialEnergy(const SimTK::State& /*state*/) const { return 0.0; }

}  // namespace sar::sim
