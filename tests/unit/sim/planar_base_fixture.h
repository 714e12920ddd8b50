#pragma once
/// A bare Simbody planar base (x, y, yaw over Ground) with one Force::Custom attached, for the
/// tests of a single force element without the rest of sim::Robot. (C++17-clean: compiled with
/// the Simbody tests.)

#include "engine/sim/simbody.h"

namespace sar::sim::test {

/// A 6 kg disc-like base on a planar mobilizer; add a force with add(), then call start().
struct PlanarBase {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Planar base{matter.updGround(),
                                    SimTK::Body::Rigid(SimTK::MassProperties(
                                        6.0, SimTK::Vec3(0.0), SimTK::Inertia(0.05, 0.05, 0.093)))};
  SimTK::State state;

  /// Realizes the topology and puts the base at (x, y, yaw) with velocity (vx, vy, omega).
  void start(double x, double y, double yaw, double vx = 0.0, double vy = 0.0, double omega = 0.0) {
    state = system.realizeTopology();
    system.realizeModel(state);
    base.setQ(state, SimTK::Vec3(yaw, x, y));  // Planar: rotation about z, then x, y
    base.setU(state, SimTK::Vec3(omega, vx, vy));
    system.realize(state, SimTK::Stage::Velocity);
  }

  /// The spatial force (torque, force) the force elements apply to the base, in Ground.
  SimTK::SpatialVec force_on_base() {
    system.realize(state, SimTK::Stage::Dynamics);
    return system.getRigidBodyForces(state, SimTK::Stage::Dynamics)[base.getMobilizedBodyIndex()];
  }

  /// Integrates for t seconds (RK3, 1e-5 accuracy).
  void run(double t) {
    SimTK::RungeKutta3Integrator integ(system);
    integ.setAccuracy(1e-5);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(state);
    ts.stepTo(state.getTime() + t);
    state = integ.getState();
    system.realize(state, SimTK::Stage::Velocity);
  }
};

}  // namespace sar::sim::test
