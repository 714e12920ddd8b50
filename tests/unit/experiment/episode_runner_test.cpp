// One step of the loop, stage by stage: the frames of the step update the cost-map, the policy's
// choice comes back in the record, and assessing a state draws nothing.
#include "engine/experiment/episode_runner.h"

#include <vector>

#include <gtest/gtest.h>

#include "engine/agents/rl_policy.h"
#include "tests/unit/experiment/episode_fixture.h"

namespace sar::experiment {
namespace {

TEST(EpisodeRunner, EveryFrameOfAStepUpdatesTheMapAndReachesTheObservers) {
  test::Episode e("rl", 2);
  std::vector<Pose2> seen;
  e.runner.observe_frames([&](const sensors::SensorFrame& f) { seen.push_back(f.pose); });
  e.runner.reset_episode();
  ASSERT_EQ(seen.size(), 1U) << "the episode's first observation is one frame";
  const int known_before = e.runner.costmap().known_cells();
  const StepRecord r = e.runner.step(1, 0.8);
  EXPECT_EQ(static_cast<int>(seen.size()), 1 + r.frames);
  ASSERT_EQ(static_cast<int>(e.runner.frames().size()), r.frames);
  EXPECT_EQ(seen.back().x, e.runner.frames().back().pose.x);
  EXPECT_GE(e.runner.costmap().known_cells(), known_before);
  EXPECT_GT(r.sim_seconds, 0.0);
  EXPECT_EQ(r.coverage, e.runner.coverage());
}

TEST(EpisodeRunner, TheRecordCarriesThePolicysChoice) {
  test::Episode e("rl", 2);
  e.runner.reset_episode();
  const StepRecord r = e.runner.step(1, 0.5);
  EXPECT_EQ(r.choice.values.size(), static_cast<std::size_t>(sim::kMotions + 1));
  EXPECT_EQ(r.choice.probabilities.size(), static_cast<std::size_t>(sim::kMotions));
  ASSERT_GE(r.choice.output, 0);
  EXPECT_EQ(r.choice.action, sim::network_action(r.choice.output));
  EXPECT_EQ(r.choice.tau, 0.5);
  EXPECT_EQ(r.choice.victim_output, r.choice.values.back());
}

TEST(EpisodeRunner, AssessingTheStateDrawsNothing) {
  test::Episode a("rl", 8), b("rl", 8);
  a.runner.reset_episode();
  b.runner.reset_episode();
  for (int i = 0; i < 5; ++i) a.runner.assess(0.3);  // b does not assess
  for (long step = 1; step <= 10; ++step)
    EXPECT_EQ(a.runner.step(step, 0.3).choice.action, b.runner.step(step, 0.3).choice.action)
        << step;
  EXPECT_EQ(a.runner.observation().pose.x, b.runner.observation().pose.x);
}

TEST(EpisodeRunner, ResetStartsAFreshEpisodeAtTheStart) {
  test::Episode e("random", 3);
  e.runner.reset_episode();
  for (long step = 1; step <= 15; ++step) e.runner.step(step, 1.0);
  const double explored = e.runner.coverage();
  e.runner.reset_episode();
  EXPECT_EQ(e.runner.episode(), 2);
  EXPECT_LT(e.runner.coverage(), explored);
  EXPECT_TRUE(e.runner.victims().found().empty());
  EXPECT_EQ(e.runner.observation().pose.y, test::paper_room().start.y);
}

// The victim reward is the ground truth's (docs/architecture.md §7): paid at a valid pair's first
// sighting although the agent's victim output (fixed at 0.2 here, learning off) says "no victim".
TEST(EpisodeRunner, TheVictimRewardIsPaidAtAValidPairsFirstSightingWhateverTheOutputSays) {
  const Config config;
  const world::World& w = test::paper_room();
  learning::QLearner q(config.learning, 3);
  Eigen::VectorXd p = q.network().parameters();
  const int outputs = q.victim_index() + 1;
  p.tail((config.learning.hidden.back() + 1) * outputs).setZero();  // every output its bias
  p[p.size() - 1] = 0.2;                                            // the victim output's bias
  q.network().set_parameters(p);
  agents::RlPolicy unsure(q, w, config.learning, std::nullopt, false);
  sensors::GeometricSensors sensors(w, sensors::CameraModel::from_config(config.kinect), config, 3);
  EpisodeRunner runner(w, config, sensors, unsure, 3);
  runner.reset_episode();
  ASSERT_EQ(runner.pairs_found(), 0) << "the start pose sees no valid pair";
  int paid = 0, found = 0;
  for (long step = 1; step <= 600 && found < 2; ++step) {
    const StepRecord r = runner.step(step, 1.0);  // equal Q-values: a random walk
    const int new_pairs = r.pairs_found - found;
    found = r.pairs_found;
    EXPECT_DOUBLE_EQ(r.reward.victim, config.rewards.victim * new_pairs) << "step " << step;
    if (new_pairs > 0) {
      ++paid;
      ASSERT_TRUE(r.sighting_output.has_value());
      EXPECT_LT(*r.sighting_output, kVictimThreshold);
    }
  }
  EXPECT_GE(paid, 1) << "a valid pair came into view";
  EXPECT_EQ(runner.victims().victims_confirmed(), 0);
  EXPECT_EQ(runner.victims().classifier().true_positives, 0);
  EXPECT_GT(runner.victims().classifier().false_negatives, 0);
}

}  // namespace
}  // namespace sar::experiment
