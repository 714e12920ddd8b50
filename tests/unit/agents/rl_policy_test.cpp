// The RL agent's victim classifier is its network's victim output; the random walk (a baseline,
// docs/architecture.md §9) has none.
#include "engine/agents/rl_policy.h"

#include <string>

#include <gtest/gtest.h>

#include "engine/world/world_loader.h"

namespace sar::agents {
namespace {

/// A learner whose victim output is `victim` in every state (output weights 0, bias = victim).
learning::QLearner learner_with_victim_output(double victim) {
  learning::QLearner q(LearningConfig{}, 3);
  Eigen::VectorXd p = q.network().parameters();
  p.tail(27 * 8).setZero();
  p[p.size() - 1] = victim;
  q.network().set_parameters(p);
  return q;
}

TEST(RlPolicy, TheAgentsVictimOutputIsItsClassifierAndTheRandomWalkHasNone) {
  const world::World w =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml");
  const Eigen::VectorXd s = Eigen::VectorXd::Constant(state_inputs(LearningConfig{}), 0.5);
  learning::QLearner low = learner_with_victim_output(0.2), high = learner_with_victim_output(0.7);
  RlPolicy unsure(low, w, LearningConfig{}, std::nullopt, false);
  RlPolicy sure(high, w, LearningConfig{}, std::nullopt, false);
  EXPECT_TRUE(unsure.classifies_victims());
  ASSERT_TRUE(unsure.victim_output(s).has_value());
  EXPECT_NEAR(*unsure.victim_output(s), 0.2, 1e-12);
  EXPECT_NEAR(*sure.victim_output(s), 0.7, 1e-12);
  // The random walk's untrained output is no classifier.
  RlPolicy random(low, w, LearningConfig{}, 1.0, false, "random");
  EXPECT_FALSE(random.classifies_victims());
  EXPECT_FALSE(random.victim_output(s).has_value());
}

}  // namespace
}  // namespace sar::agents
