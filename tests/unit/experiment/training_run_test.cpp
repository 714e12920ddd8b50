// Whole training runs in geometric mode: the tabular learner learns collision avoidance, and a
// run is reproducible to the byte.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/agents/rl_policy.h"
#include "engine/agents/tabular_policy.h"
#include "engine/config/config.h"
#include "engine/core/yaml_reader.h"
#include "engine/experiment/agent_factory.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/step_csv.h"
#include "engine/experiment/training_run.h"
#include "engine/learning/boltzmann.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/world/world_loader.h"
#include "tests/unit/experiment/episode_fixture.h"

namespace sar::experiment {
namespace {

world::World paper_room(double start_yaw) {
  world::World w =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml");
  w.start.yaw = start_yaw;
  return w;
}

/// Bumped steps among the first and the last 200 of a 1000-step tabular training run.
std::pair<int, int> tabular_bumps(std::uint64_t seed) {
  // Facing east: the 90-degree turns keep the robot axis-aligned, so it meets walls head-on.
  const world::World w = paper_room(0.0);
  const Config config;
  learning::TabularQ table(config.learning);
  agents::TabularPolicy policy(table, config, true);
  sensors::GeometricSensors sensors(w, sensors::CameraModel::from_config(config.kinect), config,
                                    seed);
  EpisodeRunner runner(w, config, sensors, policy, seed);
  TrainingRun run(runner,
                  learning::TauSchedule(config.learning.tau_max, config.learning.tau_min, 1000));
  run.start();
  int first = 0, last = 0;
  while (!run.finished()) {
    const StepRecord r = run.step();
    if (!r.bumps.any()) continue;
    if (r.step <= 200) ++first;
    if (r.step > 800) ++last;
  }
  return {first, last};
}

TEST(TrainingRun, TabularLearnerBumpsLessAtTheEndThanAtTheStart) {
  int first = 0, last = 0;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    const auto [f, l] = tabular_bumps(seed);
    EXPECT_LE(l, f) << "seed " << seed;
    first += f;
    last += l;
  }
  EXPECT_LT(last, first) << "bumps in the first 200 steps " << first << ", in the last 200 "
                         << last;
  EXPECT_GT(first, 0) << "the run never bumped: the test shows nothing";
}

std::string train_log(std::uint64_t seed, const std::string& name) {
  const world::World w = paper_room(kPi / 4);
  const Config config;
  learning::QLearner q(config.learning, seed);
  agents::RlPolicy policy(q, w, config.learning, std::nullopt, true);
  sensors::GeometricSensors sensors(w, sensors::CameraModel::from_config(config.kinect), config,
                                    seed);
  EpisodeRunner runner(w, config, sensors, policy, seed);
  const learning::TauSchedule tau(config.learning.tau_max, config.learning.tau_min, 150);
  const std::string path = (std::filesystem::path(testing::TempDir()) / name).string();
  {
    StepCsv csv(path);
    runner.reset_episode();
    for (long step = 1; step <= 150; ++step) csv.write(runner.step(step, tau.at(step - 1)));
    csv.close();
  }
  return read_text_file(path);
}

TEST(TrainingRun, SameSeedAndConfigGiveAByteIdenticalLog) {
  const std::string a = train_log(9, "det_a.csv"), b = train_log(9, "det_b.csv");
  EXPECT_GT(a.size(), 150u * 50u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, train_log(10, "det_c.csv")) << "another seed should give another run";
}

/// Coverage after `steps` evaluation steps from the start pose (fresh map, learning on as
/// `sar eval` does it) of `policy`, which acts at temperature tau.
double coverage_after(const world::World& w, const Config& config, agents::Policy& policy,
                      std::uint64_t seed, long steps, double tau) {
  sensors::GeometricSensors sensors(w, sensors::CameraModel::from_config(config.kinect), config,
                                    seed);
  EpisodeRunner runner(w, config, sensors, policy, seed);
  runner.reset_episode();
  for (long step = 1; step <= steps; ++step) runner.step(step, tau);
  return runner.coverage();
}

TEST(TrainingRun, RlAgentTrainedFor1000StepsCoversMoreBy300StepsThanTheRandomWalk) {
  // The paper's protocol (§IV.III) in geometric mode: train 1000 steps, then evaluate from the
  // start pose at tau_min; the random walk is an untrained agent at tau = 1 (learning on, too).
  const world::World w = paper_room(kPi / 4);
  const Config config;
  double rl_sum = 0.0, random_sum = 0.0;
  int rl_wins = 0;
  const std::vector<std::uint64_t> seeds = {1, 2, 3, 4, 5};
  for (std::uint64_t seed : seeds) {
    learning::QLearner trained(config.learning, seed);
    agents::RlPolicy rl(trained, w, config.learning, std::nullopt, true);
    {
      sensors::GeometricSensors sensors(w, sensors::CameraModel::from_config(config.kinect), config,
                                        seed);
      EpisodeRunner runner(w, config, sensors, rl, seed);
      TrainingRun run(
          runner, learning::TauSchedule(config.learning.tau_max, config.learning.tau_min, 1000));
      run.start();
      while (!run.finished()) run.step();
    }
    const double rl_coverage =
        coverage_after(w, config, rl, seed + 100, 300, config.learning.tau_min);

    learning::QLearner untrained(config.learning, seed);
    agents::RlPolicy random(untrained, w, config.learning, 1.0, true, "random");
    const double random_coverage = coverage_after(w, config, random, seed + 100, 300, 1.0);
    std::cout << "[ coverage at step 300 ] seed " << seed << ": rl " << rl_coverage
              << ", random walk " << random_coverage << "\n";
    rl_sum += rl_coverage;
    random_sum += random_coverage;
    // Both completing exploration is no loss: the goal is the complete map.
    if (rl_coverage > random_coverage || rl_coverage >= config.episode.coverage_complete) ++rl_wins;
  }
  const double n = static_cast<double>(seeds.size());
  EXPECT_GT(rl_sum / n, random_sum / n + 0.02)
      << "mean coverage: rl " << rl_sum / n << ", random " << random_sum / n;
  EXPECT_GE(rl_wins, 4) << "the trained agent beat the random walk in " << rl_wins << " of 5 seeds";
}
}  // namespace
}  // namespace sar::experiment

namespace sar::experiment {
namespace {

TEST(TrainingRun, StepsAreNumberedFromOneAtTheSchedulesTemperature) {
  test::Episode e("rl", 6);
  const learning::TauSchedule schedule(e.config.learning.tau_max, e.config.learning.tau_min, 20);
  TrainingRun run(e.runner, schedule, 5);
  run.start();
  std::vector<long> due;
  while (!run.finished()) {
    const StepRecord r = run.step();
    EXPECT_EQ(r.step, run.steps_done());
    EXPECT_EQ(r.tau, schedule.at(r.step - 1));
    if (run.checkpoint_due()) due.push_back(r.step);
  }
  EXPECT_EQ(run.steps_done(), 20);
  EXPECT_EQ(due, (std::vector<long>{5, 10, 15, 20}));
}

TEST(TrainingRun, AResumedRunGoesOnFromTheStepAfterItsCheckpoint) {
  test::Episode e("rl", 6);
  TrainingRun run(e.runner, learning::TauSchedule(0.8, 0.01, 10));
  e.runner.reset_episode();
  run.resume(7);
  EXPECT_FALSE(run.finished());
  EXPECT_EQ(run.step().step, 8);
  run.step();
  run.step();
  EXPECT_TRUE(run.finished());
}

TEST(TrainingRun, ATrainingStepThatCompletesExplorationStartsANewEpisode) {
  Config config;
  config.episode.coverage_complete = 0.05;  // the first steps already see this much
  test::Episode e("rl", 3, config);
  e.runner.reset_episode();
  const StepRecord r = training_step(e.runner, 1, 0.5);
  ASSERT_TRUE(r.exploration_complete) << "coverage " << r.coverage;
  EXPECT_EQ(r.episode, 1) << "the record is the step's, of the episode it completed";
  EXPECT_EQ(e.runner.episode(), 2);
  EXPECT_LT(e.runner.coverage(), r.coverage) << "the new episode starts with a fresh map";
  EXPECT_EQ(e.runner.observation().pose.x, test::paper_room().start.x);
}

TEST(TrainingRun, AnEpisodeEndsAtTrainMaxStepsWhenExplorationIsSlow) {
  Config config;
  config.episode.train_max_steps = 4;
  test::Episode e("rl", 3, config);
  TrainingRun run(e.runner, learning::TauSchedule(0.8, 0.01, 10));
  run.start();
  std::vector<int> episodes;
  while (!run.finished()) episodes.push_back(run.step().episode);
  EXPECT_EQ(episodes, (std::vector<int>{1, 1, 1, 1, 2, 2, 2, 2, 3, 3}));
  EXPECT_EQ(run.ended_episodes(), 2);
  EXPECT_EQ(run.completed_episodes(), 0) << "cut short, not completed";
  EXPECT_EQ(e.runner.episode_steps(), 2);
}

TEST(TrainingRun, EpisodesCycleThroughTheRunnersOfAWorldMixInOrder) {
  Config config;
  config.episode.train_max_steps = 3;
  const world::World office =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/office.yaml");
  Agent agent = make_agent("rl", test::paper_room(), config, 5, true);
  const std::unique_ptr<agents::Policy> in_office =
      make_policy("rl", agent.learners, office, config, true);
  sensors::GeometricSensors room_sensors(
      test::paper_room(), sensors::CameraModel::from_config(config.kinect), config, 5);
  sensors::GeometricSensors office_sensors(office, sensors::CameraModel::from_config(config.kinect),
                                           config, 5);
  EpisodeRunner room(test::paper_room(), config, room_sensors, *agent.policy, 5);
  EpisodeRunner in(office, config, office_sensors, *in_office, 5);
  TrainingRun run({&room, &in}, learning::TauSchedule(0.8, 0.01, 9));
  run.start();
  std::vector<std::string> worlds;
  while (!run.finished()) {
    const std::string name = run.runner().world().name;
    const StepRecord r = run.step();
    worlds.push_back(name);
    // The pose is the world's: each runner steps its own robot.
    const world::World& w = name == "office" ? office : test::paper_room();
    EXPECT_TRUE(w.bounds.contains(r.pose.position())) << name << " step " << r.step;
  }
  EXPECT_EQ(worlds,
            (std::vector<std::string>{"paper_room", "paper_room", "paper_room", "office", "office",
                                      "office", "paper_room", "paper_room", "paper_room"}));
  EXPECT_EQ(room.episode(), 2);
  EXPECT_EQ(in.episode(), 2) << "started again when the last step ended the room's episode";
  EXPECT_EQ(run.runner().world().name, "office") << "the next episode starts in the office";
}

}  // namespace
}  // namespace sar::experiment
