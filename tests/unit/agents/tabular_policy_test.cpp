// The paper's tabular learner: its state is the bumpers and the scan's thirds, it acts with the
// three table actions and learns from the collision-only reward.
#include "engine/agents/tabular_policy.h"

#include <limits>

#include <gtest/gtest.h>

#include "tests/support/scan_thirds.h"

namespace sar::agents {
namespace {

using test::scan_thirds;

TEST(TabularPolicy, ItsStateIsTheBumpersAndWhichThirdsAreNear) {
  learning::TabularQ table;
  const Config config;  // proximity 2.5 m
  TabularPolicy p(table, config, true);
  EXPECT_EQ(p.state_of(scan_thirds(4, 4, 4)), 0);
  EXPECT_EQ(p.state_of(scan_thirds(1, 4, 4)),
            learning::TabularQ::state_index(false, false, false, false, false, true));
  EXPECT_EQ(p.state_of(scan_thirds(4, 1, 4)),
            learning::TabularQ::state_index(false, false, false, false, true, false));
  sensors::Observation bumped = scan_thirds(4, 4, 1);
  bumped.bumps.front = true;
  EXPECT_EQ(p.state_of(bumped),
            learning::TabularQ::state_index(false, true, false, true, false, false));
}

TEST(TabularPolicy, ChoosesAmongTheThreeTableActionsAndShowsTheRow) {
  learning::TabularQ table;
  table.set_table(
      std::vector<double>(learning::TabularQ::kStates * learning::TabularQ::kActions, 0.0));
  TabularPolicy p(table, Config{}, true);
  const Eigen::VectorXd s = Eigen::VectorXd::Zero(44);
  const sensors::Observation obs = scan_thirds(4, 4, 4);
  std::mt19937_64 rng(3);
  for (int i = 0; i < 30; ++i) {
    const Choice c = p.choose({s, obs, 0.5}, rng);
    ASSERT_GE(c.output, 0);
    EXPECT_EQ(c.action, TabularPolicy::kActions[static_cast<std::size_t>(c.output)]);
    EXPECT_EQ(c.values.size(), 3U);
    EXPECT_EQ(c.probabilities.size(), 3U);
    EXPECT_TRUE(std::isnan(c.victim_output)) << "the table has no victim output";
  }
  EXPECT_EQ(p.learning_signal(), LearningSignal::Collision);
}

TEST(TabularPolicy, LearnsOnTheTableOnlyWhenLearningIsOn) {
  for (bool learn : {false, true}) {
    learning::TabularQ table;
    TabularPolicy p(table, Config{}, learn);
    const Eigen::VectorXd s = Eigen::VectorXd::Zero(44);
    const sensors::Observation obs = scan_thirds(4, 4, 4);
    Choice c;
    c.output = learning::TabularQ::kForward;
    c.action = sim::Action::Forward;
    p.learn({s, obs, c, -1.0, s, obs});
    EXPECT_EQ(table.q(0, learning::TabularQ::kForward) != 0.0, learn) << "learn " << learn;
    EXPECT_EQ(p.learns(), learn);
  }
}

}  // namespace
}  // namespace sar::agents
