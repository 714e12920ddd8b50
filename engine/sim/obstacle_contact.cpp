#include "engine/sim/obstacle_contact.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/core/pose2.h"

namespace sar::sim {
namespace {

constexpr double kFrontHalfArc = 30.0 * kPi / 180.0;
constexpr double kSideArcEnd = 110.0 * kPi / 180.0;

}  // namespace

ObstacleContact::ObstacleContact(const SimTK::GeneralForceSubsystem& forces,
                                 const SimTK::MobilizedBody& base, std::vector<Rect2> obstacles,
                                 const ContactParams& params)
    : forces_(forces), base_(base), obstacles_(std::move(obstacles)), params_(params) {}

void ObstacleContact::realizeTopology(SimTK::State& state) const {
  // Depends on Dynamics: valid once the state is realized that far, invalidated whenever
  // time, q or u change, so it always describes the forces of exactly this state.
  cache_ =
      forces_.allocateCacheEntry(state, SimTK::Stage::Dynamics, new SimTK::Value<ContactSet>());
}

void ObstacleContact::calcForce(const SimTK::State& state,
                                SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                SimTK::Vector_<SimTK::Vec3>& /*particleForces*/,
                                SimTK::Vector& /*mobilityForces*/) const {
  ContactSet& set = forces_.updCacheEntry(state, cache_).updValue<ContactSet>();
  set.count = 0;

  const SimTK::Vec3& c = base_.getBodyOriginLocation(state);
  const SimTK::Vec3& v = base_.getBodyOriginVelocity(state);
  const double omega = base_.getBodyAngularVelocity(state)[2];
  const double r = params_.radius;

  double fx_sum = 0.0, fy_sum = 0.0, torque = 0.0;
  for (std::size_t i = 0; i < obstacles_.size() && set.count < ContactSet::kCapacity; ++i) {
    const Penetration p = disc_rect_penetration(obstacles_[i], c[0], c[1], r);
    if (!p.hit) continue;

    // Velocity of the base's material point at the contact: v + omega z x arm.
    const double ax = p.px - c[0], ay = p.py - c[1];
    const double vpx = v[0] - omega * ay, vpy = v[1] + omega * ax;
    const double approach = -(vpx * p.nx + vpy * p.ny);  // rate of penetration
    const double fn = std::max(0.0, params_.stiffness * std::pow(p.depth, 1.5) *
                                        (1.0 + 1.5 * params_.dissipation * approach));
    // Regularised Coulomb friction against the sliding velocity along the tangent.
    const double tx = -p.ny, ty = p.nx;
    const double vt = vpx * tx + vpy * ty;
    const double ft =
        -params_.friction * fn * vt / std::sqrt(vt * vt + params_.slip_speed * params_.slip_speed);

    ContactRecord& rec = set.contacts[static_cast<std::size_t>(set.count++)];
    rec.obstacle = static_cast<int>(i);
    rec.depth = p.depth;
    rec.nx = p.nx;
    rec.ny = p.ny;
    rec.px = p.px;
    rec.py = p.py;
    rec.normal_force = fn;
    rec.fx = fn * p.nx + ft * tx;
    rec.fy = fn * p.ny + ft * ty;
    fx_sum += rec.fx;
    fy_sum += rec.fy;
    torque += ax * rec.fy - ay * rec.fx;
  }
  if (set.count > 0)
    base_.applyBodyForce(
        state, SimTK::SpatialVec(SimTK::Vec3(0.0, 0.0, torque), SimTK::Vec3(fx_sum, fy_sum, 0.0)),
        bodyForces);
}

SimTK::Real ObstacleContact::calcPotentialEnergy(const SimTK::State& state) const {
  const SimTK::Vec3& c = base_.getBodyOriginLocation(state);
  double energy = 0.0;
  for (const Rect2& rect : obstacles_) {
    const Penetration p = disc_rect_penetration(rect, c[0], c[1], params_.radius);
    if (p.hit) energy += 0.4 * params_.stiffness * std::pow(p.depth, 2.5);
  }
  return energy;
}

const ContactSet& ObstacleContact::contacts(const SimTK::State& state) const {
  forces_.getSystem().realize(state, SimTK::Stage::Dynamics);
  return forces_.getCacheEntry(state, cache_).getValue<ContactSet>();
}

Bumps bumps_from_contacts(const ContactSet& set, double yaw, double threshold) {
  double left = 0.0, front = 0.0, right = 0.0;
  for (int i = 0; i < set.count; ++i) {
    const ContactRecord& rec = set.contacts[static_cast<std::size_t>(i)];
    // The contact lies opposite the normal, seen from the base centre.
    const double phi = wrap_angle(std::atan2(-rec.ny, -rec.nx) - yaw);
    if (std::abs(phi) <= kFrontHalfArc)
      front += rec.normal_force;
    else if (phi > kFrontHalfArc && phi <= kSideArcEnd)
      left += rec.normal_force;
    else if (phi < -kFrontHalfArc && phi >= -kSideArcEnd)
      right += rec.normal_force;
  }
  Bumps b;
  b.left = left > threshold;
  b.front = front > threshold;
  b.right = right > threshold;
  return b;
}

SimTK::Vec2 total_contact_force(const ContactSet& set) {
  SimTK::Vec2 f(0.0, 0.0);
  for (int i = 0; i < set.count; ++i) {
    const ContactRecord& rec = set.contacts[static_cast<std::size_t>(i)];
    f[0] += rec.fx;
    f[1] += rec.fy;
  }
  return f;
}

}  // namespace sar::sim
