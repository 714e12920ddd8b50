// EpisodeRunner when the physics diverges (docs/architecture.md §4): a counted warning and an
// episode reset, nothing learned from the broken step, and the run goes on.
#include <cstdio>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "engine/agents/rl_policy.h"
#include "engine/config/config.h"
#include "engine/experiment/episode_runner.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/world/world_loader.h"

namespace sar::experiment {
namespace {

TEST(PhysicsReset, ADivergingStepIsACountedWarningAndAnEpisodeResetAndTheRunGoesOn) {
  const world::World w =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml");
  Config config;
  config.sim.contact_dissipation =
      1e18;  // Simbody cannot integrate a wall contact (RobotDivergence)
  learning::QLearner q(config.learning, 3);
  agents::RlPolicy walk(q, w, config.learning, 1.0, true, "random");
  sensors::GeometricSensors sensors(w, sensors::CameraModel::from_config(config.kinect), config, 3);
  EpisodeRunner runner(w, config, sensors, walk, 3);
  runner.reset_episode();

  std::optional<StepRecord> reset;
  long step = 1;
  for (; step <= 400 && !reset; ++step) {
    const Eigen::VectorXd before = q.network().parameters();
    const StepRecord r = runner.step(step, 1.0);
    if (!r.physics_reset) continue;
    reset = r;
    EXPECT_EQ(q.network().parameters(), before) << "the diverged step was learned from";
  }
  ASSERT_TRUE(reset) << "the random walk never diverged in 400 steps: the test shows nothing";
  EXPECT_EQ(runner.physics_resets(), 1);
  EXPECT_EQ(reset->episode, 2);
  EXPECT_EQ(runner.episode(), 2);
  EXPECT_EQ(reset->reward.total(), 0.0);
  EXPECT_EQ(reset->pose.x, w.start.x);
  EXPECT_EQ(reset->pose.y, w.start.y);
  EXPECT_EQ(runner.pairs_found(), 0);
  EXPECT_EQ(reset->physics_warning.rfind("physics diverged at t = ", 0), 0U)
      << reset->physics_warning;
  const std::string message = physics_reset_message(*reset, runner.physics_resets());
  std::printf("[ warning ] %s\n", message.c_str());
  EXPECT_EQ(message.rfind("step " + std::to_string(reset->step) + ": physics diverged", 0), 0U)
      << message;
  EXPECT_NE(message.find("episode 2 starts over at the start pose (1 physics reset so far)"),
            std::string::npos)
      << message;

  // The run goes on from the start pose.
  const StepRecord next = runner.step(step, 1.0);
  EXPECT_EQ(next.episode, 2);
  EXPECT_GT(next.frames, 0);
}

}  // namespace
}  // namespace sar::experiment
