#include "engine/world/world.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sar::world {
namespace {

Eigen::Vector2d rotate(const Eigen::Vector2d& v, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace

std::array<Eigen::Vector2d, 4> Obstacle::corners() const {
  const Eigen::Vector2d h = 0.5 * size;
  return {center + rotate({-h.x(), -h.y()}, yaw), center + rotate({h.x(), -h.y()}, yaw),
          center + rotate({h.x(), h.y()}, yaw), center + rotate({-h.x(), h.y()}, yaw)};
}

bool Obstacle::contains(const Eigen::Vector2d& p, double margin) const {
  // Signed distance to the footprint (negative inside), so a positive margin grows it by a
  // disc (rounded corners, the exact free space of a round robot) and a point on the border
  // is not inside.
  const Eigen::Vector2d local = rotate(p - center, -yaw);
  const Eigen::Vector2d q = local.cwiseAbs() - 0.5 * size;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(std::max(q.x(), q.y()), 0.0);
  return outside + inside < margin;
}

FaceFrame Obstacle::face(Face f) const {
  Eigen::Vector2d n_local{1.0, 0.0};
  double depth = 0.5 * size.x(), half_width = 0.5 * size.y();
  switch (f) {
    case Face::PosX:
      break;
    case Face::NegX:
      n_local = {-1.0, 0.0};
      break;
    case Face::PosY:
      n_local = {0.0, 1.0};
      std::swap(depth, half_width);
      break;
    case Face::NegY:
      n_local = {0.0, -1.0};
      std::swap(depth, half_width);
      break;
  }
  FaceFrame frame;
  frame.normal = rotate(n_local, yaw);
  frame.center = center + depth * frame.normal;
  // A viewer facing the face looks along -n; their right hand points along (-n.y, n.x).
  frame.right = {-frame.normal.y(), frame.normal.x()};
  frame.half_width = half_width;
  return frame;
}

std::array<Eigen::Vector3d, 4> Tag::corners() const {
  const double h = 0.5 * size;
  const Eigen::Vector3d r{right.x() * h, right.y() * h, 0.0};
  const Eigen::Vector3d up{0.0, 0.0, h};
  return {center - r + up, center + r + up, center + r - up, center - r - up};
}

const Tag* World::find_tag(int id) const {
  const auto it = std::find_if(tags.begin(), tags.end(), [id](const Tag& t) { return t.id == id; });
  return it == tags.end() ? nullptr : &*it;
}

int World::valid_pair_count() const {
  return static_cast<int>(
      std::count_if(pairs.begin(), pairs.end(), [](const TagPair& p) { return p.valid; }));
}

bool World::has_victim_tags() const {
  return std::any_of(tags.begin(), tags.end(),
                     [](const Tag& t) { return t.kind == TagKind::Victim; });
}

int World::victims_near(const Tag& t, double radius) const {
  return static_cast<int>(std::count_if(tags.begin(), tags.end(), [&](const Tag& v) {
    return v.kind == TagKind::Victim && &v != &t &&
           (v.center.head<2>() - t.center.head<2>()).norm() <= radius;
  }));
}

bool World::blocked(const Eigen::Vector2d& p, double margin) const {
  return std::any_of(obstacles.begin(), obstacles.end(),
                     [&](const Obstacle& o) { return o.contains(p, margin); });
}

const char* face_name(Face f) {
  switch (f) {
    case Face::PosX:
      return "+x";
    case Face::NegX:
      return "-x";
    case Face::PosY:
      return "+y";
    case Face::NegY:
      return "-y";
  }
  return "?";
}

const char* role_name(TagRole r) { return r == TagRole::Feature ? "feature" : "target"; }

TagKind tag_kind(int id) {
  if (feature_class_of(id) >= 0) return TagKind::Feature;
  if (id >= kFirstVictimId && id <= kLastVictimId) return TagKind::Victim;
  return TagKind::PairTag;
}

int feature_class_of(int id) {
  for (int c = 0; c < kFeatureClassCount; ++c)
    if (id >= kFeatureClasses[c].first_id && id <= kFeatureClasses[c].last_id) return c;
  return -1;
}

const char* kind_name(TagKind k) {
  switch (k) {
    case TagKind::PairTag:
      return "pair tag";
    case TagKind::Feature:
      return "feature";
    case TagKind::Victim:
      return "victim";
  }
  return "?";
}

}  // namespace sar::world
