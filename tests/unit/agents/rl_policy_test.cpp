// The RL agent's victim judgement: its victim output for the agent, the detection itself for the
// random walk (a baseline, docs/architecture.md §9).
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

TEST(RlPolicy, TheAgentConfirmsAVictimOnlyWhenItsVictimOutputIsAboveOneHalf) {
  const world::World w =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml");
  const Eigen::VectorXd s = Eigen::VectorXd::Constant(44, 0.5);
  learning::QLearner low = learner_with_victim_output(0.2), high = learner_with_victim_output(0.7);
  RlPolicy unsure(low, w, LearningConfig{}, std::nullopt, false);
  RlPolicy sure(high, w, LearningConfig{}, std::nullopt, false);
  EXPECT_FALSE(unsure.confirms_victim(s));
  EXPECT_TRUE(sure.confirms_victim(s));
  // The random walk counts the sighting whatever its (untrained) victim output says.
  RlPolicy random(low, w, LearningConfig{}, 1.0, false, "random");
  EXPECT_TRUE(random.confirms_victim(s));
}

}  // namespace
}  // namespace sar::agents
