// The evaluation protocol: one episode from the start pose, its stop rules and its measures.
#include "engine/experiment/evaluation_episode.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "tests/unit/experiment/episode_fixture.h"

namespace sar::experiment {
namespace {

TEST(EvaluationEpisode, StopsAtItsStepLimit) {
  test::Episode e("random", 2);
  EvaluationEpisode eval(e.runner, 7);
  eval.start();
  long records = 0;
  while (!eval.done()) {
    EXPECT_EQ(eval.step(1.0).step, ++records) << "numbered within the episode";
  }
  const EvaluationMeasures& m = eval.measures();
  EXPECT_EQ(m.steps, 7);
  EXPECT_EQ(records, 7);
  EXPECT_FALSE(m.policy_done);
  EXPECT_EQ(m.coverage_curve.size(), 7U);
  EXPECT_EQ(m.pairs_curve.size(), 7U);
  ASSERT_EQ(m.trail.size(), 8U);
  EXPECT_EQ(m.trail.front().x, test::paper_room().start.x) << "the trail starts at the start pose";
  EXPECT_EQ(m.trail.back().x, e.runner.observation().pose.x);
}

TEST(EvaluationEpisode, MeasuresTheFirstStepOfEachGoalAndEndsWhenThePolicyIsDone) {
  test::Episode e("frontier", 1);
  EvaluationEpisode eval(e.runner, 1000);
  eval.start();
  long first_complete = -1, bumped = 0;
  while (!eval.done()) {
    const StepRecord r = eval.step(0.01);
    if (first_complete < 0 && r.exploration_complete) first_complete = r.step;
    if (r.bumps.any()) ++bumped;
  }
  const EvaluationMeasures& m = eval.measures();
  ASSERT_GT(first_complete, 0) << "the frontier agent explores the paper's room";
  EXPECT_EQ(m.steps_to_explore, first_complete);
  EXPECT_EQ(m.bumped_steps, bumped);
  EXPECT_LT(m.steps, 1000);
  // It ends for one of its two reasons, and says which.
  const bool goals = m.steps_to_explore > 0 && m.steps_to_all_pairs > 0;
  EXPECT_NE(goals, m.policy_done);
  EXPECT_EQ(m.policy_done, e.agent.policy->done());
}

TEST(EvaluationEpisode, StartBeginsAFreshEpisodeAndFreshMeasures) {
  test::Episode e("random", 4);
  EvaluationEpisode eval(e.runner, 5);
  eval.start();
  while (!eval.done()) eval.step(1.0);
  eval.start();
  EXPECT_FALSE(eval.done());
  EXPECT_EQ(eval.measures().steps, 0);
  EXPECT_EQ(eval.measures().trail.size(), 1U);
  EXPECT_EQ(e.runner.episode(), 2);
  EXPECT_EQ(eval.step(1.0, 41).step, 41) << "a caller may number the records itself";
}

// Figure (b) counts by one rule for every arm: the pairs curve is the number of distinct valid
// pairs that were in view (both tags in one frame) so far, whether the agent has a classifier
// (rl) or not (random, frontier), and whatever the classifier said.
TEST(EvaluationEpisode, EveryAgentsPairsCurveCountsTheValidPairsThatWereInView) {
  for (const char* policy : {"rl", "random", "frontier"}) {
    test::Episode e(policy, 5);
    EvaluationEpisode eval(e.runner, 250);
    eval.start();
    std::set<int> seen;
    for (int p : e.runner.observation().pairs)
      if (test::paper_room().pairs[static_cast<std::size_t>(p)].valid) seen.insert(p);
    int outputs = 0;
    while (!eval.done()) {
      const StepRecord r =
          eval.step(1.0);  // the untrained rl agent: a random walk with a classifier
      for (int p : r.pairs_in_view)
        if (test::paper_room().pairs[static_cast<std::size_t>(p)].valid) seen.insert(p);
      EXPECT_EQ(eval.measures().pairs_curve.back(), static_cast<int>(seen.size()))
          << policy << " step " << r.step;
      EXPECT_EQ(r.sighting_output.has_value(),
                !r.pairs_in_view.empty() && e.agent.policy->classifies_victims())
          << policy << " step " << r.step;
      if (r.sighting_output) ++outputs;
    }
    EXPECT_GE(eval.measures().victims.pairs_found(), 2) << policy << ": the test sees pairs";
    EXPECT_EQ(eval.measures().victims.classifier().sightings() > 0, outputs > 0) << policy;
    if (e.agent.policy->classifies_victims()) {
      EXPECT_GT(outputs, 0) << policy;
    }
  }
}

}  // namespace
}  // namespace sar::experiment
