// Packing an agent into a checkpoint and back: what comes back is what went in, and a checkpoint
// that does not fit the agent is refused naming the file.
#include "engine/experiment/agent_checkpoint.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/learning/boltzmann.h"
#include "tests/support/error_message.h"
#include "tests/unit/experiment/episode_fixture.h"

namespace sar::experiment {
namespace {

learning::Checkpoint checkpoint_of(test::Episode& e, long step) {
  const learning::TauSchedule schedule(0.8, 0.01, 100);
  return make_checkpoint(e.config, e.agent.state(&e.runner.rng()), schedule, step,
                         e.runner.episode(), e.runner);
}

TEST(AgentCheckpoint, TheNetworkAndTheGeneratorComeBackAsTheyWere) {
  test::Episode a("rl", 3);
  a.runner.reset_episode();
  for (long step = 1; step <= 6; ++step) a.runner.step(step, 0.8);
  const learning::Checkpoint c = checkpoint_of(a, 6);
  EXPECT_EQ(c.step, 6U);
  EXPECT_EQ(c.policy, "rl");
  EXPECT_FALSE(c.episode_state.empty()) << "the episode in progress goes with the agent";

  test::Episode b("rl", 99);
  AgentState st = b.agent.state(&b.runner.rng());
  restore_checkpoint(c, "a.ckpt", b.config, st, true);
  EXPECT_EQ(b.agent.learners.network->network().parameters(),
            a.agent.learners.network->network().parameters());
  EXPECT_EQ(b.runner.rng()(), a.runner.rng()());
}

TEST(AgentCheckpoint, ACheckpointOfAnotherLearnerOrConfigIsRefusedNamingTheFile) {
  test::Episode rl("rl", 1);
  rl.runner.reset_episode();
  const learning::Checkpoint c = checkpoint_of(rl, 0);
  test::Episode table("tabular", 1);
  AgentState st = table.agent.state(nullptr);
  EXPECT_EQ(sar::test::error_message_of(
                [&] { restore_checkpoint(c, "r.ckpt", table.config, st, false); }, "tabular"),
            "r.ckpt: a checkpoint of a 'rl' learner, not 'tabular'");

  Config other;
  other.learning.gamma = 0.5;
  test::Episode changed("rl", 1, other);
  AgentState cs = changed.agent.state(nullptr);
  EXPECT_THROW(restore_checkpoint(c, "r.ckpt", changed.config, cs, true), InputError);
  EXPECT_NO_THROW(restore_checkpoint(c, "r.ckpt", changed.config, cs, false))
      << "evaluating with another config is allowed";
}

}  // namespace
}  // namespace sar::experiment
