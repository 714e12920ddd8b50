// The frontier agent: it explores the paper's room and the two-room world to completion in
// geometric mode within the evaluation budget, with the RL agent's actions, and stops when done.
#include "engine/agents/frontier_policy.h"

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "engine/config/config.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/evaluation_episode.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/world/world_loader.h"
#include "tests/support/error_message.h"

namespace sar::agents {
namespace {

/// What one evaluation episode of the frontier agent did.
struct Episode {
  long explored_at = -1;  ///< step at which coverage reached episode.coverage_complete
  long steps = 0;         ///< steps taken
  bool done = false;      ///< the agent reported no frontier left
  int bumped_steps = 0;
  double coverage = 0.0;
  int blacklisted = 0;
};

world::World load(const std::string& name) {
  return world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/" + name);
}

/// The frontier agent at the start of an episode in geometric mode (w must outlive it; the
/// config is copied, since the runner keeps a reference).
struct FrontierEpisode {
  FrontierEpisode(const world::World& w, const Config& c, std::uint64_t seed)
      : config(c),
        policy(config),
        sensors(w, sensors::CameraModel::from_config(config.kinect), config, seed),
        runner(w, config, sensors, policy, seed) {
    runner.reset_episode();
  }
  const Config config;
  FrontierPolicy policy;
  sensors::GeometricSensors sensors;
  experiment::EpisodeRunner runner;
};

/// One evaluation episode of the frontier agent, as `sar eval` runs it.
Episode explore(const world::World& w, const Config& config, std::uint64_t seed) {
  FrontierEpisode e(w, config, seed);
  experiment::EvaluationEpisode evaluation(e.runner, config.episode.eval_max_steps);
  evaluation.start();
  while (!evaluation.done()) evaluation.step(config.learning.tau_min);
  const experiment::EvaluationMeasures& m = evaluation.measures();
  Episode run;
  run.explored_at = m.steps_to_explore;
  run.steps = m.steps;
  run.done = m.policy_done;
  run.bumped_steps = m.bumped_steps;
  run.coverage = e.runner.coverage();
  run.blacklisted = static_cast<int>(e.policy.blacklist().size());
  return run;
}

void expect_complete(const std::string& world_name, const Config& config, std::uint64_t seed) {
  const world::World w = load(world_name);
  const Episode run = explore(w, config, seed);
  std::printf(
      "[ frontier ] %s seed %llu noise %d: explored at %ld, %ld steps, done %d, coverage %.4f, "
      "bumped steps %d, blacklisted %d\n",
      world_name.c_str(), static_cast<unsigned long long>(seed), config.kinect.noise ? 1 : 0,
      run.explored_at, run.steps, run.done ? 1 : 0, run.coverage, run.bumped_steps,
      run.blacklisted);
  EXPECT_GT(run.explored_at, 0) << world_name << " seed " << seed << ": coverage only "
                                << run.coverage;
  EXPECT_LE(run.explored_at, config.episode.eval_max_steps);
  EXPECT_GE(run.coverage, config.episode.coverage_complete);
}

TEST(FrontierPolicy, ExploresThePaperRoomToCompletion) {
  expect_complete("paper_room.yaml", Config{}, 1);
}

TEST(FrontierPolicy, ExploresTheTwoRoomWorldToCompletion) {
  expect_complete("two_rooms.yaml", Config{}, 1);
}

TEST(FrontierPolicy, ExploresAGeneratedMediumWorldToCompletion) {
  // 20 x 20 m, 7 rooms joined by doors in a tree, 5 boxes (world set medium, seed 1000).
  Config config;
  config.episode.eval_max_steps = 3000;
  expect_complete("generated/medium_example.yaml", config, 1);
}

TEST(FrontierPolicy, ExploresBothWorldsWithNoisyDepthForSeveralSeeds) {
  Config config;
  config.kinect.noise = true;  // the seed drives the depth noise: each seed is another run
  for (std::uint64_t seed : {1, 2, 3}) {
    expect_complete("paper_room.yaml", config, seed);
    expect_complete("two_rooms.yaml", config, seed);
  }
}

TEST(FrontierPolicy, StopsWhenNoFrontierIsLeft) {
  // Stepped until the policy is done: an evaluation episode ends earlier once the room is
  // explored and every victim found.
  const world::World w = load("paper_room.yaml");
  const Config config;
  FrontierEpisode e(w, config, 1);
  long steps = 0, explored_at = -1;
  while (!e.policy.done() && steps < 3000) {
    e.runner.step(++steps, config.learning.tau_min);
    if (explored_at < 0 && e.runner.exploration_complete()) explored_at = steps;
  }
  EXPECT_TRUE(e.policy.done()) << "still exploring after " << steps << " steps";
  EXPECT_GT(explored_at, 0);
  EXPECT_LE(explored_at, steps);
}

TEST(FrontierPolicy, SameSeedGivesTheSameRun) {
  const world::World w = load("two_rooms.yaml");
  Config config;
  config.kinect.noise = true;
  config.episode.eval_max_steps = 120;
  const Episode a = explore(w, config, 7), b = explore(w, config, 7);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.coverage, b.coverage);
  EXPECT_EQ(a.bumped_steps, b.bumped_steps);
}

/// A 4 x 4 m map of 0.05 m cells over [0, 4]^2: Free where x < free_to (m), Unknown beyond.
mapping::Costmap half_known_map(double free_to) {
  mapping::Costmap map(Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(4.0, 4.0)),
                       0.05);
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x)
      if (map.cell_to_world(x, y).x() < free_to) map.set(x, y, mapping::Costmap::kFree);
  return map;
}

/// The policy's choice at pose on map.
Choice choose_on(FrontierPolicy& policy, const mapping::Costmap& map, const Pose2& pose) {
  sensors::Observation obs;
  obs.pose = pose;
  const Eigen::VectorXd state = Eigen::VectorXd::Zero(44);
  std::mt19937_64 rng(1);
  return policy.choose(PolicyInput{state, obs, 0.01, &map}, rng);
}

TEST(FrontierPolicy, TurnsTowardAFrontierBehindItAndDrivesAtOneAhead) {
  const mapping::Costmap map = half_known_map(3.0);  // the frontier runs along x = 3 m
  FrontierPolicy policy{Config{}};
  EXPECT_EQ(choose_on(policy, map, {1.0, 2.0, 0.0}).action, sim::Action::Forward);
  ASSERT_TRUE(policy.target());
  EXPECT_GT(map.cell_to_world(policy.target()->goal.x(), policy.target()->goal.y()).x(), 2.9);
  policy.reset_episode();
  const sim::Action back = choose_on(policy, map, {1.0, 2.0, kPi}).action;
  EXPECT_TRUE(back == sim::Action::L60 || back == sim::Action::R60) << sim::action_name(back);
  policy.reset_episode();
  EXPECT_EQ(choose_on(policy, map, {1.0, 2.0, 0.5}).action, sim::Action::R30)
      << "nearest turn to -0.5 rad";
  EXPECT_FALSE(policy.done());
}

TEST(FrontierPolicy, IsDoneAfterALookAroundWhenTheOnlyFrontierLiesBehindAWall) {
  mapping::Costmap map = half_known_map(3.0);
  for (int y = 0; y < map.height(); ++y)
    map.set(40, y, mapping::Costmap::kLethal);  // a wall at x = 2 m
  FrontierPolicy policy{Config{}};
  // Frontiers are left but none can be reached: a full turn in place (6 x L60) in case it shows
  // a way, then, the map unchanged, done on the next step (a last look, L60).
  for (int look = 1; look <= 6; ++look) {
    EXPECT_EQ(choose_on(policy, map, {1.0, 2.0, look * kPi / 3}).action, sim::Action::L60);
    EXPECT_FALSE(policy.done()) << "gave up before its look around, at turn " << look;
  }
  const Choice c = choose_on(policy, map, {1.0, 2.0, 0.0});
  EXPECT_TRUE(policy.done());
  EXPECT_EQ(c.action, sim::Action::L60) << "a last look";
  EXPECT_TRUE(policy.path().empty());
  policy.reset_episode();
  EXPECT_FALSE(policy.done());
}

TEST(FrontierPolicy, AMapThatGrewSinceItGaveUpMakesItTryAgainBeforeItIsDone) {
  // The robot stands on the only frontier (x = 3 m), which stays one: it is given up on at once.
  // A pocket walled off from the free space (no frontier) is unknown at first.
  mapping::Costmap map = half_known_map(3.0);
  for (int y = 0; y <= 20; ++y)
    for (int x = 0; x <= 20; ++x)
      map.set(x, y, (x == 20 || y == 20) ? mapping::Costmap::kLethal : mapping::Costmap::kUnknown);
  FrontierPolicy policy{Config{}};
  const Pose2 at_frontier{2.975, 2.0, 0.0};
  for (int look = 1; look <= 6; ++look) choose_on(policy, map, at_frontier);
  EXPECT_FALSE(policy.done());
  // The look showed the pocket (1 m^2): what was given up on is tried again, then looked for
  // again, before the policy gives up.
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) map.set(x, y, mapping::Costmap::kFree);
  choose_on(policy, map, at_frontier);
  EXPECT_FALSE(policy.done()) << "the map grew by 1 m^2, yet it did not try again";
  for (int look = 1; look <= 5; ++look) choose_on(policy, map, at_frontier);
  EXPECT_FALSE(policy.done());
  choose_on(policy, map, at_frontier);
  EXPECT_TRUE(policy.done()) << "the map stopped growing: done after the second look";
}

TEST(FrontierPolicy, AFrontierItCannotReachIsApproachedFromTheNearestReachableCell) {
  // A room (x < 2 m) with a wall at x = 2 m and a 1 m door (y from 1.5 to 2.5 m). Beyond it, the
  // only free cells are a one-cell ray seen through the door, passing 0.1 m from the jamb (too
  // thin and too near to drive on): the whole frontier, and no goal of it can be reached.
  mapping::Costmap map(Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(4.0, 4.0)),
                       0.05);
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < 40; ++x) map.set(x, y, mapping::Costmap::kFree);
  for (int y = 0; y < map.height(); ++y)
    if (y < 30 || y >= 50) map.set(40, y, mapping::Costmap::kLethal);
  for (int x = 40; x < 76; ++x) map.set(x, 31, mapping::Costmap::kFree);  // the ray, y = 1.575 m
  FrontierPolicy policy{Config{}};
  const Choice c = choose_on(policy, map, {1.0, 2.0, 0.0});
  EXPECT_FALSE(policy.done()) << "gave up on a frontier it can see through a door";
  ASSERT_TRUE(policy.target());
  const Eigen::Vector2d goal =
      map.cell_to_world(policy.target()->goal.x(), policy.target()->goal.y());
  EXPECT_LT(goal.x(), 2.0) << "the goal is on this side of the door";
  EXPECT_GT(goal.x(), 0.9) << "within the approach radius of the ray";
  EXPECT_FALSE(policy.path().empty());
  EXPECT_NE(c.action, sim::Action::L60);
}

TEST(FrontierPolicy, AStartFacingAWallInsideTheBlindZoneLooksAroundInsteadOfGivingUp) {
  // 0.3 m from the east wall, facing it: the Kinect (0.087 m behind the centre) sees the wall
  // nearer than its 0.45 m minimum, so the first map is only the robot's footprint, whose rim is
  // a frontier at its feet. (Generated worlds start like this: world set small, seed 2001.)
  world::World w = load("paper_room.yaml");
  w.start = {4.7, 0.0, 0.0};
  const Episode run = explore(w, Config{}, 1);
  EXPECT_GT(run.steps, 6) << "it gave up after " << run.steps << " steps";
  EXPECT_GT(run.explored_at, 0) << "coverage only " << run.coverage;
}

TEST(FrontierPolicy, IsDoneOnAFullyKnownMap) {
  const mapping::Costmap map = half_known_map(5.0);
  FrontierPolicy policy{Config{}};
  choose_on(policy, map, {1.0, 2.0, 0.0});
  EXPECT_TRUE(policy.done());
}

TEST(FrontierPolicy, NeedsTheCostmap) {
  const world::World w = load("paper_room.yaml");
  FrontierEpisode e(w, Config{}, 1);
  std::mt19937_64 rng(1);
  const PolicyInput input{e.runner.state(), e.runner.observation(), 0.01};
  EXPECT_EQ(test::error_message_of<LogicError>([&] { e.policy.choose(input, rng); }, "no costmap"),
            "frontier policy: the episode gave it no costmap (PolicyInput::costmap)");
}

TEST(FrontierPolicy, UsesOnlyTheRlAgentsMotionActions) {
  const world::World w = load("paper_room.yaml");
  FrontierEpisode e(w, Config{}, 1);
  int forwards = 0, turns = 0;
  for (long step = 1; step <= 60; ++step) {
    const sim::Action a = e.runner.step(step, 0.01).choice.action;
    EXPECT_NE(a, sim::Action::L90);
    EXPECT_NE(a, sim::Action::R90);
    (a == sim::Action::Forward ? forwards : turns)++;
  }
  EXPECT_GT(forwards, 0);
  EXPECT_GT(turns, 0);
}

}  // namespace
}  // namespace sar::agents
