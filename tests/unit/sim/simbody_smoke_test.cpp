// Simbody as Debian ships it links, realizes and integrates in our build (no NDEBUG crash).
#include <gtest/gtest.h>

#include "engine/sim/simbody.h"

namespace sar::sim {
namespace {

TEST(SimbodySmoke, AFreeBodyFallsUnderGravityAsTheTextbookSays) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::UniformGravity gravity(forces, matter, SimTK::Vec3(0, 0, -9.81));
  const SimTK::Body::Rigid body(SimTK::MassProperties(6.0, SimTK::Vec3(0), SimTK::UnitInertia(1)));
  SimTK::MobilizedBody::Free ball(matter.Ground(), SimTK::Transform(SimTK::Vec3(0, 0, 10)), body,
                                  SimTK::Transform());
  SimTK::State state = system.realizeTopology();
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(1e-6);
  SimTK::TimeStepper stepper(system, integrator);
  stepper.initialize(state);
  stepper.stepTo(1.0);
  const double z = ball.getBodyOriginLocation(stepper.getState())[2];
  EXPECT_NEAR(z, 10.0 - 0.5 * 9.81, 1e-4);
}

}  // namespace
}  // namespace sar::sim
