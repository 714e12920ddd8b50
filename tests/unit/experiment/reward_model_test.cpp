#include "engine/experiment/reward_model.h"

#include <gtest/gtest.h>

#include "tests/support/scan_thirds.h"

namespace sar::experiment {
namespace {

sensors::Observation open_space() {
  sensors::Observation o;
  o.sectors.assign(11, 3.0);
  return o;
}

TEST(RewardModel, ABumpIsTheCollisionPenaltyWhateverTheAction) {
  const RewardConfig c;
  sensors::Observation o = open_space();
  o.bumps.front = true;
  EXPECT_DOUBLE_EQ(RewardModel(c).evaluate(sim::Action::Forward, o, o, {}, 0).collision, c.bump);
  EXPECT_DOUBLE_EQ(RewardModel(c).evaluate(sim::Action::L30, o, o, {}, 0).collision, c.bump);
}

TEST(RewardModel, ForwardIsRewardedInTheOpenAndPenalisedLinearlyNearAWall) {
  const RewardConfig c;  // proximity 1 m, penalty -0.5 at 0 m
  sensors::Observation o = open_space();
  EXPECT_DOUBLE_EQ(RewardModel(c).evaluate(sim::Action::Forward, o, o, {}, 0).collision, c.forward);
  o.sectors[5] = 0.4;
  EXPECT_NEAR(RewardModel(c).evaluate(sim::Action::Forward, o, o, {}, 0).collision, -0.5 * 0.6,
              1e-12);
  EXPECT_DOUBLE_EQ(RewardModel(c).evaluate(sim::Action::R15, o, o, {}, 0).collision, 0.0);
}

TEST(RewardModel, ExplorationRewardsGainsOnlyAndVictimsCountEach) {
  const RewardConfig c;
  mapping::ExplorationStep g;
  g.exploring_decrease = 0.25;
  g.sensing_increase = -0.5;  // moving back over explored space is not punished
  const Reward r = RewardModel(c).evaluate(sim::Action::Forward, open_space(), open_space(), g, 2);
  EXPECT_DOUBLE_EQ(r.exploration, 0.25);
  EXPECT_DOUBLE_EQ(r.victim, 2.0 * c.victim);
  EXPECT_DOUBLE_EQ(r.total(), r.collision + r.exploration + r.victim);
}

TEST(RewardModel, FrontierProgressPaysForNearingTheNearestFrontierAndNeverPunishes) {
  RewardConfig c;
  c.frontier_progress = 0.3;
  const RewardModel m(c, 0.5);
  CueReading before, after;
  before.found = after.found = true;
  before.distance = 4.0;
  after.distance = 3.75;  // half a forward step nearer
  auto exploration = [&](const RewardModel& model) {
    return model.evaluate(sim::Action::Forward, open_space(), open_space(), {}, 0, before, after)
        .exploration;
  };
  EXPECT_DOUBLE_EQ(exploration(m), 0.15);
  after.distance = 2.0;  // more than a step nearer (a nearer frontier appeared): capped
  EXPECT_DOUBLE_EQ(exploration(m), 0.3);
  after.distance = 6.0;  // the frontier it headed for was explored: the next is farther, no loss
  EXPECT_DOUBLE_EQ(exploration(m), 0.0);
  after.found = false;  // nothing left to explore
  EXPECT_DOUBLE_EQ(exploration(m), 0.0);
  after.found = true;
  after.distance = 3.0;
  EXPECT_DOUBLE_EQ(exploration(RewardModel(RewardConfig{}, 0.5)), 0.0) << "off by default";
}

}  // namespace
}  // namespace sar::experiment

namespace sar::experiment {
namespace {

using test::scan_thirds;

TEST(RewardModel, TheTabularLearnersRewardIsCollisionAvoidanceOnly) {
  const RewardConfig c;
  const RewardModel m(c);
  const sensors::Observation open = scan_thirds(4, 4, 4), near_left = scan_thirds(4, 4, 1);
  sensors::Observation bumped = open;
  bumped.bumps.left = true;
  EXPECT_EQ(m.collision_only(sim::Action::L90, open, bumped, 2.5), c.bump);
  EXPECT_EQ(m.collision_only(sim::Action::Forward, open, open, 2.5), c.forward);
  EXPECT_EQ(m.collision_only(sim::Action::Forward, near_left, open, 2.5), c.proximity_penalty)
      << "judged on the scan the action was chosen on";
  EXPECT_EQ(m.collision_only(sim::Action::Forward, open, near_left, 2.5), c.forward);
  EXPECT_EQ(m.collision_only(sim::Action::R90, near_left, open, 2.5), 0.0);
}

}  // namespace
}  // namespace sar::experiment
