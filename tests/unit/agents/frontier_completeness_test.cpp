// The frontier baseline never quits early: in generated small and medium worlds (among them every
// small world of seeds 1-200 where an explorer that only pursued reachable frontier goals stopped
// early, at 1-87 % coverage) and in a side room behind a 1.0 m door seen only as a thin strip, it
// explores to episode.coverage_complete within the evaluation budget, as it does in the large
// world where its steering once turned there and back on the spot. A run that ends with the
// policy done short of that is an error naming the world, the step and what was left.
// (The measurement over 200 worlds per set: docs/results/frontier_completeness.md.) And
// frontier-search, the exhaustive searcher, finds the small victim tags exploration passes by.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/agents/frontier_policy.h"
#include "engine/config/config.h"
#include "engine/core/error.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/evaluation_episode.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/world/world_generator.h"
#include "engine/world/world_loader.h"

namespace sar::agents {
namespace {

const std::string kAssets = std::string(SAR_SOURCE_DIR) + "/assets";

/// One evaluation episode of the frontier agent in w, as `sar eval` runs it (geometric, seed 1),
/// checked: it must reach coverage_complete, and must not be done before.
void expect_explored(const world::World& w, long max_steps) {
  Config config;
  config.episode.eval_max_steps = static_cast<int>(max_steps);
  FrontierPolicy policy(config);
  sensors::GeometricSensors sensors(w, sensors::CameraModel::from_config(config.kinect), config, 1);
  experiment::EpisodeRunner runner(w, config, sensors, policy, 1);
  experiment::EvaluationEpisode evaluation(runner, max_steps);
  evaluation.start();
  while (!evaluation.done()) evaluation.step(config.learning.tau_min);
  const experiment::EvaluationMeasures& m = evaluation.measures();
  if (m.policy_done && m.steps_to_explore < 0)
    ADD_FAILURE() << w.name << ": the frontier agent stopped at step " << m.steps
                  << " with coverage " << runner.coverage() << " (complete is "
                  << config.episode.coverage_complete << "), "
                  << policy.frontiers().frontiers().size() << " frontier clusters left, "
                  << policy.blacklist().size() << " blacklisted";
  else
    EXPECT_GT(m.steps_to_explore, 0) << w.name << ": not explored in " << max_steps
                                     << " steps (coverage " << runner.coverage() << ")";
}

world::World generated(const std::string& set, std::uint64_t seed) {
  return world::generate_world(
      world::load_generator_params(kAssets + "/worlds/sets/" + set + ".yaml"), seed);
}

TEST(FrontierCompleteness, TheSideRoomBehindAOneMetreDoorIsExplored) {
  // Seen from the start, the hall is a strip of free cells through the doorway: a frontier
  // whose goal the robot cannot reach; it must drive to the door instead of stopping.
  expect_explored(world::load_world(kAssets + "/worlds/side_room.yaml"), 1000);
}

TEST(FrontierCompleteness, EverySmallWorldOfASampleIsExplored) {
  // Seeds 1-20, and every other seed of 1-200 where the rule that only pursued reachable goals
  // stopped early (4, 17 and 20 are among 1-20).
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = 1; s <= 20; ++s) seeds.push_back(s);
  for (std::uint64_t s : {32, 46, 58, 65, 71, 112, 126, 138, 146, 173}) seeds.push_back(s);
  for (std::uint64_t s : seeds) expect_explored(generated("small", s), 1000);
}

TEST(FrontierCompleteness, MediumWorldsWithDoorsSeenAsStripsAreExplored) {
  // Where an explorer that looked around and retried, but never approached a frontier it could
  // not reach, stopped at 37-87 % coverage with a room behind a door unexplored.
  for (std::uint64_t s : {9, 15, 34, 119, 150}) expect_explored(generated("medium", s), 2000);
}

TEST(FrontierCompleteness, AGoalThatIsNoFrontierCellStillCountsItsProgress) {
  // medium 154 and 171: a cluster none of whose cells is traversable gets a goal beside it,
  // which is let go as explored at every step and chosen again; while progress restarted with
  // each choice, the robot turned L15, R15, L15, ... in place until the step limit.
  for (std::uint64_t s : {154, 171}) expect_explored(generated("medium", s), 2000);
}

TEST(FrontierCompleteness, ARobotWhoseEveryForwardCutsTheInflatedZoneDrivesOn) {
  // large 179: at a bend, forward and every turn's forward passed nearer an obstacle than the
  // inflated radius though the path itself kept clear; the last-resort L60 and the turn back to
  // the waypoint alternated on the spot until every target was given up, at coverage 0.37.
  expect_explored(generated("large", 179), 4000);
}

TEST(FrontierSearch, FindsEveryVictimTagThatExplorationAt5MetresPassesBy) {
  // Small victim tags are decoded only within about 3 m, and low: the explorer, done when every
  // place was seen from within 5 m, passes some by; the searcher, done only when every place
  // was seen from within frontier.search_range, finds them all.
  Config config;
  config.episode.eval_max_steps = 3000;
  int explorer_found = 0, searcher_found = 0, victims = 0;
  for (std::uint64_t seed : {3000, 3001, 3002, 3003}) {
    const world::World w = generated("search_small", seed);
    victims += w.valid_pair_count();
    for (const bool search : {false, true}) {
      FrontierPolicy policy(config, search);
      sensors::GeometricSensors sensors(w, sensors::CameraModel::from_config(config.kinect), config,
                                        1);
      experiment::EpisodeRunner runner(w, config, sensors, policy, 1);
      experiment::EvaluationEpisode evaluation(runner, 3000);
      evaluation.start();
      ASSERT_EQ(runner.searched() != nullptr, search);
      while (!evaluation.done()) evaluation.step(config.learning.tau_min);
      (search ? searcher_found : explorer_found) += runner.pairs_found();
      // The evaluation's tally saw every tag the runner's did: a victim found has been seen,
      // and so, in these worlds, has its feature.
      for (const experiment::VictimLead& l : evaluation.measures().victims.leads()) {
        const bool found =
            runner.victims().pairs()[static_cast<std::size_t>(w.find_tag(l.victim)->pair)].found;
        EXPECT_EQ(l.victim_seen >= 0, found) << w.name << " victim " << l.victim;
        EXPECT_EQ(evaluation.measures().victims.tags_first_seen(),
                  runner.victims().tags_first_seen());
      }
      if (search) {
        EXPECT_EQ(runner.pairs_found(), w.valid_pair_count())
            << w.name << ": frontier-search missed";
        // What was seen from near was seen: the searched area lies inside the map's known part.
        const mapping::Costmap& seen = *runner.searched();
        for (int y = 0; y < seen.height(); ++y)
          for (int x = 0; x < seen.width(); ++x) {
            if (seen.at(x, y) != mapping::Costmap::kUnknown) {
              ASSERT_NE(runner.costmap().at(x, y), mapping::Costmap::kUnknown) << x << ", " << y;
            }
          }
      }
    }
  }
  EXPECT_EQ(searcher_found, victims);
  EXPECT_LT(explorer_found, victims) << "the worlds do not tell the two apart";
}

TEST(FrontierSearch, NeedsTheSearchedArea) {
  const Config config;
  FrontierPolicy policy(config, true);
  EXPECT_STREQ(policy.name(), "frontier-search");
  EXPECT_DOUBLE_EQ(policy.search_range(), config.frontier.search_range);
  EXPECT_DOUBLE_EQ(FrontierPolicy(config).search_range(), 0.0);
  const world::World w = world::load_world(kAssets + "/worlds/side_room.yaml");
  const mapping::Costmap map(w, config.mapping);
  const Eigen::VectorXd state = Eigen::VectorXd::Zero(52);
  sensors::Observation obs;
  obs.pose = w.start;
  std::mt19937_64 rng(1);
  EXPECT_THROW(policy.choose({state, obs, 1.0, &map}, rng), LogicError);
}

}  // namespace
}  // namespace sar::agents
