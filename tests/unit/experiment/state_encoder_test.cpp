#include "engine/experiment/state_encoder.h"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/world/world_loader.h"

namespace sar::experiment {
namespace {

TEST(StateEncoder, PutsEveryInputAtItsDesignIndex) {
  const world::World w =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml");
  const Config config;
  const StateEncoder enc(w, config);
  sensors::Observation o;
  o.pose = Pose2{0.0, 3.0, 0.0};
  o.bumps.right = true;
  o.sectors.assign(11, 2.5);
  o.sectors[0] = 5.0;
  sensors::TagDetection feature;
  feature.id = 8;  // pair 4
  feature.pair = 4;
  feature.role = world::TagRole::Feature;
  feature.distance = 2.0;
  o.tags.push_back(feature);
  mapping::ExplorationStep g;
  g.state.exploring.fill(0.25);
  g.state.sensing.fill(0.75);
  g.exploring_decrease = 0.1;
  g.sensing_increase = -0.2;
  Eigen::VectorXd s;
  enc.encode(o, g, s);
  ASSERT_EQ(s.size(), 44);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(s[2], 1.0);
  EXPECT_DOUBLE_EQ(s[3], 1.0);  // 5 m / range_max
  EXPECT_DOUBLE_EQ(s[4], 0.5);
  EXPECT_DOUBLE_EQ(s[14], 0.25);
  EXPECT_DOUBLE_EQ(s[21], 0.25);
  EXPECT_DOUBLE_EQ(s[22], 0.75);
  EXPECT_DOUBLE_EQ(s[37], 0.75);
  EXPECT_NEAR(s[38], 3.0 / (0.5 * w.bounds.sizes().norm()), 1e-12);
  EXPECT_NEAR(s[39], 0.5, 1e-12);  // straight north of the centre: theta = pi / 2
  EXPECT_DOUBLE_EQ(s[40], 0.1);
  EXPECT_DOUBLE_EQ(s[41], -0.2);
  EXPECT_DOUBLE_EQ(s[42], 5.0 / 10.0);  // (pair 4 + 1) / 10 pairs
  EXPECT_DOUBLE_EQ(s[43], 0.0);
}

}  // namespace
}  // namespace sar::experiment
