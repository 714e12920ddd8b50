#include "engine/world/world_generator.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <optional>
#include <random>
#include <set>

#include "engine/core/error.h"
#include "engine/core/yaml_reader.h"
#include "engine/world/ray_cast.h"
#include "engine/world/world_loader.h"

namespace sar::world {
namespace {

constexpr double kStep = 0.05;           // every drawn length is a multiple of this (or 1 mm)
constexpr double kCell = 0.05;           // reachability raster
constexpr double kJamb = 0.3;            // shortest wall piece beside a door, and door-to-wall gap
constexpr double kTagGap = 0.6;          // centre-to-centre of a pair's two tags (as shipped)
constexpr double kPairSpacing = 1.0;     // least centre distance between tags of different pairs
constexpr double kStartMargin = 0.3;     // start pose clear of boxes by the robot radius plus this
constexpr double kViewNear = 1.0;        // view points the generator accepts: [1.0, 2.8] m, ±40°,
constexpr double kViewFar = 2.8;         // strictly inside the promise of [0.8, 3] m, ±45°, so an
constexpr double kViewHalfAngle = 40.0;  // independent check on another raster agrees
constexpr double kViewClear = 0.05;      // a view point is clear of obstacles by radius + this
constexpr int kTagTries = 400;           // face/offset draws per pair
constexpr double kSearchTagGap = 0.3;    // least gap between two tags of a search world on a face
constexpr double kNearMin = 0.5;         // a victim near a feature is at least this far from it
constexpr double kVictimViewNear = 0.8;  // view points of a victim tag: [0.8, victim_view_far] m
constexpr int kBoxTries = 40;

/// The generator's own uniform helpers: std::uniform_*_distribution differs between libraries.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}
  /// Uniform integer in [lo, hi] (lo <= hi), by rejection.
  long uniform_int(long lo, long hi) {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
    std::uint64_t x = gen_();
    while (x >= limit) x = gen_();
    return lo + static_cast<long>(x % span);
  }
  /// Uniform real in [lo, hi).
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(gen_() >> 11) * 0x1.0p-53);
  }
  /// lo + k * kStep for a uniform k with lo + k * kStep <= hi; lo when hi < lo + kStep.
  double stepped(double lo, double hi) {
    const long n = std::max(0L, static_cast<long>(std::floor((hi - lo) / kStep + 1e-9)));
    return lo + kStep * static_cast<double>(uniform_int(0, n));
  }

 private:
  std::mt19937_64 gen_;
};

/// splitmix64: spreads (seed, attempt) into independent generator seeds.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// To the millimetre, so that what the generator checks is what the YAML says.
double mm(double x) { return std::round(x * 1000.0) / 1000.0; }

std::string num(double x, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  std::string s = buf;
  if (s == "-0.000" || s == "-0.000000") s.erase(0, 1);
  return s;
}

struct Rect {
  double x0, y0, x1, y1;
  double w() const { return x1 - x0; }
  double h() const { return y1 - y0; }
  bool intersects(const Rect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

Obstacle wall(const std::string& name, double x0, double y0, double x1, double y1, double height) {
  Obstacle o;
  o.name = name;
  o.kind = ObstacleKind::Wall;
  o.center = {mm(0.5 * (x0 + x1)), mm(0.5 * (y0 + y1))};
  o.size = {mm(x1 - x0), mm(y1 - y0)};
  o.height = height;
  return o;
}

struct Plan {
  std::vector<Rect> rooms;
  std::vector<Rect> doors;  // the openings, wall-thick
  World world;              // obstacles, tags, pairs, start, bounds
};

/// Splits the inner rectangle into rooms; every partition wall gets one door. False when fewer
/// than rooms_min rooms could be made.
bool partition(const GeneratorParams& p, Rng& rng, Plan& plan) {
  const double t = p.wall_thickness;
  const Rect inner{-0.5 * p.width, -0.5 * p.height, 0.5 * p.width, 0.5 * p.height};
  const double H = p.wall_height;
  auto& obs = plan.world.obstacles;
  obs.push_back(wall("north", inner.x0 - t, inner.y1, inner.x1 + t, inner.y1 + t, H));
  obs.push_back(wall("south", inner.x0 - t, inner.y0 - t, inner.x1 + t, inner.y0, H));
  obs.push_back(wall("east", inner.x1, inner.y0 - t, inner.x1 + t, inner.y1 + t, H));
  obs.push_back(wall("west", inner.x0 - t, inner.y0 - t, inner.x0, inner.y1 + t, H));
  plan.rooms = {inner};

  const int target = static_cast<int>(rng.uniform_int(p.rooms_min, p.rooms_max));
  int walls = 0;
  while (static_cast<int>(plan.rooms.size()) < target) {
    // Each way a room can be split: the wall's positions that keep both halves wide enough and
    // stay clear of every door on the room's border.
    struct Cut {
      std::size_t room;
      bool vertical;  // a wall at x = s (running along y)
      std::vector<double> at;
    };
    std::vector<Cut> cuts;
    double total = 0.0;
    for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
      const Rect& r = plan.rooms[i];
      for (const bool vertical : {true, false}) {
        const double len = vertical ? r.w() : r.h();
        const double lo = (vertical ? r.x0 : r.y0) + p.min_room_size;
        const double hi = (vertical ? r.x1 : r.y1) - p.min_room_size - t;
        Cut c{i, vertical, {}};
        for (double a = lo; a <= hi + 1e-9; a += kStep) {
          const Rect w = vertical ? Rect{a - kJamb, r.y0 - kJamb, a + t + kJamb, r.y1 + kJamb}
                                  : Rect{r.x0 - kJamb, a - kJamb, r.x1 + kJamb, a + t + kJamb};
          if (std::none_of(plan.doors.begin(), plan.doors.end(),
                           [&](const Rect& d) { return d.intersects(w); }))
            c.at.push_back(a);
        }
        if (!c.at.empty() && len >= 2.0 * p.min_room_size + t) {
          total += r.w() * r.h();
          cuts.push_back(std::move(c));
        }
      }
    }
    if (cuts.empty()) break;
    // A room is picked in proportion to its area (each of its ways alike), a position uniformly.
    double pick = rng.uniform(0.0, total);
    std::size_t k = 0;
    while (k + 1 < cuts.size() &&
           pick >= plan.rooms[cuts[k].room].w() * plan.rooms[cuts[k].room].h()) {
      pick -= plan.rooms[cuts[k].room].w() * plan.rooms[cuts[k].room].h();
      ++k;
    }
    const Cut& c = cuts[k];
    const Rect r = plan.rooms[c.room];
    const double a =
        c.at[static_cast<std::size_t>(rng.uniform_int(0, static_cast<long>(c.at.size()) - 1))];
    const double len = c.vertical ? r.h() : r.w();
    const double width = rng.stepped(p.door_min, std::min(p.door_max, len - 2.0 * kJamb));
    const double from = rng.stepped(kJamb, len - kJamb - width);
    const std::string name = "wall" + std::to_string(walls++);
    if (c.vertical) {
      const double d0 = r.y0 + from, d1 = d0 + width;
      obs.push_back(wall(name + "_a", a, r.y0, a + t, d0, H));
      obs.push_back(wall(name + "_b", a, d1, a + t, r.y1, H));
      plan.doors.push_back({a, d0, a + t, d1});
      plan.rooms[c.room] = {r.x0, r.y0, a, r.y1};
      plan.rooms.push_back({a + t, r.y0, r.x1, r.y1});
    } else {
      const double d0 = r.x0 + from, d1 = d0 + width;
      obs.push_back(wall(name + "_a", r.x0, a, d0, a + t, H));
      obs.push_back(wall(name + "_b", d1, a, r.x1, a + t, H));
      plan.doors.push_back({d0, a, d1, a + t});
      plan.rooms[c.room] = {r.x0, r.y0, r.x1, a};
      plan.rooms.push_back({r.x0, a + t, r.x1, r.y1});
    }
  }
  plan.world.bounds = Eigen::AlignedBox2d(Eigen::Vector2d(mm(inner.x0 - t), mm(inner.y0 - t)),
                                          Eigen::Vector2d(mm(inner.x1 + t), mm(inner.y1 + t)));
  return static_cast<int>(plan.rooms.size()) >= p.rooms_min;
}

/// Boxes inside rooms, clear of the room's walls (hence of its doors) and of each other by the
/// clearance. False when a room got fewer than boxes_min.
bool place_boxes(const GeneratorParams& p, Rng& rng, Plan& plan, int& placed) {
  static const Eigen::Vector3f kColors[] = {
      {0.62f, 0.45f, 0.30f}, {0.45f, 0.55f, 0.66f}, {0.55f, 0.62f, 0.42f}, {0.70f, 0.58f, 0.40f}};
  const double cl = p.box_clearance;
  for (const Rect& r : plan.rooms) {
    const int want = static_cast<int>(rng.uniform_int(p.boxes_min, p.boxes_max));
    std::vector<Rect> mine;
    for (int b = 0; b < want; ++b) {
      for (int attempt = 0; attempt < kBoxTries; ++attempt) {
        const double sx = rng.stepped(p.box_size_min, p.box_size_max);
        const double sy = rng.stepped(p.box_size_min, p.box_size_max);
        const double lx = r.x0 + cl, hx = r.x1 - cl - sx, ly = r.y0 + cl, hy = r.y1 - cl - sy;
        if (hx < lx || hy < ly) continue;
        const double x = rng.stepped(lx, hx), y = rng.stepped(ly, hy);
        const Rect box{x, y, x + sx, y + sy};
        const Rect grown{x - cl, y - cl, x + sx + cl, y + sy + cl};
        if (std::any_of(mine.begin(), mine.end(),
                        [&](const Rect& o) { return o.intersects(grown); }))
          continue;
        mine.push_back(box);
        Obstacle o = wall("box" + std::to_string(placed++), x, y, x + sx, y + sy, p.wall_height);
        o.kind = ObstacleKind::Box;
        o.color = kColors[rng.uniform_int(0, 3)];
        plan.world.obstacles.push_back(o);
        break;
      }
    }
    if (static_cast<int>(mine.size()) < p.boxes_min) return false;
  }
  return true;
}

bool place_start(Rng& rng, Plan& plan) {
  const double clear = kGeneratorRobotRadius + kStartMargin;
  for (int attempt = 0; attempt < 200; ++attempt) {
    const Rect& r = plan.rooms[static_cast<std::size_t>(
        rng.uniform_int(0, static_cast<long>(plan.rooms.size()) - 1))];
    if (r.w() < 2 * clear || r.h() < 2 * clear) continue;
    const Eigen::Vector2d at(mm(rng.stepped(r.x0 + clear, r.x1 - clear)),
                             mm(rng.stepped(r.y0 + clear, r.y1 - clear)));
    if (plan.world.blocked(at, clear)) continue;
    const double yaw = std::round(rng.uniform(-kPi, kPi) * 1e6) / 1e6;
    plan.world.start = {at.x(), at.y(), yaw};
    return true;
  }
  return false;
}

/// Free space grown by the robot: cells whose centre is clear of every obstacle by its radius.
struct Reach {
  Eigen::Vector2d origin;
  int nx = 0, ny = 0;
  std::vector<std::uint8_t> free, reached;
  int free_cells = 0, reached_cells = 0;

  bool at(const Eigen::Vector2d& p) const {
    const int i = static_cast<int>(std::floor((p.x() - origin.x()) / kCell));
    const int j = static_cast<int>(std::floor((p.y() - origin.y()) / kCell));
    return i >= 0 && j >= 0 && i < nx && j < ny && reached[static_cast<std::size_t>(j * nx + i)];
  }
};

Reach reachability(const World& w) {
  Reach r;
  r.origin = w.bounds.min();
  r.nx = static_cast<int>(std::ceil(w.bounds.sizes().x() / kCell));
  r.ny = static_cast<int>(std::ceil(w.bounds.sizes().y() / kCell));
  const std::size_t n = static_cast<std::size_t>(r.nx) * static_cast<std::size_t>(r.ny);
  r.free.assign(n, 1);
  r.reached.assign(n, 0);
  const double rad = kGeneratorRobotRadius;
  auto centre = [&](int i, int j) {
    return Eigen::Vector2d(r.origin.x() + (i + 0.5) * kCell, r.origin.y() + (j + 0.5) * kCell);
  };
  for (const Obstacle& o : w.obstacles) {
    Eigen::AlignedBox2d bb;
    for (const auto& c : o.corners()) bb.extend(c);
    const int i0 =
        std::max(0, static_cast<int>(std::floor((bb.min().x() - rad - r.origin.x()) / kCell)));
    const int j0 =
        std::max(0, static_cast<int>(std::floor((bb.min().y() - rad - r.origin.y()) / kCell)));
    const int i1 = std::min(
        r.nx - 1, static_cast<int>(std::ceil((bb.max().x() + rad - r.origin.x()) / kCell)));
    const int j1 = std::min(
        r.ny - 1, static_cast<int>(std::ceil((bb.max().y() + rad - r.origin.y()) / kCell)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (o.contains(centre(i, j), rad)) r.free[static_cast<std::size_t>(j * r.nx + i)] = 0;
  }
  for (const std::uint8_t f : r.free) r.free_cells += f;
  const int si = static_cast<int>(std::floor((w.start.x - r.origin.x()) / kCell));
  const int sj = static_cast<int>(std::floor((w.start.y - r.origin.y()) / kCell));
  if (si < 0 || sj < 0 || si >= r.nx || sj >= r.ny) return r;
  std::deque<int> queue;
  auto visit = [&](int i, int j) {
    if (i < 0 || j < 0 || i >= r.nx || j >= r.ny) return;
    const std::size_t k = static_cast<std::size_t>(j * r.nx + i);
    if (!r.free[k] || r.reached[k]) return;
    r.reached[k] = 1;
    ++r.reached_cells;
    queue.push_back(j * r.nx + i);
  };
  visit(si, sj);
  while (!queue.empty()) {
    const int k = queue.front();
    queue.pop_front();
    const int i = k % r.nx, j = k / r.nx;
    visit(i + 1, j);
    visit(i - 1, j);
    visit(i, j + 1);
    visit(i, j - 1);
  }
  return r;
}

/// The tag as the loader derives it (centre 1 mm proud of the face).
Tag make_tag(const World& w, int obstacle, Face face, double offset, double size, double z) {
  const Obstacle& o = w.obstacles[static_cast<std::size_t>(obstacle)];
  const FaceFrame f = o.face(face);
  Tag t;
  t.surface = o.name;
  t.face = face;
  t.offset = offset;
  t.size = size;
  t.z = z;
  const Eigen::Vector2d c = f.center + offset * f.right + 0.001 * f.normal;
  t.center = {c.x(), c.y(), t.z};
  t.normal = f.normal;
  t.right = f.right;
  return t;
}

/// The loader's rule: corners probed 1 cm proud of the face lie in no other obstacle.
bool buried(const World& w, const Tag& t) {
  for (const Eigen::Vector3d& corner : t.corners()) {
    const Eigen::Vector2d probe = corner.head<2>() + 0.009 * t.normal;
    for (const Obstacle& o : w.obstacles)
      if (o.name != t.surface && corner.z() < o.height && o.contains(probe, -1e-9)) return true;
  }
  return false;
}

/// Some reachable point near-far m in front of the tag (1-2.8 m unless told), within 40° of its
/// normal, sees its centre.
bool visible(const Reach& reach, const RayCaster& caster, const World& w, const Tag& t,
             double near = kViewNear, double far = kViewFar) {
  const Eigen::Vector2d c = t.center.head<2>();
  for (double d = near; d <= far + 1e-9; d += 0.1) {
    for (double deg = 0.0; deg <= kViewHalfAngle + 1e-9; deg += 5.0) {
      for (const double sign : {1.0, -1.0}) {
        const double a = sign * deg * kPi / 180.0;
        const Eigen::Vector2d at = c + d * (std::cos(a) * t.normal + std::sin(a) * t.right);
        if (!reach.at(at) || w.blocked(at, kGeneratorRobotRadius + kViewClear)) continue;
        const Eigen::Vector2d to = c - at;
        if (!caster.cast(at, to / to.norm(), to.norm() - 1e-6)) return true;
        if (deg == 0.0) break;
      }
    }
  }
  return false;
}

/// A face a tag can go on.
struct Slot {
  int obstacle;
  Face face;
  double half_width;
};

/// The faces with room for a tag of half width `half` (and a step beside it) that look into the
/// world's inner rectangle.
std::vector<Slot> tag_slots(const World& w, const GeneratorParams& p, double half) {
  std::vector<Slot> slots;
  const Eigen::AlignedBox2d inner(w.bounds.min().array() + p.wall_thickness,
                                  w.bounds.max().array() - p.wall_thickness);
  for (std::size_t i = 0; i < w.obstacles.size(); ++i)
    for (const Face f : {Face::PosX, Face::NegX, Face::PosY, Face::NegY}) {
      const FaceFrame ff = w.obstacles[i].face(f);
      if (ff.half_width >= half + kStep && inner.contains(ff.center + 0.3 * ff.normal))
        slots.push_back({static_cast<int>(i), f, ff.half_width});
    }
  return slots;
}

/// Places every pair on a wall or box face; false when one could not be placed.
bool place_tags(const GeneratorParams& p, Rng& rng, Plan& plan, const Reach& reach) {
  World& w = plan.world;
  const RayCaster caster(w);
  const double half_pair = 0.5 * kTagGap + 0.5 * p.tag_size;
  const std::vector<Slot> slots = tag_slots(w, p, half_pair);
  if (slots.empty()) return false;
  for (int pair = 0; pair < p.pairs; ++pair) {
    bool done = false;
    for (int attempt = 0; attempt < kTagTries && !done; ++attempt) {
      const Slot& s =
          slots[static_cast<std::size_t>(rng.uniform_int(0, static_cast<long>(slots.size()) - 1))];
      const double reach_out = std::floor((s.half_width - half_pair) / kStep + 1e-9) * kStep;
      const double mid = mm(rng.stepped(-reach_out, reach_out));
      const Tag a = make_tag(w, s.obstacle, s.face, mm(mid - 0.5 * kTagGap), p.tag_size, p.tag_z);
      const Tag b = make_tag(w, s.obstacle, s.face, mm(mid + 0.5 * kTagGap), p.tag_size, p.tag_z);
      const bool crowded = std::any_of(w.tags.begin(), w.tags.end(), [&](const Tag& o) {
        return o.surface == a.surface && o.face == a.face &&
               std::abs(o.offset - mid) < kPairSpacing + 0.5 * kTagGap;
      });
      if (crowded || buried(w, a) || buried(w, b) || !visible(reach, caster, w, a) ||
          !visible(reach, caster, w, b))
        continue;
      for (Tag t : {a, b}) {
        t.id = static_cast<int>(w.tags.size());
        t.pair = pair;
        t.role = t.id % 2 == 0 ? TagRole::Feature : TagRole::Target;
        w.tags.push_back(t);
      }
      w.pairs.push_back({2 * pair, 2 * pair + 1, false});
      done = true;
    }
    if (!done) return false;
  }
  // Exactly valid_pairs of them valid: a partial Fisher-Yates shuffle of the pair indices.
  std::vector<int> order(static_cast<std::size_t>(p.pairs));
  for (int i = 0; i < p.pairs; ++i) order[static_cast<std::size_t>(i)] = i;
  for (int i = 0; i < p.valid_pairs; ++i) {
    const long j = rng.uniform_int(i, p.pairs - 1);
    std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
    w.pairs[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])].valid = true;
  }
  return true;
}

/// Floor distance from p to the segment the face spans.
double distance_to_face(const FaceFrame& f, const Eigen::Vector2d& p) {
  const double along = std::clamp((p - f.center).dot(f.right), -f.half_width, f.half_width);
  return (f.center + along * f.right - p).norm();
}

/// One tag of a search world: on a face, clear of the tags there, not buried, seen from reachable
/// free space within [view_near, view_far], and with `wanted` true of its centre. `anchor`, when
/// given with `within`, keeps the draw to faces that pass within `within` of it.
std::optional<Tag> place_search_tag(const GeneratorParams& p, Rng& rng, const World& w,
                                    const Reach& reach, const RayCaster& caster, double size,
                                    double z, double view_near, double view_far,
                                    const std::function<bool(const Eigen::Vector2d&)>& wanted,
                                    const Eigen::Vector2d* anchor, double within) {
  const double half = 0.5 * size;
  std::vector<Slot> slots = tag_slots(w, p, half);
  if (anchor)
    std::erase_if(slots, [&](const Slot& s) {
      return distance_to_face(w.obstacles[static_cast<std::size_t>(s.obstacle)].face(s.face),
                              *anchor) > within;
    });
  if (slots.empty()) return std::nullopt;
  for (int attempt = 0; attempt < kTagTries; ++attempt) {
    const Slot& s =
        slots[static_cast<std::size_t>(rng.uniform_int(0, static_cast<long>(slots.size()) - 1))];
    const double reach_out = std::floor((s.half_width - half) / kStep + 1e-9) * kStep;
    const Tag t = make_tag(w, s.obstacle, s.face, mm(rng.stepped(-reach_out, reach_out)), size, z);
    const bool crowded = std::any_of(w.tags.begin(), w.tags.end(), [&](const Tag& o) {
      return o.surface == t.surface && o.face == t.face &&
             std::abs(o.offset - t.offset) < 0.5 * (o.size + t.size) + kSearchTagGap;
    });
    if (crowded || !wanted(t.center.head<2>()) || buried(w, t) ||
        !visible(reach, caster, w, t, view_near, view_far))
      continue;
    return t;
  }
  return std::nullopt;
}

/// Places a search world's features and victims (SearchParams); false when one found no place.
bool place_search(const GeneratorParams& p, Rng& rng, Plan& plan, const Reach& reach) {
  World& w = plan.world;
  const SearchParams& sp = p.search;
  const RayCaster caster(w);
  auto far_from = [&](const std::vector<Eigen::Vector2d>& points) {
    return [&points, r = sp.radius](const Eigen::Vector2d& c) {
      return std::all_of(points.begin(), points.end(),
                         [&](const Eigen::Vector2d& q) { return (c - q).norm() > r; });
    };
  };
  auto add = [&](Tag t, int id) {
    t.id = id;
    t.kind = tag_kind(id);
    t.feature_class = feature_class_of(id);
    w.tags.push_back(t);
    return t.center.head<2>();
  };
  // 1. The predictive classes' features, anywhere they can be seen.
  std::vector<Eigen::Vector2d> features, predictive, victims;
  for (int c = 0; c < kFeatureClassCount; ++c) {
    if (!kFeatureClasses[c].predictive) continue;
    for (int k = 0; k < sp.features[static_cast<std::size_t>(c)]; ++k) {
      const auto t = place_search_tag(p, rng, w, reach, caster, p.tag_size, p.tag_z, kViewNear,
                                      kViewFar, far_from(features), nullptr, 0.0);
      if (!t) return false;
      predictive.push_back(add(*t, kFeatureClasses[c].first_id + k));
      features.push_back(predictive.back());
    }
  }
  // 2. Victims: near a predictive feature of their own with the set's probability, else farther
  // than the radius from every feature.
  std::vector<std::size_t> free_features(predictive.size());
  for (std::size_t i = 0; i < free_features.size(); ++i) free_features[i] = i;
  for (int v = 0; v < sp.victims; ++v) {
    const bool near = rng.uniform(0.0, 1.0) < sp.probability && !free_features.empty();
    std::optional<Tag> t;
    if (near) {
      const long k = rng.uniform_int(0, static_cast<long>(free_features.size()) - 1);
      const Eigen::Vector2d anchor = predictive[free_features[static_cast<std::size_t>(k)]];
      free_features.erase(free_features.begin() + k);
      t = place_search_tag(
          p, rng, w, reach, caster, sp.victim_tag_size, sp.victim_tag_z, kVictimViewNear,
          sp.victim_view_far,
          [&](const Eigen::Vector2d& c) {
            const double d = (c - anchor).norm();
            return d >= kNearMin && d <= sp.radius;
          },
          &anchor, sp.radius);
    } else {
      t = place_search_tag(p, rng, w, reach, caster, sp.victim_tag_size, sp.victim_tag_z,
                           kVictimViewNear, sp.victim_view_far, far_from(features), nullptr, 0.0);
    }
    if (!t) return false;
    victims.push_back(add(*t, kFirstVictimId + v));
  }
  // 3. Decoys, farther than the radius from every victim.
  for (int c = 0; c < kFeatureClassCount; ++c) {
    if (kFeatureClasses[c].predictive) continue;
    for (int k = 0; k < sp.features[static_cast<std::size_t>(c)]; ++k) {
      const auto t = place_search_tag(p, rng, w, reach, caster, p.tag_size, p.tag_z, kViewNear,
                                      kViewFar, far_from(victims), nullptr, 0.0);
      if (!t) return false;
      features.push_back(add(*t, kFeatureClasses[c].first_id + k));
    }
  }
  // 4. Without lone features, the predictive ones no victim was placed near go (after every draw,
  // so that the rest of the world is the one the same seed gives with them).
  if (!sp.keep_lone_features)
    for (const std::size_t k : free_features) {
      const Eigen::Vector2d at = predictive[k];
      std::erase_if(w.tags, [&](const Tag& t) {
        return t.kind == TagKind::Feature && kFeatureClasses[t.feature_class].predictive &&
               (t.center.head<2>() - at).norm() < 1e-9;
      });
    }
  return true;
}

std::string range_text(int lo, int hi) {
  return lo == hi ? std::to_string(lo) : std::to_string(lo) + "-" + std::to_string(hi);
}

std::string size_text(double w, double h) { return format_number(w) + "x" + format_number(h); }

std::string world_name(const GeneratorParams& p, std::uint64_t seed) {
  return p.name + "_" + std::to_string(seed);
}

std::string to_yaml(const GeneratorParams& p, std::uint64_t seed, const Plan& plan, int attempt) {
  const World& w = plan.world;
  std::string y;
  y += "# Generated by sar's world generator (engine/world/world_generator.cpp), version " +
       std::to_string(kGeneratorVersion) + ", seed " + std::to_string(seed) + " (attempt " +
       std::to_string(attempt) + ").\n";
  y += "# Parameters: " + size_text(p.width, p.height) + " m inside the outer walls, rooms " +
       range_text(p.rooms_min, p.rooms_max) + " (min " + format_number(p.min_room_size) +
       " m), boxes per room " + range_text(p.boxes_min, p.boxes_max) + " (" +
       format_number(p.box_size_min) + "-" + format_number(p.box_size_max) + " m, clearance " +
       format_number(p.box_clearance) + " m),\n#   " +
       (p.search.victims > 0 ? std::string()
                             : "pairs " + std::to_string(p.pairs) + " (valid " +
                                   std::to_string(p.valid_pairs) + "), ") +
       "doors " + format_number(p.door_min) + "-" + format_number(p.door_max) + " m, walls " +
       format_number(p.wall_thickness) + " x " + format_number(p.wall_height) + " m, tags " +
       format_number(p.tag_size) + " m at z " + format_number(p.tag_z) + " m.\n";
  if (p.search.victims > 0) {
    const SearchParams& sp = p.search;
    y += "# Search: " + std::to_string(sp.victims) + " victim tags (" +
         format_number(sp.victim_tag_size) + " m at z " + format_number(sp.victim_tag_z) +
         " m), features";
    for (int c = 0; c < kFeatureClassCount; ++c)
      y += std::string(c ? "," : "") + " " + kFeatureClasses[c].name + " " +
           std::to_string(sp.features[static_cast<std::size_t>(c)]);
    y += "; a victim within " + format_number(sp.radius) + " m of a predictive feature with p " +
         format_number(sp.probability) +
         (sp.keep_lone_features ? "" : ", every predictive feature with a victim near it") + ".\n";
  }
  y += "# Plan: " + std::to_string(plan.rooms.size()) + " rooms joined by " +
       std::to_string(plan.doors.size()) + " doors (a tree), " +
       std::to_string(w.obstacles.size() - 4 - 2 * plan.doors.size()) + " boxes.\n";
  if (p.search.victims > 0)
    y += "# Regenerate with: sar world generate --set " +
         (p.source.empty() ? std::string("SET") : p.source) + " --seed " + std::to_string(seed) +
         " --out W.yaml\n";
  else
    y += "# Regenerate with: sar world generate" +
         (p.source.empty() ? std::string() : " --set " + p.source) + " --seed " +
         std::to_string(seed) + " --size " + size_text(p.width, p.height) + " --rooms " +
         range_text(p.rooms_min, p.rooms_max) + " --boxes " + range_text(p.boxes_min, p.boxes_max) +
         " --pairs " + std::to_string(p.pairs) + " --valid " + std::to_string(p.valid_pairs) +
         " --name " + p.name + " --out W.yaml\n";
  y += "# Format: see assets/worlds/paper_room.yaml.\n";
  y += "name: " + world_name(p, seed) + "\n";
  auto obstacle_line = [&](const Obstacle& o) {
    std::string s = "  - {name: " + o.name + ", center: [" + num(o.center.x()) + ", " +
                    num(o.center.y()) + "], size: [" + num(o.size.x()) + ", " + num(o.size.y()) +
                    "], height: " + num(o.height);
    if (o.kind == ObstacleKind::Box)
      s += ", color: [" + num(o.color.x(), 2) + ", " + num(o.color.y(), 2) + ", " +
           num(o.color.z(), 2) + "]";
    return s + "}\n";
  };
  y += "walls:\n";
  for (const Obstacle& o : w.obstacles)
    if (o.kind == ObstacleKind::Wall) y += obstacle_line(o);
  bool any_box = false;
  for (const Obstacle& o : w.obstacles)
    if (o.kind == ObstacleKind::Box) {
      if (!any_box) y += "boxes:\n";
      any_box = true;
      y += obstacle_line(o);
    }
  y += "tag_size: " + num(p.tag_size) + "\ntag_z: " + num(p.tag_z) + "\ntags:\n";
  for (const Tag& t : w.tags) {
    y += "  - {id: " + std::to_string(t.id) + ", on: " + t.surface +
         ", face: " + face_name(t.face) + ", offset: " + num(t.offset);
    if (t.size != p.tag_size || t.z != p.tag_z) y += ", size: " + num(t.size) + ", z: " + num(t.z);
    y += "}";
    if (t.kind == TagKind::Feature)
      y += std::string("  # ") + kFeatureClasses[t.feature_class].name;
    else if (t.kind == TagKind::Victim)
      y += "  # victim";
    y += "\n";
  }
  if (!w.pairs.empty()) y += "pairs:\n";
  for (const TagPair& pr : w.pairs)
    y += "  - {feature: " + std::to_string(pr.feature_id) +
         ", target: " + std::to_string(pr.target_id) + ", valid: " + (pr.valid ? "true" : "false") +
         "}\n";
  if (p.search.victims > 0) y += "victim_radius: " + num(p.search.radius) + "\n";
  y += "start: {x: " + num(w.start.x) + ", y: " + num(w.start.y) + ", yaw: " + num(w.start.yaw, 6) +
       "}\n";
  y += "bounds: {min: [" + num(w.bounds.min().x()) + ", " + num(w.bounds.min().y()) + "], max: [" +
       num(w.bounds.max().x()) + ", " + num(w.bounds.max().y()) + "]}\n";
  return y;
}

/// Most rooms of at least min_room_size that fit the rectangle on a grid.
long room_capacity(const GeneratorParams& p) {
  const auto fit = [&](double len) {
    return static_cast<long>(
        std::floor((len + p.wall_thickness) / (p.min_room_size + p.wall_thickness) + 1e-9));
  };
  return fit(p.width) * fit(p.height);
}

bool multiple_of(double x, double step) { return std::abs(x / step - std::round(x / step)) < 1e-6; }

}  // namespace

void validate_generator_params(const GeneratorParams& p, const std::string& where) {
  const auto fail = [&](const std::string& m) { throw InputError(where + ": " + m); };
  const auto n = [](double x) { return format_number(x); };
  if (p.name.empty()) fail("name must not be empty");
  for (const char c : p.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      fail("name '" + p.name + "' may hold only letters, digits, '_' and '-'");
  for (const double v :
       {p.width, p.height, p.min_room_size, p.box_size_min, p.box_size_max, p.box_clearance,
        p.door_min, p.door_max, p.wall_thickness, p.wall_height, p.tag_size, p.tag_z})
    if (!std::isfinite(v)) fail("every length must be finite");
  if (p.width < 3.0 || p.height < 3.0 || p.width > 200.0 || p.height > 200.0)
    fail("size " + size_text(p.width, p.height) + ": each side must be in [3, 200] m");
  if (!multiple_of(p.width, 0.1) || !multiple_of(p.height, 0.1))
    fail("size " + size_text(p.width, p.height) + ": each side must be a multiple of 0.1 m");
  if (p.wall_thickness < 0.05 || p.wall_thickness > 0.5 || !multiple_of(p.wall_thickness, 0.002))
    fail("wall_thickness " + n(p.wall_thickness) + " must be in [0.05, 0.5] m, to 2 mm");
  if (p.door_min < 1.0) fail("door_width: the narrowest door " + n(p.door_min) + " m is below 1 m");
  if (p.door_max < p.door_min)
    fail("door_width: max " + n(p.door_max) + " is below min " + n(p.door_min));
  if (p.min_room_size < p.door_min + 2 * kJamb)
    fail("min_room_size " + n(p.min_room_size) + " m leaves no room for a " + n(p.door_min) +
         " m door and its jambs (needs " + n(p.door_min + 2 * kJamb) + " m)");
  if (p.rooms_min < 1 || p.rooms_max < p.rooms_min)
    fail("rooms " + range_text(p.rooms_min, p.rooms_max) + ": need 1 <= min <= max");
  if (p.rooms_max > 400) fail("rooms: at most 400");
  if (p.rooms_min > room_capacity(p))
    fail("rooms: " + std::to_string(p.rooms_min) + " rooms of at least " + n(p.min_room_size) +
         " m do not fit in " + size_text(p.width, p.height) + " m (at most " +
         std::to_string(room_capacity(p)) + ")");
  if (std::min(p.width, p.height) < p.min_room_size)
    fail("size " + size_text(p.width, p.height) + " is smaller than min_room_size " +
         n(p.min_room_size));
  if (p.boxes_min < 0 || p.boxes_max < p.boxes_min || p.boxes_max > 20)
    fail("boxes per room " + range_text(p.boxes_min, p.boxes_max) + ": need 0 <= min <= max <= 20");
  if (p.box_size_min <= 0 || p.box_size_max < p.box_size_min) fail("box_size: need 0 < min <= max");
  if (p.box_clearance < 2 * kGeneratorRobotRadius + 0.1)
    fail("box_clearance " + n(p.box_clearance) + " m is too narrow for the robot (at least " +
         n(2 * kGeneratorRobotRadius + 0.1) + " m)");
  if (p.boxes_min > 0 && p.box_size_min + 2 * p.box_clearance > p.min_room_size)
    fail("boxes: a " + n(p.box_size_min) + " m box with " + n(p.box_clearance) +
         " m clearance does not fit in a " + n(p.min_room_size) + " m room");
  const SearchParams& sp = p.search;
  if (sp.victims > 0) {
    if (p.pairs != 0 || p.valid_pairs != 0)
      fail("a search world's victims are victim tags: pairs and valid_pairs must be 0");
    if (sp.victims > kLastVictimId - kFirstVictimId + 1 || sp.victims > 10)
      fail("search victims " + std::to_string(sp.victims) + " must be in [1, 10]");
    int predictive = 0;
    for (int c = 0; c < kFeatureClassCount; ++c) {
      const int count = sp.features[static_cast<std::size_t>(c)];
      const int ids = kFeatureClasses[c].last_id - kFeatureClasses[c].first_id + 1;
      if (count < 0 || count > ids)
        fail(std::string("search features: ") + kFeatureClasses[c].name + " " +
             std::to_string(count) + " must be in [0, " + std::to_string(ids) + "]");
      if (kFeatureClasses[c].predictive) predictive += count;
    }
    if (!(sp.probability >= 0.0 && sp.probability <= 1.0))
      fail("search probability " + n(sp.probability) + " must be in [0, 1]");
    if (sp.probability > 0.0 && predictive < sp.victims)
      fail("search: " + std::to_string(predictive) + " predictive features for " +
           std::to_string(sp.victims) +
           " victims (each victim near a feature has one of its own: give at least as many)");
    if (!(sp.radius >= 1.0 && sp.radius <= 10.0))
      fail("search radius " + n(sp.radius) + " must be in [1, 10] m");
    if (!(sp.victim_tag_size >= 0.05 && sp.victim_tag_size <= p.tag_size))
      fail("search victim_tag_size " + n(sp.victim_tag_size) + " must be in [0.05, tag_size]");
    if (!(sp.victim_tag_z - 0.5 * sp.victim_tag_size >= 0.0 &&
          sp.victim_tag_z + 0.5 * sp.victim_tag_size <= p.wall_height))
      fail("search victim_tag_z " + n(sp.victim_tag_z) +
           " puts the victim tag below the floor or above the walls");
    if (!(sp.victim_view_far >= kVictimViewNear + 0.1 && sp.victim_view_far <= kViewFar))
      fail("search victim_view_far " + n(sp.victim_view_far) + " must be in [" +
           n(kVictimViewNear + 0.1) + ", " + n(kViewFar) + "] m");
  } else if (p.pairs < 1 || p.pairs > 10) {
    fail("pairs " + std::to_string(p.pairs) + " must be in [1, 10]");
  }
  if (p.valid_pairs < 0 || p.valid_pairs > p.pairs)
    fail("valid pairs " + std::to_string(p.valid_pairs) +
         " must be in [0, pairs = " + std::to_string(p.pairs) + "]");
  if (p.wall_height <= 0) fail("wall_height must be > 0");
  if (p.tag_size <= 0 || p.tag_z - 0.5 * p.tag_size < 0 ||
      p.tag_z + 0.5 * p.tag_size > p.wall_height)
    fail("tag_size " + n(p.tag_size) + " at tag_z " + n(p.tag_z) +
         " does not fit between the floor and the top of the walls");
}

GeneratedWorld generate(const GeneratorParams& p, std::uint64_t seed) {
  validate_generator_params(p, "world generator");
  std::string why;
  for (int attempt = 1; attempt <= kGeneratorMaxAttempts; ++attempt) {
    Rng rng(mix(seed ^ mix(static_cast<std::uint64_t>(attempt))));
    Plan plan;
    plan.world.name = world_name(p, seed);
    int boxes = 0;
    if (!partition(p, rng, plan)) {
      why = "fewer than " + std::to_string(p.rooms_min) + " rooms";
      continue;
    }
    if (!place_boxes(p, rng, plan, boxes)) {
      why = "fewer than " + std::to_string(p.boxes_min) + " boxes in a room";
      continue;
    }
    if (!place_start(rng, plan)) {
      why = "no free start pose";
      continue;
    }
    const Reach reach = reachability(plan.world);
    if (reach.reached_cells == 0 || reach.reached_cells != reach.free_cells) {
      why = "free space not one component";
      continue;
    }
    if (p.search.victims > 0 ? !place_search(p, rng, plan, reach)
                             : !place_tags(p, rng, plan, reach)) {
      why = p.search.victims > 0 ? "a victim or feature tag found no place the rules allow"
                                 : "a tag pair found no visible place";
      continue;
    }
    GeneratedWorld g;
    g.yaml = to_yaml(p, seed, plan, attempt);
    g.rooms = static_cast<int>(plan.rooms.size());
    g.doors = static_cast<int>(plan.doors.size());
    g.boxes = boxes;
    g.attempts = attempt;
    try {
      parse_world(g.yaml, world_name(p, seed) + ".yaml", kGeneratorRobotRadius);
    } catch (const Error& e) {
      throw LogicError(std::string("world generator wrote a world the loader refuses: ") +
                       e.what());
    }
    return g;
  }
  throw InputError("world generator: no world for seed " + std::to_string(seed) + " after " +
                   std::to_string(kGeneratorMaxAttempts) + " attempts (last: " + why +
                   "); loosen the parameters");
}

std::string generate_world_yaml(const GeneratorParams& params, std::uint64_t seed) {
  return generate(params, seed).yaml;
}

World generate_world(const GeneratorParams& params, std::uint64_t seed) {
  return parse_world(generate_world_yaml(params, seed), world_name(params, seed) + ".yaml",
                     kGeneratorRobotRadius);
}

namespace {

void read_int_range(const YamlValue& root, const std::string& key, int& lo, int& hi) {
  const auto v = root.find(key);
  if (!v) return;
  if (!v->is_sequence()) v->fail("expected [min, max]");
  const std::vector<YamlValue> items = v->items();
  if (items.size() != 2)
    v->fail("expected [min, max], got " + std::to_string(items.size()) + " items");
  lo = items[0].as_int(Range::at_least(0));
  hi = items[1].as_int(Range::at_least(0));
  if (hi < lo) v->fail("max " + std::to_string(hi) + " is below min " + std::to_string(lo));
}

void read_real_range(const YamlValue& root, const std::string& key, double& lo, double& hi) {
  const auto v = root.find(key);
  if (!v) return;
  const std::vector<double> r = v->as_numbers(2, Range::positive());
  if (r[1] < r[0]) v->fail("max " + format_number(r[1]) + " is below min " + format_number(r[0]));
  lo = r[0];
  hi = r[1];
}

std::vector<std::uint64_t> read_seeds(const YamlValue& root, const std::string& key) {
  std::vector<std::uint64_t> seeds;
  std::set<int> seen;
  for (const YamlValue& item : root.items_of(key)) {
    const int s = item.as_int(Range::at_least(0));
    if (!seen.insert(s).second) item.fail("seed " + std::to_string(s) + " is listed twice");
    seeds.push_back(static_cast<std::uint64_t>(s));
  }
  return seeds;
}

}  // namespace

WorldSet load_world_set(const std::string& path) {
  const std::string text = read_text_file(path, "world set");
  try {
    const YamlValue root = parse_yaml(text, path);
    root.expect_keys({"name", "size", "rooms", "min_room_size", "boxes_per_room", "box_size",
                      "box_clearance", "pairs", "valid_pairs", "door_width", "wall_thickness",
                      "wall_height", "tag_size", "tag_z", "search", "train_seeds", "test_seeds"});
    WorldSet set;
    GeneratorParams& p = set.params;
    p.source = path;
    p.name = root.at("name").as_string();
    set.name = p.name;
    const std::vector<double> size = root.at("size").as_numbers(2, Range::positive());
    p.width = size[0];
    p.height = size[1];
    read_int_range(root, "rooms", p.rooms_min, p.rooms_max);
    root.read("min_room_size", p.min_room_size, Range::positive());
    read_int_range(root, "boxes_per_room", p.boxes_min, p.boxes_max);
    read_real_range(root, "box_size", p.box_size_min, p.box_size_max);
    root.read("box_clearance", p.box_clearance, Range::positive());
    p.pairs = root.at("pairs").as_int(Range::closed(0, 10));
    const YamlValue valid = root.at("valid_pairs");
    p.valid_pairs = valid.as_int(Range::at_least(0));
    if (p.valid_pairs > p.pairs)
      valid.fail(std::to_string(p.valid_pairs) + " is more than the " + std::to_string(p.pairs) +
                 " pairs");
    read_real_range(root, "door_width", p.door_min, p.door_max);
    root.read("wall_thickness", p.wall_thickness, Range::positive());
    root.read("wall_height", p.wall_height, Range::positive());
    root.read("tag_size", p.tag_size, Range::positive());
    root.read("tag_z", p.tag_z, Range::positive());
    if (const auto search = root.find("search")) {
      search->expect_keys({"victims", "features", "radius", "probability", "victim_tag_size",
                           "victim_tag_z", "victim_view_far", "keep_lone_features"});
      SearchParams& sp = p.search;
      sp.victims = search->at("victims").as_int(Range::closed(1, 10));
      const YamlValue features = search->at("features");
      if (!features.is_sequence() || features.items().size() != kFeatureClassCount)
        features.fail("expected [blood, clothing, paint, rubble]: a count per feature class");
      for (int c = 0; c < kFeatureClassCount; ++c)
        sp.features[static_cast<std::size_t>(c)] =
            features.items()[static_cast<std::size_t>(c)].as_int(Range::at_least(0));
      search->read("radius", sp.radius, Range::positive());
      search->read("probability", sp.probability, Range::closed(0.0, 1.0));
      search->read("victim_tag_size", sp.victim_tag_size, Range::positive());
      search->read("victim_tag_z", sp.victim_tag_z, Range::positive());
      search->read("victim_view_far", sp.victim_view_far, Range::positive());
      if (const auto keep = search->find("keep_lone_features"))
        sp.keep_lone_features = keep->as_bool();
    }
    set.train_seeds = read_seeds(root, "train_seeds");
    set.test_seeds = read_seeds(root, "test_seeds");
    for (const YamlValue& item : root.items_of("test_seeds"))
      if (std::find(set.train_seeds.begin(), set.train_seeds.end(),
                    static_cast<std::uint64_t>(item.as_int())) != set.train_seeds.end())
        item.fail("seed " + item.as_string() +
                  " is also a training seed (test seeds are held out)");
    validate_generator_params(p, path + ":" + std::to_string(root.line()));
    return set;
  } catch (const YAML::Exception& e) {
    throw yaml_error(path, e);
  }
}

GeneratorParams load_generator_params(const std::string& path) {
  return load_world_set(path).params;
}

}  // namespace sar::world
