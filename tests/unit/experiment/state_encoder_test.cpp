#include "engine/experiment/state_encoder.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "engine/world/world_loader.h"

namespace sar::experiment {
namespace {

TEST(StateEncoder, PutsEveryInputAtItsDesignIndex) {
  const world::World w =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml");
  Config config;
  config.learning.tag_inputs = "index";  // the paper's 44 inputs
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

sensors::TagDetection tag(int id, int pair, world::TagRole role, double distance) {
  sensors::TagDetection t;
  t.id = id;
  t.pair = pair;
  t.role = role;
  t.distance = distance;
  return t;
}

Eigen::VectorXd encoded(const std::string& tag_inputs, const sensors::Observation& o) {
  static const world::World w =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml");
  Config config;
  config.learning.tag_inputs = tag_inputs;
  sensors::Observation obs = o;
  obs.sectors.assign(11, 2.0);
  Eigen::VectorXd s;
  StateEncoder(w, config).encode(obs, mapping::ExplorationStep{}, s);
  return s;
}

TEST(StateEncoder, OneHotGivesTheNearestPairInViewItsOwnSlot) {
  using world::TagRole;
  sensors::Observation o;
  // Pair 3 in view at 2 m, pair 7 in view at 1.5 m, a lone feature of pair 5 nearer still.
  o.tags = {tag(6, 3, TagRole::Feature, 2.0), tag(7, 3, TagRole::Target, 2.1),
            tag(14, 7, TagRole::Feature, 1.6), tag(15, 7, TagRole::Target, 1.5),
            tag(10, 5, TagRole::Feature, 0.9)};
  o.pairs = {3, 7};
  EXPECT_EQ(sensors::nearest_pair(o), 7);
  const Eigen::VectorXd s = encoded("onehot", o);
  ASSERT_EQ(s.size(), kUntaggedInputs + kPairSlots);
  ASSERT_EQ(state_inputs(LearningConfig{}), 52) << "onehot is the default";
  for (int k = 0; k < kPairSlots; ++k)
    EXPECT_EQ(s[kUntaggedInputs + k], k == 7 ? 1.0 : 0.0) << "slot " << k;
  // No pair in view: the nearest tag's pair at half strength; nothing seen: all zero.
  o.pairs.clear();
  const Eigen::VectorXd lone = encoded("onehot", o);
  for (int k = 0; k < kPairSlots; ++k)
    EXPECT_EQ(lone[kUntaggedInputs + k], k == 5 ? 0.5 : 0.0) << "slot " << k;
  const Eigen::VectorXd none = encoded("onehot", sensors::Observation{});
  EXPECT_EQ(none.tail(kPairSlots).sum(), 0.0);
}

TEST(StateEncoder, TheBlindLayoutHoldsTheTagInputsAtZero) {
  using world::TagRole;
  sensors::Observation o;
  o.tags = {tag(0, 0, TagRole::Feature, 2.0), tag(1, 0, TagRole::Target, 2.0)};
  o.pairs = {0};
  const Eigen::VectorXd seen = encoded("onehot", o), blind = encoded("none", o);
  ASSERT_EQ(blind.size(), seen.size()) << "the ablation keeps the network's shape";
  EXPECT_EQ(seen[kUntaggedInputs], 1.0);
  EXPECT_EQ(blind.tail(kPairSlots).sum(), 0.0);
  EXPECT_EQ(blind.head(kUntaggedInputs), seen.head(kUntaggedInputs));
}

}  // namespace
}  // namespace sar::experiment
