// Q-learning with the network: eq. 2 targets, the victim output, copies.
#include "engine/learning/q_learner.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace sar::learning {
namespace {

Eigen::VectorXd random_state(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::VectorXd s(state_inputs(LearningConfig{}));
  for (Eigen::Index i = 0; i < s.size(); ++i) s[i] = uniform(rng);
  return s;
}

/// The paper's update alone: no replay after it.
LearningConfig online() {
  LearningConfig c;
  c.replay = 0;
  return c;
}

/// A learner whose outputs are `outputs` for every state: output weights 0, biases = outputs.
QLearner constant_learner(const std::vector<double>& outputs) {
  QLearner learner(online(), 5);
  Eigen::VectorXd p = learner.network().parameters();
  const Eigen::Index n = static_cast<Eigen::Index>(outputs.size());
  const Eigen::Index output_block = (26 + 1) * n;
  p.tail(output_block).setZero();
  for (Eigen::Index k = 0; k < n; ++k) p[p.size() - n + k] = outputs[static_cast<std::size_t>(k)];
  learner.network().set_parameters(p);
  return learner;
}

TEST(QLearner, BuildsInputsHiddenOutputsFromTheConfig) {
  EXPECT_EQ(QLearner(LearningConfig{}, 1).network().layers(), (std::vector<int>{52, 26, 8}))
      << "the default state: 42 inputs and 10 pair slots";
  LearningConfig paper;
  paper.tag_inputs = "index";
  EXPECT_EQ(QLearner(paper, 1).network().layers(), (std::vector<int>{44, 26, 8}));
  LearningConfig deep;
  deep.hidden = {30, 10};
  const QLearner learner(deep, 1, 20, 5);
  EXPECT_EQ(learner.network().layers(), (std::vector<int>{20, 30, 10, 5}));
  EXPECT_EQ(learner.motion_actions(), 4);
  EXPECT_EQ(learner.victim_index(), 4);
  EXPECT_THROW(QLearner(LearningConfig{}, 1, 44, 1), LogicError);
}

TEST(QLearner, ChosenOutputTargetIsEquationTwoOnAHandWorkedExample) {
  // Q(s, 0) = 0.4 and max over motion Q(s', ·) = 0.6; the victim output (0.95) is no motion.
  QLearner learner = constant_learner({0.4, 0.6, 0.1, 0.2, 0.3, -0.5, 0.55, 0.95});
  std::mt19937_64 rng(1);
  const QUpdate u = learner.update(random_state(rng), 0, 1.0, random_state(rng), std::nullopt);
  EXPECT_DOUBLE_EQ(u.q_before, 0.4);
  EXPECT_DOUBLE_EQ(u.max_next, 0.6);
  EXPECT_DOUBLE_EQ(u.target, 0.469);  // 0.9 · 0.4 + 0.1 · (1 + 0.15 · 0.6)
}

TEST(QLearner, OtherOutputsKeepTheirCurrentValuesAsTargets) {
  const std::vector<double> outputs = {0.4, 0.6, 0.1, 0.2, 0.3, -0.5, 0.55, 0.95};
  QLearner learner = constant_learner(outputs);
  const Eigen::VectorXd before = learner.network().parameters();
  std::mt19937_64 rng(2);
  const Eigen::VectorXd s = random_state(rng);
  learner.update(s, 2, -1.0, random_state(rng), std::nullopt);
  // With zero output weights only the chosen output's row and bias can feel an error.
  const Eigen::VectorXd after = learner.network().parameters();
  const Eigen::Index hidden_end = 45 * 26;
  EXPECT_EQ(after.head(hidden_end), before.head(hidden_end));
  const Eigen::VectorXd q = learner.q(s);
  for (int k = 0; k < 8; ++k) {
    if (k == 2) {
      EXPECT_NE(q[k], outputs[2]);
    } else {
      EXPECT_EQ(q[k], outputs[static_cast<std::size_t>(k)]) << "output " << k;
    }
  }
}

TEST(QLearner, UpdateIsOneTrainStepOnTheTargetVectorComputedByHand) {
  QLearner learner(online(), 9);
  std::mt19937_64 rng(3);
  const Eigen::VectorXd s = random_state(rng);
  const Eigen::VectorXd s_next = random_state(rng);
  for (const std::optional<double> victim :
       {std::optional<double>{}, std::optional<double>{1.0}, std::optional<double>{0.0}}) {
    Mlp reference = learner.network();
    const double max_next = reference.forward(s_next).head(7).maxCoeff();
    Eigen::VectorXd target = reference.forward(s);
    target[4] = 0.9 * target[4] + 0.1 * (0.25 + 0.15 * max_next);
    if (victim) target[7] = *victim;
    reference.train(s, target, 0.3, 0.1);

    const QUpdate u = learner.update(s, 4, 0.25, s_next, victim);
    EXPECT_DOUBLE_EQ(u.target, target[4]);
    EXPECT_EQ(learner.network().parameters(), reference.parameters());
    EXPECT_EQ(learner.network().momentum(), reference.momentum());
    EXPECT_EQ(u.q_after, learner.q(s)[4]);
  }
}

TEST(QLearner, VictimOutputIsTrainedOnlyWhenATargetIsGiven) {
  const std::vector<double> outputs = {0.4, 0.6, 0.1, 0.2, 0.3, -0.5, 0.55, 0.3};
  std::mt19937_64 rng(4);
  const Eigen::VectorXd s = random_state(rng);
  const Eigen::VectorXd s_next = random_state(rng);

  QLearner untaught = constant_learner(outputs);
  untaught.update(s, 0, 0.0, s_next, std::nullopt);
  EXPECT_EQ(untaught.q(s)[7], 0.3);

  QLearner valid = constant_learner(outputs);
  valid.update(s, 0, 0.0, s_next, 1.0);
  EXPECT_GT(valid.q(s)[7], 0.3);

  QLearner invalid = constant_learner(outputs);
  invalid.update(s, 0, 0.0, s_next, 0.0);
  EXPECT_LT(invalid.q(s)[7], 0.3);
}

TEST(QLearner, RepeatingOneTransitionConvergesToTheFixedPointOfEquationTwo) {
  QLearner learner(online(), 3);
  std::mt19937_64 rng(5);
  const Eigen::VectorXd s = random_state(rng);
  for (int i = 0; i < 2000; ++i) learner.update(s, 0, 1.0, s, 1.0);
  const Eigen::VectorXd q = learner.q(s);
  EXPECT_NEAR(q[0], 1.0 / (1.0 - 0.15), 1e-9);  // Q = r + γ Q once Q(s, 0) is the max
  EXPECT_NEAR(q[7], 1.0, 1e-9);
  EXPECT_TRUE(learner.victim_here(q));
}

TEST(QLearner, VictimHereMeansTheVictimOutputIsAboveOneHalf) {
  const QLearner learner(LearningConfig{}, 1);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(8);
  q[7] = 0.5;
  EXPECT_FALSE(learner.victim_here(q));
  q[7] = 0.500001;
  EXPECT_TRUE(learner.victim_here(q));
}

TEST(QLearner, ACopyIsAnIndependentSnapshot) {
  QLearner learner(LearningConfig{}, 6);
  std::mt19937_64 rng(6);
  const Eigen::VectorXd s = random_state(rng);
  const QLearner snapshot = learner;
  learner.update(s, 1, 1.0, random_state(rng), 1.0);
  EXPECT_NE(learner.network().parameters(), snapshot.network().parameters());
  QLearner restored = snapshot;
  EXPECT_EQ(restored.q(s), QLearner(LearningConfig{}, 6).q(s));
}

TEST(QLearner, ReplayTrainsOnStoredTransitionsAfterTheOnlineStep) {
  LearningConfig config;
  config.replay = 3;
  QLearner replaying(config, 9);
  QLearner plain(online(), 9);
  std::mt19937_64 rng(7);
  const Eigen::VectorXd s = random_state(rng), s_next = random_state(rng);
  // The first step's record is the paper's update either way; the replayed steps come after it.
  const QUpdate a = replaying.update(s, 4, 0.25, s_next, std::nullopt);
  const QUpdate b = plain.update(s, 4, 0.25, s_next, std::nullopt);
  EXPECT_EQ(a.target, b.target);
  EXPECT_EQ(replaying.replay().size(), 1);
  EXPECT_EQ(plain.replay().size(), 0);
  // With one stored transition, the three replays retrain on it: Q(s, 4) moves further.
  EXPECT_GT(std::abs(replaying.q(s)[4] - a.q_before), std::abs(plain.q(s)[4] - b.q_before));
}

TEST(QLearner, ReplayLearnsAnEarlierTransitionThatOnlineUpdatesForget) {
  // One bump-like transition (reward -1 in state A), then 300 transitions elsewhere (reward 0).
  // Online learning drifts Q(A, 0) back toward the others; replay keeps it near its own target.
  auto q_of_a = [](int replay) {
    LearningConfig config;
    config.replay = replay;
    QLearner learner(config, 4);
    std::mt19937_64 rng(8);
    Eigen::VectorXd a = Eigen::VectorXd::Zero(state_inputs(LearningConfig{}));
    a[1] = 1.0;  // bump front
    for (int i = 0; i < 20; ++i) learner.update(a, 0, -1.0, a, std::nullopt);
    for (int i = 0; i < 300; ++i) {
      Eigen::VectorXd s = random_state(rng);
      s[1] = 0.0;
      learner.update(s, 0, 0.0, random_state(rng), std::nullopt);
    }
    return learner.q(a)[0];
  };
  EXPECT_LT(q_of_a(8), q_of_a(0) - 0.05);
}

}  // namespace
}  // namespace sar::learning
