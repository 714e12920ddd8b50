#pragma once
/// ObstacleContact: compliant contact of the base (a disc in the floor plane) with every obstacle
/// of the world, as a Simbody Force::Custom. Simbody's own Sphere-Brick and Cylinder contact
/// are silently ignored (docs/architecture.md §14), so this computes the penalty force itself,
/// exact in 2D.
/// Includes Simbody: only engine/sim translation units may include it.

#include <array>
#include <vector>

#include "engine/sim/bumps.h"
#include "engine/sim/contact_geometry.h"
#include "engine/sim/simbody.h"

namespace sar::sim {

/// Material and geometry of the base-obstacle contact.
struct ContactParams {
  double radius = 0.176;     ///< m, the base disc
  double stiffness = 2.0e5;  ///< N/m^1.5, Hunt-Crossley k
  double dissipation = 1.0;  ///< s/m, Hunt-Crossley c
  double friction = 0.3;     ///< Coulomb coefficient
  double slip_speed = 0.02;  ///< m/s, below this sliding speed friction is regularised (linear)
};

/// One contact as Simbody applied it.
struct ContactRecord {
  int obstacle = -1;          ///< index into the obstacle list
  double depth = 0.0;         ///< m of penetration
  double nx = 0.0, ny = 0.0;  ///< unit normal, from the obstacle towards the base centre
  double px = 0.0, py = 0.0;  ///< contact point on the obstacle's boundary (world)
  double normal_force = 0.0;  ///< N, >= 0, along (nx, ny)
  double fx = 0.0, fy = 0.0;  ///< N, total force on the base (normal + friction), world
};

/// Every contact at one state; fixed capacity so that force evaluation never allocates.
struct ContactSet {
  static constexpr int kCapacity = 8;  ///< a disc touches at most a few rectangles at once
  std::array<ContactRecord, kCapacity> contacts{};
  int count = 0;
};

/// The penalty contact: normal force k d^1.5 (1 + 1.5 c d'), clamped >= 0, with d the exact
/// disc-rectangle overlap and d' its rate, plus regularised Coulomb friction at the contact
/// point; applied as a force and torque on the base. The forces it applied at a state are kept
/// in that state's cache, so readers see exactly what Simbody integrated.
class ObstacleContact : public SimTK::Force::Custom::Implementation {
 public:
  /// base: the planar mobilized body; forces: the subsystem this force is added to.
  ObstacleContact(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& base,
                  std::vector<Rect2> obstacles, const ContactParams& params);

  /// Simbody callback: adds the contact forces of this state to bodyForces.
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces,
                 SimTK::Vector& mobilityForces) const override;
  /// Simbody callback: the elastic energy stored in the contacts (dissipation aside).
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
  /// Simbody callback: allocates the per-state contact record.
  void realizeTopology(SimTK::State& state) const override;

  /// The contacts applied at this state (realizes it through Dynamics if it is not yet).
  const ContactSet& contacts(const SimTK::State& state) const;

 private:
  const SimTK::GeneralForceSubsystem& forces_;
  const SimTK::MobilizedBody& base_;
  std::vector<Rect2> obstacles_;
  ContactParams params_;
  mutable SimTK::CacheEntryIndex cache_;
};

/// Which Kobuki bumper arcs the contacts press, for a base heading yaw. The direction from the
/// base centre to a contact, relative to the heading, picks the arc: front |phi| <= 30 deg,
/// left 30 < phi <= 110 deg, right -110 <= phi < -30 deg (the rear has no bumper). An arc is
/// pressed when the summed normal force of its contacts exceeds threshold (N).
Bumps bumps_from_contacts(const ContactSet& set, double yaw, double threshold);

/// Sum of the contact forces on the base (N, world frame).
SimTK::Vec2 total_contact_force(const ContactSet& set);

}  // namespace sar::sim
