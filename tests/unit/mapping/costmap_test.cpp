// The costmap: exact ray tracing, marking and clearing policy, footprint, edges, coordinates.
#include "engine/mapping/costmap.h"

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "tests/unit/mapping/scan_fixture.h"

namespace sar::mapping {
namespace {

using test::beams;
using test::box;
using test::kNoReturn;

constexpr std::uint8_t kFree = Costmap::kFree;
constexpr std::uint8_t kLethal = Costmap::kLethal;
constexpr std::uint8_t kUnknown = Costmap::kUnknown;

/// A 10 x 10 map of 0.5 m cells over [0, 5] x [0, 5] (every edge exactly representable).
Costmap small_map() { return Costmap(box(0.0, 0.0, 5.0, 5.0), 0.5); }

/// Every cell not listed is unknown; listed cells hold their value.
void expect_cells(const Costmap& map, const std::set<std::pair<int, int>>& free_cells,
                  const std::set<std::pair<int, int>>& lethal_cells) {
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const std::uint8_t expected = free_cells.count({x, y})     ? kFree
                                    : lethal_cells.count({x, y}) ? kLethal
                                                                 : kUnknown;
      EXPECT_EQ(map.at(x, y), expected) << "cell (" << x << ", " << y << ")";
    }
  }
  EXPECT_EQ(map.known_cells(), static_cast<int>(free_cells.size() + lethal_cells.size()));
}

TEST(Costmap, SingleBeamClearsExactlyTheCellsItCrossesAndMarksTheHitCell) {
  Costmap map = small_map();
  // From grid point (1.5, 2.5) to (7.5, 5.5): y = 2.5 + (x - 1.5) / 2, crossing x = 2..7 at
  // y = 2.75, 3.25, 3.75, 4.25, 4.75, 5.25 and y = 3, 4, 5 at x = 2.5, 4.5, 6.5.
  const Eigen::Vector2d origin(0.75, 1.25);
  const double direction = std::atan2(1.5, 3.0);
  const double bearing = 0.3;
  const auto range = static_cast<float>(std::hypot(3.0, 1.5));
  map.update(origin, direction - bearing, beams({{bearing, range}}, 10.0));
  expect_cells(map, {{1, 2}, {2, 2}, {2, 3}, {3, 3}, {4, 3}, {4, 4}, {5, 4}, {6, 4}, {6, 5}},
               {{7, 5}});
}

/// Parameter interval [t_in, t_out] of o + t d, 0 <= t <= len, inside box grown by margin
/// (t_in > t_out when they miss).
std::pair<double, double> overlap(const Eigen::AlignedBox2d& box, double margin,
                                  const Eigen::Vector2d& o, const Eigen::Vector2d& d, double len) {
  double t_in = 0.0, t_out = len;
  for (int k = 0; k < 2; ++k) {
    const double lo = box.min()[k] - margin, hi = box.max()[k] + margin;
    if (d[k] == 0.0) {
      if (o[k] < lo || o[k] > hi) return {1.0, 0.0};
      continue;
    }
    double t0 = (lo - o[k]) / d[k], t1 = (hi - o[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
  }
  return {t_in, t_out};
}

TEST(Costmap, RandomBeamsClearExactlyTheCellsTheyCross) {
  // Brute force: a cell the segment runs through for more than 1e-7 m must be cleared (or be the
  // marked end cell), a cell it misses by more than 1e-7 m must stay unknown; grazes in between
  // are either.
  Costmap map = small_map();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0.1, 4.9), angle(-sar::kPi, sar::kPi), len(0.0, 6.0);
  const Eigen::AlignedBox2d whole = box(0.0, 0.0, 5.0, 5.0);
  for (int ray = 0; ray < 2000; ++ray) {
    const Eigen::Vector2d o(pos(rng), pos(rng));
    const double a = angle(rng);
    const auto range = static_cast<float>(len(rng));
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    const Eigen::Vector2d e = o + static_cast<double>(range) * d;
    map.reset();
    map.update(o, a, beams({{0.0, range}}, 10.0));
    const bool inside = whole.contains(e) && e.x() < 5.0 && e.y() < 5.0;
    const auto end = map.world_to_cell(e);
    for (int y = 0; y < map.height(); ++y) {
      for (int x = 0; x < map.width(); ++x) {
        const Eigen::Vector2d c0 = map.cell_to_world(x, y) - Eigen::Vector2d(0.25, 0.25);
        const Eigen::AlignedBox2d cell(c0, c0 + Eigen::Vector2d(0.5, 0.5));
        const auto [in, out] = overlap(cell, 0.0, o, d, static_cast<double>(range));
        const auto [in_grown, out_grown] = overlap(cell, 1e-7, o, d, static_cast<double>(range));
        const std::uint8_t got = map.at(x, y);
        if (inside && end && *end == Eigen::Vector2i(x, y)) {
          EXPECT_EQ(got, kLethal) << "ray " << ray << " end cell (" << x << ", " << y << ")";
        } else if (out - in > 1e-7) {
          EXPECT_EQ(got, kFree) << "ray " << ray << " crossed cell (" << x << ", " << y << ")";
        } else if (in_grown > out_grown) {
          EXPECT_EQ(got, kUnknown) << "ray " << ray << " missed cell (" << x << ", " << y << ")";
        }
      }
    }
    ASSERT_FALSE(HasFailure()) << "origin " << o.transpose() << ", angle " << a << ", range "
                               << range;
  }
}

TEST(Costmap, NoReturnBeamClearsOutToRangeMax) {
  Costmap map = small_map();
  map.update({0.3, 0.3}, 0.0, beams({{0.0, kNoReturn}}, 2.0));  // ends at x = 2.3, cell 4
  expect_cells(map, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}, {});
}

TEST(Costmap, RangeBeyondRangeMaxClearsWithoutMarking) {
  Costmap map = small_map();
  map.update({0.3, 0.3}, 0.0, beams({{0.0, 3.0f}}, 2.0));
  expect_cells(map, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}, {});
}

TEST(Costmap, NanBeamIsSkipped) {
  Costmap map = small_map();
  map.update({0.3, 0.3}, 0.0, beams({{0.0, std::numeric_limits<float>::quiet_NaN()}}, 2.0));
  EXPECT_EQ(map.known_cells(), 0);
}

TEST(Costmap, TooNearBeamNeitherClearsThroughItsObstacleNorMarksIt) {
  Costmap map = small_map();
  map.update({0.3, 0.3}, 0.0, beams({{0.0, 1.0f}}, 2.0));  // marks the cell at x = 1.3
  const int known = map.known_cells();
  map.update({0.3, 0.3}, 0.0, beams({{0.0, -std::numeric_limits<float>::infinity()}}, 2.0));
  EXPECT_EQ(map.known_cells(), known);
  expect_cells(map, {{0, 0}, {1, 0}}, {{2, 0}});
}

TEST(Costmap, LaterRayThroughAnEarlierMarkClearsIt) {
  Costmap map = small_map();
  map.update({0.25, 0.25}, 0.0, beams({{0.0, 1.0f}}, 5.0));  // hit at x = 1.25: cell 2
  EXPECT_EQ(map.at(2, 0), kLethal);
  map.update({0.25, 0.25}, 0.0, beams({{0.0, 3.0f}}, 5.0));  // hit at x = 3.25: cell 6
  expect_cells(map, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}}, {{6, 0}});
}

TEST(Costmap, MarksOfAScanSurviveItsOwnBeamsClearing) {
  Costmap map = small_map();
  // The long beam comes first and passes through the short beam's hit cell.
  map.update({0.25, 0.25}, 0.0, beams({{0.0, 3.0f}, {0.0, 1.0f}}, 5.0));
  expect_cells(map, {{0, 0}, {1, 0}, {3, 0}, {4, 0}, {5, 0}}, {{2, 0}, {6, 0}});
}

TEST(Costmap, ScansWithNewBearingsAreTracedAlongThem) {
  Costmap map = small_map();
  map.update({0.25, 0.25}, 0.0, beams({{0.0, 1.0f}}, 5.0));
  map.update({0.25, 0.25}, 0.0, beams({{sar::kPi / 2, 1.0f}}, 5.0));  // same size, new bearing
  expect_cells(map, {{0, 0}, {1, 0}, {0, 1}}, {{2, 0}, {0, 2}});
}

TEST(Costmap, RaysThatLeaveTheMapStopAtItsEdge) {
  Costmap map = small_map();
  const double kPi = sar::kPi;
  map.update({2.6, 2.6}, 0.0,
             beams({{0.0, 100.0f},
                    {kPi / 2, kNoReturn},
                    {kPi, 1e6f},
                    {-kPi / 2, 100.0f},
                    {kPi / 4, 100.0f},
                    {-3 * kPi / 4, kNoReturn},
                    {0.3, 100.0f},
                    {2.0, 100.0f}},
                   100.0));
  EXPECT_EQ(map.count(kLethal), 0);
  for (int i = 0; i < map.width(); ++i) {
    EXPECT_EQ(map.at(i, 5), kFree) << "row 5, column " << i;
    EXPECT_EQ(map.at(5, i), kFree) << "column 5, row " << i;
    EXPECT_EQ(map.at(i, i), kFree) << "diagonal " << i;
  }
  EXPECT_EQ(map.known_cells(), map.count(kFree));
}

TEST(Costmap, RayEndingExactlyOnTheMapEdgeIsNotMarked) {
  Costmap map = small_map();
  map.update({2.25, 0.25}, 0.0, beams({{0.0, 2.75f}}, 10.0));  // ends at x = 5.0, the edge
  expect_cells(map, {{4, 0}, {5, 0}, {6, 0}, {7, 0}, {8, 0}, {9, 0}}, {});
}

TEST(Costmap, ScanFromOffTheMapChangesNothing) {
  Costmap map = small_map();
  map.update({-1.0, 2.0}, 0.0, beams({{0.0, 3.0f}, {0.1, kNoReturn}}, 5.0));
  map.update({2.0, 5.0}, -sar::kPi / 2, beams({{0.0, 3.0f}}, 5.0));  // on the north edge
  EXPECT_EQ(map.known_cells(), 0);
}

TEST(Costmap, ClearFootprintFreesTheRobotDisc) {
  Costmap map(box(-2.0, -2.0, 2.0, 2.0), 0.05);
  map.set(40, 40, kLethal);  // under the robot: freed
  const Eigen::Vector2d centre(0.013, -0.021);
  const double radius = 0.176;
  map.clear_footprint(centre, radius);
  int inside = 0;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const bool in_disc = (map.cell_to_world(x, y) - centre).norm() <= radius;
      inside += in_disc;
      EXPECT_EQ(map.at(x, y), in_disc ? kFree : kUnknown) << "cell (" << x << ", " << y << ")";
    }
  }
  EXPECT_GT(inside, 30);
  EXPECT_EQ(map.known_cells(), inside);
  EXPECT_EQ(map.count(kLethal), 0);
}

TEST(Costmap, TinyFootprintStillFreesItsOwnCell) {
  Costmap map = small_map();
  map.clear_footprint({1.1, 1.1}, 0.0);  // cell (2, 2), centre 0.15 m away
  expect_cells(map, {{2, 2}}, {});
}

TEST(Costmap, MapSpansTheWorldBounds) {
  const Costmap room(test::paper_room(), MappingConfig{});
  EXPECT_EQ(room.width(), 208);  // 10.4 m / 0.05 m, not 209 from rounding
  EXPECT_EQ(room.height(), 208);
  EXPECT_EQ(room.geometry().origin, Eigen::Vector2d(-5.2, -5.2));
  EXPECT_EQ(room.known_cells(), 0);
  EXPECT_EQ(room.count(kUnknown), 208 * 208);
  const Costmap odd(box(0.0, 0.0, 1.01, 0.5), 0.5);
  EXPECT_EQ(odd.width(), 3);
  EXPECT_EQ(odd.height(), 1);
}

TEST(Costmap, WorldToCellRoundTrips) {
  const Costmap map(test::paper_room(), MappingConfig{});
  for (int y = 0; y < map.height(); y += 7) {
    for (int x = 0; x < map.width(); x += 5) {
      const auto cell = map.world_to_cell(map.cell_to_world(x, y));
      ASSERT_TRUE(cell);
      EXPECT_EQ(*cell, Eigen::Vector2i(x, y));
    }
  }
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(-5.2, -5.2),
                                   Eigen::Vector2d(3.1234, -4.987), Eigen::Vector2d(5.19, 5.19)}) {
    const auto cell = map.world_to_cell(p);
    ASSERT_TRUE(cell) << p.transpose();
    const Eigen::Vector2d back = map.cell_to_world(cell->x(), cell->y());
    EXPECT_LE((back - p).cwiseAbs().maxCoeff(), 0.5 * map.resolution() + 1e-12) << p.transpose();
  }
  EXPECT_EQ(map.world_to_cell({-5.2, -5.2}), Eigen::Vector2i(0, 0));
  EXPECT_FALSE(map.world_to_cell({5.2, 0.0}));  // the east edge belongs to no cell
  EXPECT_FALSE(map.world_to_cell({0.0, -5.21}));
  EXPECT_FALSE(map.world_to_cell({std::nan(""), 0.0}));
}

TEST(Costmap, ResetForgetsEverything) {
  Costmap map = small_map();
  map.update({0.3, 0.3}, 0.5, beams({{0.0, 2.0f}, {0.2, kNoReturn}}, 4.0));
  ASSERT_GT(map.known_cells(), 0);
  map.reset();
  EXPECT_EQ(map.known_cells(), 0);
  EXPECT_EQ(map.count(kUnknown), map.width() * map.height());
}

TEST(Costmap, KnownCountMatchesAFullCountAfterRealScans) {
  const world::RayCaster caster(test::paper_room());
  Costmap map(test::paper_room(), MappingConfig{});
  sensors::LaserScan scan;
  for (const Pose2& pose : {Pose2{-4.0, -4.0, 0.785}, Pose2{3.0, 2.0, 1.6}, Pose2{0.0, 3.0, -2.9},
                            Pose2{-3.0, 0.5, 3.1}}) {
    const test::ScanOrigin at = test::kinect_origin(pose);
    test::kinect_scan(caster, at, scan);
    map.update(at.origin, at.heading, scan);
    map.clear_footprint(pose.position(), 0.176);
    EXPECT_EQ(map.known_cells(), map.count(kFree) + map.count(kLethal));
  }
  EXPECT_GT(map.count(kLethal), 100);
}

TEST(Costmap, AssignTakesBackItsOwnCellsAndRefusesOthersWithoutChangingAnything) {
  Costmap map = small_map();
  map.set(1, 2, kFree);
  map.set(3, 4, kLethal);
  const std::string saved(map.cells());
  ASSERT_EQ(saved.size(), 100u);
  Costmap other = small_map();
  other.assign(saved);
  expect_cells(other, {{1, 2}}, {{3, 4}});

  std::string bad = saved;
  bad[99] = 7;  // not a costmap_2d value
  EXPECT_THROW(other.assign(bad), Error);
  EXPECT_THROW(other.assign(saved.substr(0, 99)), Error);
  expect_cells(other, {{1, 2}}, {{3, 4}});
}

}  // namespace
}  // namespace sar::mapping

namespace sar::mapping {
namespace {

// A 40 x 40 m world at the paper's 0.05 m: 800 x 800 cells; a scan near the far (north-east)
// corner marks and clears the cells it should there, and nothing else.
TEST(Costmap, A40MWorldHas800By800CellsAndAScanAtItsFarCornerMapsTheRightCells) {
  Costmap map(box(-20.0, -20.0, 20.0, 20.0), 0.05);
  ASSERT_EQ(map.width(), 800);
  ASSERT_EQ(map.height(), 800);
  // From (19.02, 19.02), cell (780, 780): a hit 0.5 m east, at x = 19.52 (cell 790), and a beam
  // north with no return that runs off the grid's north edge (row 799) and marks nothing.
  map.update({19.02, 19.02}, 0.0, beams({{0.0, 0.5F}, {sar::kPi / 2, kNoReturn}}, 2.0));
  std::set<std::pair<int, int>> free_cells, lethal_cells{{790, 780}};
  for (int x = 780; x < 790; ++x) free_cells.insert({x, 780});
  for (int y = 780; y < 800; ++y) free_cells.insert({780, y});
  for (int y = 770; y < 800; ++y)
    for (int x = 770; x < 800; ++x) {
      const std::uint8_t expected = free_cells.count({x, y})     ? kFree
                                    : lethal_cells.count({x, y}) ? kLethal
                                                                 : kUnknown;
      EXPECT_EQ(map.at(x, y), expected) << "cell (" << x << ", " << y << ")";
    }
  EXPECT_EQ(map.known_cells(), 30);  // nothing outside the window above
  // The journal holds each newly known cell once.
  EXPECT_EQ(map.changes().size(), 30U);
}

// The journal lists every change of known-ness, in order, and only those: replaying it on a copy
// of the map from before gives the map's known-ness now. reset(), assign() and copies start new
// epochs with empty journals.
TEST(Costmap, ItsJournalReplaysEveryChangeOfKnownness) {
  Costmap map(box(0.0, 0.0, 10.0, 10.0), 0.1);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(0.5, 9.5), angle(-sar::kPi, sar::kPi), range(0.0, 6.0);
  std::uniform_int_distribution<int> cell(0, 99);
  std::vector<std::uint8_t> before(map.data(), map.data() + 10000);
  const std::uint64_t epoch = map.epoch();
  for (int k = 0; k < 200; ++k) {
    if (k % 3 == 0) {
      const std::uint8_t v = k % 2 == 0 ? kUnknown : (k % 5 == 0 ? kLethal : kFree);
      map.set(cell(rng), cell(rng), v);
    } else if (k % 7 == 0) {
      map.clear_footprint({pos(rng), pos(rng)}, 0.3);
    } else {
      std::vector<std::pair<double, float>> b;
      for (int i = 0; i < 40; ++i)
        b.emplace_back(-0.5 + 0.025 * i, i % 9 == 0 ? kNoReturn : static_cast<float>(range(rng)));
      map.update({pos(rng), pos(rng)}, angle(rng), beams(b, 4.0));
    }
  }
  EXPECT_EQ(map.epoch(), epoch);
  for (const int c : map.changes()) {
    const int i = c >= 0 ? c : ~c;
    before[static_cast<std::size_t>(i)] = map.data()[i];
  }
  for (int i = 0; i < 10000; ++i)
    ASSERT_EQ(before[static_cast<std::size_t>(i)] == kUnknown, map.data()[i] == kUnknown) << i;

  const Costmap copy = map;
  EXPECT_NE(copy.epoch(), map.epoch());
  EXPECT_TRUE(copy.changes().empty());
  map.reset();
  EXPECT_NE(map.epoch(), epoch);
  EXPECT_TRUE(map.changes().empty());
  const std::uint64_t after_reset = map.epoch();
  map.assign(copy.cells());
  EXPECT_NE(map.epoch(), after_reset);
  EXPECT_TRUE(map.changes().empty());
}

}  // namespace
}  // namespace sar::mapping
