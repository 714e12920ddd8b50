// Building an agent from its name: each name gives its policy and the learner it acts with.
#include "engine/experiment/agent_factory.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/experiment/state_encoder.h"
#include "tests/support/error_message.h"
#include "tests/unit/experiment/episode_fixture.h"

namespace sar::experiment {
namespace {

TEST(AgentFactory, EveryNameBuildsItsPolicyWithTheLearnerItActsWith) {
  const Config config;
  for (const std::string& name : policy_names()) {
    Agent a = make_agent(name, test::paper_room(), config, 3, true);
    EXPECT_EQ(std::string(a.policy->name()), name);
    EXPECT_EQ(a.learner(), learner_of(name));
    EXPECT_EQ(a.learners.network != nullptr, a.learner() == "rl") << name;
    EXPECT_EQ(a.learners.table != nullptr, a.learner() == "tabular") << name;
    EXPECT_EQ(a.learners.searcher != nullptr, a.learner() == "searcher") << name;
    EXPECT_EQ(a.state(nullptr).policy, a.learner()) << "a checkpoint holds the learner";
  }
  EXPECT_EQ(policy_names(),
            (std::vector<std::string>{"rl", "random", "tabular", "frontier", "frontier-search",
                                      "searcher", "frontier-features"}));
}

TEST(AgentFactory, AnUnknownNameIsAnInputErrorNamingTheKnownOnes) {
  EXPECT_EQ(sar::test::error_message_of([] { learner_of("greedy"); }, "greedy"),
            "unknown policy 'greedy' (known: rl, random, tabular, frontier, frontier-search, "
            "searcher, frontier-features)");
  EXPECT_THROW(make_agent("greedy", test::paper_room(), Config{}, 1, true), InputError);
}

TEST(AgentFactory, LearningIsSwitchedForTheLearnersAndNeverOnForFrontier) {
  const Config config;
  for (const std::string& name : policy_names()) {
    for (bool learn : {false, true}) {
      Agent a = make_agent(name, test::paper_room(), config, 1, learn);
      EXPECT_EQ(a.policy->learns(), learn && name.rfind("frontier", 0) != 0)
          << name << " learn " << learn;
    }
  }
}

TEST(AgentFactory, TheRandomWalkIsTheNetworkActingAtTauOne) {
  const Config config;
  Learners learners;
  learners.add_for("rl", config, 5);
  auto rl = make_policy("rl", learners, test::paper_room(), config, false);
  auto random = make_policy("random", learners, test::paper_room(), config, false);
  const Eigen::VectorXd s = Eigen::VectorXd::Constant(state_inputs(config.learning), 0.3);
  const sensors::Observation obs;
  const agents::Choice at_one = rl->assess({s, obs, 1.0});
  const agents::Choice walk = random->assess({s, obs, 0.01});  // its own tau wins
  EXPECT_EQ(walk.tau, 1.0);
  EXPECT_EQ(walk.values, at_one.values) << "the same network";
  EXPECT_EQ(walk.probabilities, at_one.probabilities);
}

TEST(AgentFactory, APolicyWithoutItsLearnerIsALogicError) {
  Learners none;
  EXPECT_THROW(make_policy("rl", none, test::paper_room(), Config{}, true), LogicError);
  EXPECT_THROW(make_policy("tabular", none, test::paper_room(), Config{}, true), LogicError);
  EXPECT_NO_THROW(make_policy("frontier", none, test::paper_room(), Config{}, true));
}

}  // namespace
}  // namespace sar::experiment
