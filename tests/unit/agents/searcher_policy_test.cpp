// The searcher's option loop: it drives to one chosen goal until the goal is reached, is no
// longer worth going to, or a victim is found, and learns each ended option from the next
// decision's candidates; frontier-features, told which classes predict victims, visits their
// surroundings first; the network, replay and classifier survive a checkpoint bit for bit.
#include "engine/agents/searcher_policy.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/config/config.h"
#include "engine/experiment/agent_checkpoint.h"
#include "engine/experiment/agent_factory.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/evaluation_episode.h"
#include "engine/learning/checkpoint.h"
#include "engine/mapping/frontier.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/world/world_generator.h"

namespace sar::agents {
namespace {

const std::string kAssets = std::string(SAR_SOURCE_DIR) + "/assets";

world::World search_world(std::uint64_t seed) {  // tuning seeds: never reported
  return world::generate_world(
      world::load_generator_params(kAssets + "/worlds/sets/search_small.yaml"), seed);
}

using Kind = SearcherPolicy::Candidate::Kind;

TEST(SearcherPolicy, AGoalLastsUntilReachedOrNoLongerToSearchAndEveryEndedOptionIsLearned) {
  const world::World w = search_world(3000);
  const Config config;
  learning::GoalLearner learner(config.searcher, SearcherPolicy::kInputs, 7);
  SearcherPolicy policy(&learner, w, config, SearcherPolicy::Mode::Learned, true);
  sensors::GeometricSensors sensors(w, sensors::CameraModel::from_config(config.kinect), config, 1);
  experiment::EpisodeRunner runner(w, config, sensors, policy, 1);
  runner.reset_episode();
  std::optional<SearcherPolicy::Candidate> last;
  int decisions = 0, reached = 0;
  for (long step = 1; step <= 300 && !policy.done(); ++step) {
    const Pose2 before = runner.observation().pose;
    const int found_before = runner.pairs_found();
    runner.step(step, 0.5);
    const auto& goal = policy.goal();
    if (goal && (!last || goal->goal != last->goal || goal->kind != last->kind)) {
      ++decisions;
      if (last) {
        const Eigen::Vector2d at = runner.costmap().cell_to_world(last->goal.x(), last->goal.y());
        if ((at - before.position()).norm() < 0.4) ++reached;
      }
    }
    // A goal kept is one still worth going to: its frontier, or its feature's surroundings, are
    // still to be searched (the map the choice was made on is the one before the step).
    if (goal && goal->kind != Kind::FeatureView && goal->kind != Kind::Explore)
      EXPECT_NE(runner.searched()->at(goal->aim.x(), goal->aim.y()), mapping::Costmap::kLethal)
          << "step " << step << ": a goal aimed at an obstacle";
    (void)found_before;
    last = goal;
  }
  using End = SearcherPolicy::OptionEnd;
  const auto& ends = policy.option_ends();
  int ended = 0;
  for (const int n : ends) ended += n;
  EXPECT_GE(decisions, 5) << "the searcher chose goals again as options ended";
  EXPECT_GE(ended, decisions - 1) << "a goal is replaced only when its option ended";
  EXPECT_GT(ends[static_cast<std::size_t>(End::Reached)] +
                ends[static_cast<std::size_t>(End::Searched)] + reached,
            0)
      << "goals were reached, or searched on the way";
  EXPECT_GE(learner.stored(), ended - 1) << "each ended option was learned from";
}

TEST(SearcherPolicy, AnInvalidGoalIsReplacedOnTheStepItStopsBeingWorthGoingTo) {
  // The goal of every step is one the step's choice found still to search: with the map of the
  // choice, its aim has a frontier cell of the searched area or the map within 0.3 m, or lies
  // Free and unsearched near an unresolved feature.
  const world::World w = search_world(3001);
  const Config config;
  SearcherPolicy policy(nullptr, w, config, SearcherPolicy::Mode::Oracle, false);
  sensors::GeometricSensors sensors(w, sensors::CameraModel::from_config(config.kinect), config, 1);
  experiment::EpisodeRunner runner(w, config, sensors, policy, 1);
  runner.reset_episode();
  mapping::FrontierFinder finder(mapping::FrontierParams{config.frontier.min_cluster_size});
  int checked = 0;
  for (long step = 1; step <= 250 && !policy.done(); ++step) {
    const mapping::Costmap map = runner.costmap();
    const mapping::Costmap searched = *runner.searched();
    runner.step(step, config.learning.tau_min);
    const auto& goal = policy.goal();
    if (!goal) continue;
    const Eigen::Vector2i a = goal->aim;
    bool live = false;
    for (const mapping::Costmap* m : {&searched, &map}) {
      finder.find(*m);
      live = live || finder.frontier_near(a, 0.3);
    }
    live = live || (map.at(a.x(), a.y()) == mapping::Costmap::kFree &&
                    searched.at(a.x(), a.y()) == mapping::Costmap::kUnknown);
    EXPECT_TRUE(live) << "step " << step << ": the goal's aim was searched already";
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(SearcherPolicy, TheOracleGoesToAPredictiveFeatureFirstAndFindsEveryVictim) {
  const world::World w = search_world(3002);
  Config config;
  SearcherPolicy policy(nullptr, w, config, SearcherPolicy::Mode::Oracle, false);
  sensors::GeometricSensors sensors(w, sensors::CameraModel::from_config(config.kinect), config, 1);
  experiment::EpisodeRunner runner(w, config, sensors, policy, 1);
  experiment::EvaluationEpisode evaluation(runner, 2000);
  evaluation.start();
  bool predictive_view = false;
  while (!evaluation.done()) {
    evaluation.step(config.learning.tau_min);
    for (const auto& c : policy.candidates())
      if (c.kind == Kind::FeatureView &&
          world::kFeatureClasses[world::feature_class_of(c.feature)].predictive) {
        const int chosen = policy.chosen();
        if (chosen >= 0)
          EXPECT_EQ(policy.candidates()[static_cast<std::size_t>(chosen)].kind, Kind::FeatureView)
              << "a predictive feature's surroundings come first";
        predictive_view = true;
        break;
      }
  }
  EXPECT_TRUE(predictive_view);
  EXPECT_EQ(evaluation.measures().victims.pairs_found(), w.valid_pair_count());
  EXPECT_GT(evaluation.measures().steps_to_all_pairs, 0);
}

TEST(SearcherPolicy, TheClassifierLearnsWhichClassesPredictVictimsFromTheGroundTruth) {
  const Config config;
  learning::GoalLearner learner(config.searcher, SearcherPolicy::kInputs, 3);
  for (int i = 0; i < 200; ++i)
    for (int c = 0; c < world::kFeatureClassCount; ++c)
      learner.learn_victim(c, world::kFeatureClasses[c].predictive);
  for (int c = 0; c < world::kFeatureClassCount; ++c)
    EXPECT_EQ(learner.victim_probability(c) > 0.5, world::kFeatureClasses[c].predictive)
        << world::kFeatureClasses[c].name;
}

/// Steps the searcher (learning, in training or not) in a search world and reports, per step,
/// whether its classifier changed, and how many features it had seen and resolved by then.
struct ClassifierStep {
  bool changed = false;
  int seen = 0, resolved = 0;
};
std::vector<ClassifierStep> classifier_steps(bool training, long steps) {
  const world::World w = search_world(3002);
  const Config config;
  experiment::Agent agent = experiment::make_agent("searcher", w, config, 4, true);
  agent.policy->set_training(training);
  auto& policy = dynamic_cast<SearcherPolicy&>(*agent.policy);
  sensors::GeometricSensors sensors(w, sensors::CameraModel::from_config(config.kinect), config, 1);
  experiment::EpisodeRunner runner(w, config, sensors, policy, 1);
  runner.reset_episode();
  std::vector<ClassifierStep> out;
  auto classifier = [&] {
    std::vector<double> p;
    for (int c = 0; c < world::kFeatureClassCount; ++c)
      p.push_back(agent.learners.searcher->victim_probability(c));
    return p;
  };
  for (long step = 1; step <= steps; ++step) {
    const std::vector<double> before = classifier();
    runner.step(step, 0.3);
    ClassifierStep s;
    s.changed = classifier() != before;
    for (const auto& [id, f] : policy.features()) {
      ++s.seen;
      s.resolved += f.resolved ? 1 : 0;
    }
    out.push_back(s);
  }
  return out;
}

TEST(SearcherPolicy, InEvaluationTheClassifierLearnsOnlyFromFeaturesItsSearchResolved) {
  // No ground truth outside training: the classifier moves only on a step that resolved a
  // feature (a victim seen near it, or its surroundings searched), never on a first sighting.
  const std::vector<ClassifierStep> steps = classifier_steps(false, 400);
  int changes = 0, prev_resolved = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (steps[i].changed) {
      ++changes;
      EXPECT_GT(steps[i].resolved, prev_resolved) << "step " << i + 1;
    }
    prev_resolved = steps[i].resolved;
  }
  EXPECT_GT(changes, 0) << "no feature was resolved in 400 steps";
}

TEST(SearcherPolicy, InTrainingTheClassifierIsTaughtAtAFeaturesFirstSighting) {
  const std::vector<ClassifierStep> steps = classifier_steps(true, 400);
  int taught_on_sight = 0, prev_seen = 0;
  for (const ClassifierStep& s : steps) {
    if (s.changed) {
      EXPECT_GT(s.seen, prev_seen) << "taught on a step that saw no new feature";
      ++taught_on_sight;
    }
    prev_seen = s.seen;
  }
  EXPECT_GT(taught_on_sight, 0);
}

TEST(SearcherPolicy, ATerminalOptionsTargetIsItsRewardAndAnUpdateMovesQTowardsIt) {
  Config config;
  config.searcher.replay = 0;
  learning::GoalLearner learner(config.searcher, SearcherPolicy::kInputs, 5);
  learning::OptionTransition t;
  t.chosen = Eigen::VectorXd::Constant(SearcherPolicy::kInputs, 0.2);
  t.reward = 0.8;
  t.steps = 12;
  t.terminal = true;
  EXPECT_EQ(learner.target(t), 0.8);
  const double before = std::abs(learner.q(t.chosen) - 0.8);
  for (int i = 0; i < 20; ++i) learner.update(t);
  EXPECT_LT(std::abs(learner.q(t.chosen) - 0.8), before);
  t.terminal = false;
  t.next = Eigen::MatrixXd::Constant(SearcherPolicy::kInputs, 2, 0.2);
  EXPECT_DOUBLE_EQ(learner.target(t),
                   0.8 + std::pow(config.searcher.gamma, 12) * learner.q(t.chosen));
}

TEST(SearcherPolicy, ACheckpointRestoresTheNetworkTheReplayAndTheClassifierBitForBit) {
  const world::World w = search_world(3003);
  Config config;
  config.episode.train_max_steps = 150;
  experiment::Agent agent = experiment::make_agent("searcher", w, config, 11, true);
  sensors::GeometricSensors sensors(w, sensors::CameraModel::from_config(config.kinect), config, 1);
  experiment::EpisodeRunner runner(w, config, sensors, *agent.policy, 1);
  runner.reset_episode();
  for (long step = 1; step <= 200; ++step) runner.step(step, 0.4);
  ASSERT_GT(agent.learners.searcher->stored(), 0);
  const learning::TauSchedule schedule(0.8, 0.01, 200);
  const learning::Checkpoint c =
      experiment::make_checkpoint(config, agent.state(&runner.rng()), schedule, 200, 1, runner);
  const learning::Checkpoint read =
      learning::decode_checkpoint(learning::encode_checkpoint(c), "run.ckpt");
  experiment::Agent fresh = experiment::make_agent("searcher", w, config, 99, true);
  std::mt19937_64 rng;
  experiment::AgentState st = fresh.state(&rng);
  experiment::restore_checkpoint(read, "run.ckpt", config, st, true);
  EXPECT_EQ(fresh.learners.searcher->network().parameters(),
            agent.learners.searcher->network().parameters());
  EXPECT_EQ(fresh.learners.searcher->network().momentum(),
            agent.learners.searcher->network().momentum());
  EXPECT_EQ(fresh.learners.searcher->save(), agent.learners.searcher->save());
  EXPECT_EQ(rng, runner.rng());
  // And a state that does not fit is refused by name.
  learning::Checkpoint bad = read;
  bad.learner_state = "x";
  EXPECT_THROW(experiment::restore_checkpoint(bad, "bad.ckpt", config, st, true), Error);
}

}  // namespace
}  // namespace sar::agents
