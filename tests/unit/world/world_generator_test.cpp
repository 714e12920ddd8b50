// The world generator: over 500 seeds of the three shipped sets every world loads, its doors are
// at least 1 m wide, its robot-inflated free space is one component holding the start, every tag
// can be seen from reachable free space within 3 m and the valid pair count is exact; the same
// seed gives the same bytes. Each invariant is recomputed here, independently of the generator
// (its own raster, flood fill and view sampling; the engine's ray cast for line of sight). And
// the set loader's located errors.
#include "engine/world/world_generator.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/world/ray_cast.h"
#include "engine/world/world_loader.h"
#include "tests/support/error_message.h"

namespace sar::world {
namespace {

constexpr double kRadius = 0.176;  // the Kobuki's

std::string set_path(const std::string& name) {
  return std::string(SAR_SOURCE_DIR) + "/assets/worlds/sets/" + name + ".yaml";
}

/// Distance from p to the obstacle's footprint (0 inside), computed here rather than by Obstacle.
double distance_to(const Obstacle& o, const Eigen::Vector2d& p) {
  const double c = std::cos(o.yaw), s = std::sin(o.yaw);
  const Eigen::Vector2d d = p - o.center;
  const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const double qx = std::max(std::abs(local.x()) - 0.5 * o.size.x(), 0.0);
  const double qy = std::max(std::abs(local.y()) - 0.5 * o.size.y(), 0.0);
  return std::hypot(qx, qy);
}

/// Free space grown by the robot on a 4 cm raster, flood-filled from the start.
struct FreeSpace {
  static constexpr double kCell = 0.04;
  Eigen::Vector2d origin;
  int nx = 0, ny = 0;
  std::vector<char> free, reached;
  int free_cells = 0, reached_cells = 0;

  explicit FreeSpace(const World& w) : origin(w.bounds.min()) {
    nx = static_cast<int>(w.bounds.sizes().x() / kCell) + 1;
    ny = static_cast<int>(w.bounds.sizes().y() / kCell) + 1;
    free.assign(static_cast<std::size_t>(nx * ny), 1);
    reached.assign(free.size(), 0);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (!w.bounds.contains(centre(i, j))) free[index(i, j)] = 0;
    for (const Obstacle& o : w.obstacles) {
      const double c = std::abs(std::cos(o.yaw)), s = std::abs(std::sin(o.yaw));
      const double rx = 0.5 * (c * o.size.x() + s * o.size.y()) + kRadius;
      const double ry = 0.5 * (s * o.size.x() + c * o.size.y()) + kRadius;
      const int i0 = std::max(0, cell(o.center.x() - rx, origin.x()));
      const int i1 = std::min(nx - 1, cell(o.center.x() + rx, origin.x()));
      const int j0 = std::max(0, cell(o.center.y() - ry, origin.y()));
      const int j1 = std::min(ny - 1, cell(o.center.y() + ry, origin.y()));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
          if (distance_to(o, centre(i, j)) < kRadius) free[index(i, j)] = 0;
    }
    for (const char f : free) free_cells += f;
    std::deque<std::pair<int, int>> queue;
    const auto visit = [&](int i, int j) {
      if (i < 0 || j < 0 || i >= nx || j >= ny || !free[index(i, j)] || reached[index(i, j)])
        return;
      reached[index(i, j)] = 1;
      ++reached_cells;
      queue.emplace_back(i, j);
    };
    visit(cell(w.start.x, origin.x()), cell(w.start.y, origin.y()));
    while (!queue.empty()) {
      const auto [i, j] = queue.front();
      queue.pop_front();
      visit(i + 1, j);
      visit(i - 1, j);
      visit(i, j + 1);
      visit(i, j - 1);
    }
  }
  static int cell(double v, double o) { return static_cast<int>(std::floor((v - o) / kCell)); }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j * nx + i); }
  Eigen::Vector2d centre(int i, int j) const {
    return origin + kCell * Eigen::Vector2d(i + 0.5, j + 0.5);
  }
  bool reachable(const Eigen::Vector2d& p) const {
    const int i = cell(p.x(), origin.x()), j = cell(p.y(), origin.y());
    return i >= 0 && j >= 0 && i < nx && j < ny && reached[index(i, j)];
  }
};

/// A reachable point near-far m in front of the tag, within 45° of its normal, that sees its
/// centre.
bool seen_within(const World& w, const FreeSpace& fs, const Tag& t, double near, double far) {
  const Eigen::Vector2d c = t.center.head<2>();
  for (double d = near; d <= far + 1e-9; d += 0.05)
    for (double deg = -45.0; deg <= 45.0 + 1e-9; deg += 2.5) {
      const double a = deg * std::acos(-1.0) / 180.0;
      const Eigen::Vector2d p = c + d * (std::cos(a) * t.normal + std::sin(a) * t.right);
      if (!fs.reachable(p)) continue;
      const Eigen::Vector2d to = c - p;
      if (!cast_ray(w, p, to.normalized(), to.norm() - 1e-6)) return true;
    }
  return false;
}

/// A reachable point 0.8-3 m in front of the tag, within 45° of its normal, that sees its centre.
bool seen_from_free_space(const World& w, const FreeSpace& fs, const Tag& t) {
  return seen_within(w, fs, t, 0.8, 3.0);
}

/// The narrowest gap in front of a wall's end faces (its doors and other openings).
struct Opening {
  double width = std::numeric_limits<double>::infinity();  ///< +inf when there is none
  std::string at;                                          ///< "<wall> <face>"
};

Opening narrowest_opening(const World& w) {
  Opening narrowest;
  for (const Obstacle& o : w.obstacles) {
    if (o.kind != ObstacleKind::Wall) continue;
    const bool along_x = o.size.x() > o.size.y();
    const std::array<Face, 2> ends =
        along_x ? std::array{Face::PosX, Face::NegX} : std::array{Face::PosY, Face::NegY};
    for (const Face f : ends) {
      const FaceFrame ff = o.face(f);
      const auto hit = cast_ray(w, ff.center, ff.normal, 5.0);
      if (hit && hit->distance > 1e-6 && hit->distance < narrowest.width)
        narrowest = {hit->distance, o.name + " " + face_name(f)};
    }
  }
  return narrowest;
}

struct Sweep {
  std::string set;
  std::uint64_t first_seed;
  int count;
};

TEST(WorldGenerator, FiveHundredSeedsGiveLoadableReachableWorldsWithVisibleTagsAndWideDoors) {
  const auto t0 = std::chrono::steady_clock::now();
  int worlds = 0;
  for (const Sweep& sw : {Sweep{"small", 1, 300}, Sweep{"medium", 1, 150}, Sweep{"large", 1, 50}}) {
    const WorldSet set = load_world_set(set_path(sw.set));
    int rooms_min = 1000, rooms_max = 0;
    for (std::uint64_t seed = sw.first_seed; seed < sw.first_seed + sw.count; ++seed) {
      SCOPED_TRACE(sw.set + " seed " + std::to_string(seed));
      const GeneratedWorld g = generate(set.params, seed);
      World w;
      ASSERT_NO_THROW(w = parse_world(g.yaml, "generated.yaml", kRadius));
      ++worlds;
      rooms_min = std::min(rooms_min, g.rooms);
      rooms_max = std::max(rooms_max, g.rooms);
      EXPECT_GE(g.rooms, set.params.rooms_min);
      EXPECT_LE(g.rooms, set.params.rooms_max);
      EXPECT_EQ(g.doors, g.rooms - 1);
      const Opening door = narrowest_opening(w);
      EXPECT_GE(door.width, 1.0 - 1e-9) << "at " << door.at;
      const FreeSpace fs(w);
      EXPECT_GT(fs.reached_cells, 0);
      EXPECT_EQ(fs.reached_cells, fs.free_cells) << "free space is not one component";
      for (const Tag& t : w.tags)
        EXPECT_TRUE(seen_from_free_space(w, fs, t)) << "tag " << t.id << " is seen from nowhere";
      EXPECT_EQ(static_cast<int>(w.pairs.size()), set.params.pairs);
      EXPECT_EQ(w.valid_pair_count(), set.params.valid_pairs);
      EXPECT_EQ(w.tags.size(), 2 * w.pairs.size());
      const Eigen::AlignedBox2d outer(
          Eigen::Vector2d(-0.5 * set.params.width - 0.2, -0.5 * set.params.height - 0.2),
          Eigen::Vector2d(0.5 * set.params.width + 0.2, 0.5 * set.params.height + 0.2));
      EXPECT_TRUE(w.bounds.isApprox(outer));
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_LT(rooms_min, rooms_max) << sw.set << ": the room count never varies";
  }
  EXPECT_EQ(worlds, 500);
  std::cout << "500 worlds generated and checked in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s\n";
}

TEST(WorldGenerator, TheSameSeedGivesTheSameBytesAndAnotherSeedAnotherWorld) {
  for (const char* name : {"small", "medium", "large"}) {
    const GeneratorParams p = load_generator_params(set_path(name));
    for (std::uint64_t seed = 7; seed < 12; ++seed) {
      const std::string a = generate_world_yaml(p, seed);
      EXPECT_EQ(a, generate_world_yaml(p, seed)) << name << " seed " << seed;
      EXPECT_NE(a, generate_world_yaml(p, seed + 1)) << name << " seed " << seed;
    }
  }
}

TEST(WorldGenerator, TheHeaderSaysHowToRegenerate) {
  const GeneratorParams p = load_generator_params(set_path("small"));
  const std::string y = generate_world_yaml(p, 42);
  EXPECT_NE(y.find("version " + std::to_string(kGeneratorVersion) + ", seed 42"),
            std::string::npos);
  EXPECT_NE(y.find("# Regenerate with: sar world generate --set "), std::string::npos) << y;
  EXPECT_EQ(generate_world(p, 42).name, "small_42");
}

TEST(WorldGenerator, OverridesChangeTheWorld) {
  GeneratorParams p = load_generator_params(set_path("medium"));
  p.pairs = 4;
  p.valid_pairs = 1;
  p.rooms_min = p.rooms_max = 5;
  p.width = 16.0;
  p.height = 12.0;
  const GeneratedWorld g = generate(p, 3);
  const World w = parse_world(g.yaml, "w.yaml");
  EXPECT_EQ(g.rooms, 5);
  EXPECT_EQ(w.pairs.size(), 4u);
  EXPECT_EQ(w.valid_pair_count(), 1);
  EXPECT_NEAR(w.bounds.sizes().x(), 16.4, 1e-9);
  EXPECT_NEAR(w.bounds.sizes().y(), 12.4, 1e-9);
}

TEST(WorldGenerator, ImpossibleParametersAreInputErrors) {
  const GeneratorParams base = load_generator_params(set_path("small"));
  const auto error_of = [](const GeneratorParams& p) {
    return test::error_message_of([&] { generate(p, 1); }, p.name);
  };
  GeneratorParams p = base;
  p.valid_pairs = p.pairs + 1;
  EXPECT_NE(error_of(p).find("valid pairs 11 must be in [0, pairs = 10]"), std::string::npos);
  p = base;
  p.door_min = 0.8;
  EXPECT_NE(error_of(p).find("below 1 m"), std::string::npos);
  p = base;
  p.rooms_min = p.rooms_max = 30;
  EXPECT_NE(error_of(p).find("do not fit"), std::string::npos);
  p = base;
  p.pairs = 11;
  EXPECT_NE(error_of(p).find("pairs 11 must be in [1, 10]"), std::string::npos);
  p = base;
  p.width = 2.0;
  EXPECT_NE(error_of(p).find("each side must be in [3, 200] m"), std::string::npos);
}

/// Floor distance between two tags' centres.
double apart(const Tag& a, const Tag& b) {
  return (a.center.head<2>() - b.center.head<2>()).norm();
}

TEST(WorldGenerator, SearchSetsPutVictimsNearPredictiveFeaturesAtTheirRateAndNeverNearDecoys) {
  // Recomputed here from the tags' positions: every victim either lies within the radius of a
  // predictive feature (with the set's probability) or farther than it from every feature; no
  // victim lies within it of a decoy; the counts and id ranges are the set's; victim tags are
  // seen from reachable free space within 1.5 m, features within 3 m; the plan stays one
  // reachable component. Some victims near a feature are out of its line of sight.
  struct SearchSweep {
    std::string set;
    int count;
  };
  for (const SearchSweep& sw :
       {SearchSweep{"search_small", 60}, SearchSweep{"search_medium", 30},
        SearchSweep{"search_control_medium", 30}, SearchSweep{"search_large", 6}}) {
    const WorldSet set = load_world_set(set_path(sw.set));
    const SearchParams& sp = set.params.search;
    ASSERT_GT(sp.victims, 0) << sw.set;
    int victims = 0, near = 0, near_hidden = 0;
    for (std::uint64_t seed = 3000; seed < 3000 + static_cast<std::uint64_t>(sw.count); ++seed) {
      SCOPED_TRACE(sw.set + " seed " + std::to_string(seed));
      const World w = parse_world(generate_world_yaml(set.params, seed), "g.yaml", kRadius);
      const FreeSpace fs(w);
      EXPECT_EQ(fs.reached_cells, fs.free_cells) << "free space is not one component";
      EXPECT_DOUBLE_EQ(w.victim_radius, sp.radius);
      std::array<int, kFeatureClassCount> per_class{};
      std::vector<const Tag*> victim_tags, predictive, decoys;
      for (const Tag& t : w.tags) {
        if (t.kind == TagKind::Victim) {
          victim_tags.push_back(&t);
          EXPECT_DOUBLE_EQ(t.size, sp.victim_tag_size);
          EXPECT_TRUE(seen_within(w, fs, t, 0.8, 1.5)) << "victim " << t.id << " seen from nowhere";
        } else {
          ASSERT_EQ(t.kind, TagKind::Feature) << "tag " << t.id;
          ++per_class[static_cast<std::size_t>(t.feature_class)];
          (kFeatureClasses[t.feature_class].predictive ? predictive : decoys).push_back(&t);
          EXPECT_DOUBLE_EQ(t.size, set.params.tag_size);
          EXPECT_TRUE(seen_within(w, fs, t, 0.8, 3.0))
              << "feature " << t.id << " seen from nowhere";
        }
      }
      // Decoys as many as asked; predictive features too, or, without lone ones, at most that.
      for (int c = 0; c < kFeatureClassCount; ++c) {
        const int asked = sp.features[static_cast<std::size_t>(c)];
        if (kFeatureClasses[c].predictive && !sp.keep_lone_features)
          EXPECT_LE(per_class[static_cast<std::size_t>(c)], asked);
        else
          EXPECT_EQ(per_class[static_cast<std::size_t>(c)], asked);
      }
      if (!sp.keep_lone_features)
        for (const Tag* f : predictive) {
          bool has_victim = false;
          for (const Tag* v : victim_tags) has_victim = has_victim || apart(*v, *f) <= sp.radius;
          EXPECT_TRUE(has_victim) << "predictive feature " << f->id << " with no victim near it";
        }
      ASSERT_EQ(static_cast<int>(victim_tags.size()), sp.victims);
      EXPECT_EQ(w.valid_pair_count(), sp.victims);
      for (const Tag* v : victim_tags) {
        ++victims;
        for (const Tag* d : decoys)
          EXPECT_GT(apart(*v, *d), sp.radius) << "victim " << v->id << " near decoy " << d->id;
        const Tag* by = nullptr;
        for (const Tag* f : predictive)
          if (apart(*v, *f) <= sp.radius) by = f;
        if (by) {
          ++near;
          const Eigen::Vector2d from = by->center.head<2>() + 0.05 * by->normal;
          const Eigen::Vector2d to = v->center.head<2>() + 0.05 * v->normal;
          if (cast_ray(w, from, (to - from).normalized(), (to - from).norm())) ++near_hidden;
        } else {
          for (const Tag& f : w.tags) {
            if (f.kind == TagKind::Feature) {
              EXPECT_GT(apart(*v, f), sp.radius) << "victim " << v->id << " near " << f.id;
            }
          }
        }
      }
      if (::testing::Test::HasFailure()) return;
    }
    const double rate = static_cast<double>(near) / victims;
    std::cout << sw.set << ": " << victims << " victims, " << near << " near a predictive feature ("
              << rate << "), " << near_hidden << " of them out of its line of sight\n";
    if (sp.probability == 0.0) {
      EXPECT_EQ(near, 0) << sw.set;
    } else if (victims >= 100) {
      // Binomial: 0.9 of 150-180 draws has a standard deviation of 0.025.
      EXPECT_NEAR(rate, sp.probability, 0.08) << sw.set;
      EXPECT_GT(near_hidden, 0) << sw.set << ": every victim is in its feature's line of sight";
    }
  }
}

TEST(WorldGenerator, SearchWorldsAreDeterministicAndKeepTheirTagsApart) {
  const GeneratorParams p = load_generator_params(set_path("search_medium"));
  for (std::uint64_t seed = 3100; seed < 3104; ++seed) {
    const std::string a = generate_world_yaml(p, seed);
    EXPECT_EQ(a, generate_world_yaml(p, seed)) << seed;
    EXPECT_NE(a, generate_world_yaml(p, seed + 1)) << seed;
    const World w = parse_world(a, "g.yaml", kRadius);
    // Predictive features lie farther than the radius from each other, so that each victim near
    // one is its own.
    for (const Tag& f : w.tags)
      for (const Tag& g : w.tags) {
        if (&f != &g && f.kind == TagKind::Feature && g.kind == TagKind::Feature &&
            kFeatureClasses[f.feature_class].predictive &&
            kFeatureClasses[g.feature_class].predictive) {
          EXPECT_GT(apart(f, g), p.search.radius) << f.id << " and " << g.id;
        }
      }
  }
}

TEST(WorldGenerator, ImpossibleSearchParametersAreInputErrors) {
  GeneratorParams p = load_generator_params(set_path("search_small"));
  const auto error = [](const GeneratorParams& q) {
    return test::error_message_of([&] { validate_generator_params(q, "set"); }, "");
  };
  GeneratorParams q = p;
  q.search.features = {1, 1, 2, 2};
  EXPECT_NE(error(q).find("2 predictive features for 3 victims"), std::string::npos) << error(q);
  q = p;
  q.pairs = 2;
  EXPECT_NE(error(q).find("pairs and valid_pairs must be 0"), std::string::npos) << error(q);
  q = p;
  q.search.features = {41, 2, 2, 2};
  EXPECT_NE(error(q).find("blood 41 must be in [0, 40]"), std::string::npos) << error(q);
  q = p;
  q.search.victim_tag_z = 0.02;
  EXPECT_NE(error(q).find("below the floor"), std::string::npos) << error(q);
  q = p;
  q.search.probability = 0.0;
  q.search.features = {0, 0, 2, 2};  // no predictive feature is needed when none is used
  EXPECT_NO_THROW(validate_generator_params(q, "set"));
}

TEST(WorldSet, TheThreeShippedSetsLoad) {
  for (const auto& [name, w, rooms_min, rooms_max] :
       {std::tuple{"small", 10.0, 1, 3}, std::tuple{"medium", 20.0, 4, 8},
        std::tuple{"large", 40.0, 12, 20}}) {
    const WorldSet s = load_world_set(set_path(name));
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.params.width, w);
    EXPECT_EQ(s.params.height, w);
    EXPECT_EQ(s.params.rooms_min, rooms_min);
    EXPECT_EQ(s.params.rooms_max, rooms_max);
    EXPECT_LE(s.params.pairs, 10);
    EXPECT_EQ(s.train_seeds.size(), 8u);
    EXPECT_EQ(s.test_seeds.size(), 10u);
    EXPECT_EQ(s.train_seeds.front(), 1000u);
    EXPECT_EQ(s.test_seeds.front(), 2000u);
  }
}

/// Writes text to a fresh file and returns load_world_set's error for it.
std::string set_error(const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("sar_world_set_test_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << text;
  const std::string e = test::error_message_of([&] { load_world_set(path.string()); }, text);
  std::filesystem::remove(path);
  if (e.find(".yaml:") == std::string::npos) return e;
  return e.substr(e.find(".yaml:") + 5);  // ":<line>: message"
}

const std::string kGood =
    "name: t\nsize: [10, 10]\nrooms: [1, 3]\npairs: 4\nvalid_pairs: 2\n"
    "train_seeds: [1, 2]\ntest_seeds: [3]\n";

std::string with(const std::string& line, const std::string& replacement) {
  std::string s = kGood;
  const auto at = s.find(line);
  return s.replace(at, line.size(), replacement);
}

TEST(WorldSet, BadInputIsALocatedError) {
  EXPECT_EQ(set_error(kGood + "colour: red\n").rfind(":8: ", 0), 0u)
      << set_error(kGood + "colour: red\n");
  EXPECT_NE(set_error(kGood + "colour: red\n").find("colour"), std::string::npos);
  EXPECT_EQ(set_error(with("valid_pairs: 2", "valid_pairs: 5")),
            ":5: valid_pairs: 5 is more than the 4 pairs");
  EXPECT_EQ(set_error(with("test_seeds: [3]", "test_seeds: [2]")).rfind(":7: ", 0), 0u);
  EXPECT_NE(set_error(with("test_seeds: [3]", "test_seeds: [2]")).find("also a training seed"),
            std::string::npos);
  EXPECT_NE(set_error(with("train_seeds: [1, 2]", "train_seeds: [1, 1]")).find("listed twice"),
            std::string::npos);
  EXPECT_EQ(set_error(with("rooms: [1, 3]", "rooms: [3, 1]")).rfind(":3: rooms: max 1", 0), 0u);
  EXPECT_EQ(set_error(with("pairs: 4", "pairs: 11")), ":4: pairs must be in [0, 10], got 11");
  EXPECT_EQ(set_error(with("pairs: 4\nvalid_pairs: 2", "pairs: 0\nvalid_pairs: 0")),
            ":1: pairs 0 must be in [1, 10]");
  EXPECT_NE(set_error(kGood + "door_width: [0.8, 1.2]\n").find("below 1 m"), std::string::npos);
  EXPECT_EQ(set_error(with("size: [10, 10]\n", "")).rfind(":1: ", 0), 0u);
  EXPECT_NE(set_error(with("size: [10, 10]\n", "")).find("size"), std::string::npos);
  EXPECT_NE(set_error(with("size: [10, 10]", "size: [10, x]")).find(":2: "), std::string::npos);
}

TEST(WorldSet, AMissingFileNamesIt) {
  const std::string e = test::error_message_of([&] { load_world_set("/nonexistent/set.yaml"); },
                                               "/nonexistent/set.yaml");
  EXPECT_NE(e.find("/nonexistent/set.yaml"), std::string::npos);
}

}  // namespace
}  // namespace sar::world
