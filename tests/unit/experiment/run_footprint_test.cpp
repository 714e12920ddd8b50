// What a run will hold is known before it allocates: a world or resolution whose cost-map would
// exceed the limit is refused naming the world, the config and the numbers.
#include "engine/experiment/run_footprint.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/core/resource_limits.h"
#include "tests/support/error_message.h"

namespace sar::experiment {
namespace {

world::World room(double side) {
  world::World w;
  w.name = "room";
  w.source = "room.yaml";
  w.bounds = Eigen::AlignedBox2d(Eigen::Vector2d(-side / 2, -side / 2),
                                 Eigen::Vector2d(side / 2, side / 2));
  return w;
}

TEST(RunFootprint, ThePapersRoomIsSmall) {
  Config c;
  const RunFootprint f = run_footprint(room(10.4), c);
  EXPECT_EQ(f.map_cells, 208 * 208);
  EXPECT_EQ(f.parameters, 53 * 26 + 27 * 8);
  EXPECT_LT(f.bytes, 64.0 * 1024 * 1024);
  EXPECT_NO_THROW(check_run_fits(room(10.4), c));
}

TEST(RunFootprint, AMapBeyondTheLimitIsRefusedWithItsNumbers) {
  Config c;
  c.source = "paper.yaml";
  const std::string m =
      test::error_message_of([&] { check_run_fits(room(1000.4), c); }, "a 1000 m room");
  EXPECT_EQ(m,
            "room.yaml (1000 x 1000 m) at mapping.resolution 0.05 m of paper.yaml: the cost-map "
            "would be 20,008 x 20,008 = 400,320,064 cells; sar maps at most 33,554,432 (about "
            "290 x 290 m at this resolution): use a coarser mapping.resolution or a smaller "
            "world");
  c.mapping.resolution = 1e-300;
  EXPECT_NE(
      test::error_message_of([&] { check_run_fits(room(10.4), c); }, "1e-300 m").find("over 2^63"),
      std::string::npos);
}

TEST(RunFootprint, AtTheLimitAWorldStillFits) {
  Config c;
  c.mapping.resolution = 0.05;
  EXPECT_NO_THROW(check_run_fits(room(0.05 * 5792 - 1e-6), c));
  EXPECT_THROW(check_run_fits(room(0.05 * 5793), c), InputError);
}

}  // namespace
}  // namespace sar::experiment
