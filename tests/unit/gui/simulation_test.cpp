// The GUI's simulation, in process with geometric sensors: its modes run the engine's protocol
// (an evaluation ends where `sar eval` ends it), it shows the choice the policy made, and its
// checkpoints load back.
#include "app/gui/simulation.h"

#include <cmath>
#include <filesystem>
#include <memory>
#include <numeric>

#include <gtest/gtest.h>

#include "engine/agents/frontier_policy.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/evaluation_episode.h"
#include "engine/sensors/geometric_sensors.h"
#include "tests/unit/gui/gui_fixture.h"

namespace sar::gui {
namespace {

SimulationSettings geometric(Mode mode, std::uint64_t seed) {
  SimulationSettings s;
  s.mode = mode;
  s.sensors = "geometric";
  s.seed = seed;
  return s;
}

TEST(Simulation, AFrontierEvaluationEndsWhereSarEvalEndsIt) {
  const app::Scene& scene = test::paper_scene();
  Simulation sim(scene, geometric(Mode::Frontier, 3));
  long steps = 0;
  while (!sim.evaluation_done() && steps < 2000) {
    sim.step();
    ++steps;
  }
  ASSERT_TRUE(sim.evaluation_done());

  // The same episode through the engine's protocol directly, as `sar eval --policy frontier`.
  agents::FrontierPolicy policy(scene.config);
  sensors::GeometricSensors sensors(
      scene.world, sensors::CameraModel::from_config(scene.config.kinect), scene.config, 3);
  experiment::EpisodeRunner runner(scene.world, scene.config, sensors, policy, 3);
  experiment::EvaluationEpisode eval(runner, scene.config.episode.eval_max_steps);
  eval.start();
  while (!eval.done()) eval.step(scene.config.learning.tau_min);
  EXPECT_EQ(steps, eval.measures().steps);
  EXPECT_EQ(sim.pose().x, runner.observation().pose.x);
  EXPECT_EQ(sim.pose().y, runner.observation().pose.y);
  EXPECT_NE(sim.evaluation_summary().find("done at step " + std::to_string(steps)),
            std::string::npos)
      << sim.evaluation_summary();
}

TEST(Simulation, TheSnapshotShowsTheChoiceThePolicyMade) {
  Simulation sim(test::paper_scene(), geometric(Mode::Train, 1));
  Snapshot before;
  sim.fill(before);
  // Before the first step: what the network makes of the start, nothing chosen.
  EXPECT_EQ(before.decision.choice.output, -1);
  ASSERT_EQ(before.decision.choice.values.size(), static_cast<std::size_t>(sim::kMotions + 1));
  ASSERT_EQ(before.decision.choice.probabilities.size(), static_cast<std::size_t>(sim::kMotions));

  const experiment::StepRecord r = sim.step();
  Snapshot after;
  sim.fill(after);
  const agents::Choice& c = after.decision.choice;
  EXPECT_EQ(c.output, r.choice.output);
  EXPECT_EQ(c.action, r.choice.action);
  EXPECT_EQ(c.values, r.choice.values);
  EXPECT_EQ(c.probabilities, r.choice.probabilities);
  EXPECT_EQ(after.decision.step, 1);
  ASSERT_GE(c.output, 0);
  EXPECT_EQ(c.q, c.values[static_cast<std::size_t>(c.output)]);
  EXPECT_NEAR(std::accumulate(c.probabilities.begin(), c.probabilities.end(), 0.0), 1.0, 1e-12);
  ASSERT_TRUE(after.last);
  EXPECT_EQ(after.last->step, 1);
}

TEST(Simulation, TheTabularModeShowsTheTablesThreeActions) {
  Simulation sim(test::paper_scene(), geometric(Mode::Tabular, 2));
  const experiment::StepRecord r = sim.step();
  Snapshot s;
  sim.fill(s);
  EXPECT_TRUE(s.decision.tabular);
  EXPECT_EQ(s.decision.choice.values.size(), 3U);
  EXPECT_EQ(s.decision.choice.probabilities.size(), 3U);
  EXPECT_TRUE(r.choice.action == sim::Action::L90 || r.choice.action == sim::Action::Forward ||
              r.choice.action == sim::Action::R90);
}

TEST(Simulation, FrontierAndTeleopComputeNoValues) {
  Simulation sim(test::paper_scene(), geometric(Mode::Frontier, 1));
  sim.step();
  Snapshot s;
  sim.fill(s);
  EXPECT_TRUE(s.decision.choice.values.empty()) << "the planner has no Q-values to show";
  EXPECT_FALSE(s.frontier_cells.empty());
  sim.set_mode(Mode::Teleop);
  sim.set_teleop(sim::Action::L30);
  EXPECT_EQ(sim.step().choice.action, sim::Action::L30);
}

TEST(Simulation, TrainingStartsANewEpisodeWhenExplorationCompletes) {
  // The test is about the reset, not about learning: the first seed whose training completes an
  // episode within 1500 steps shows it.
  std::unique_ptr<Simulation> trained;
  long completed_at = -1;
  for (std::uint64_t seed = 1; seed <= 4 && completed_at < 0; ++seed) {
    trained = std::make_unique<Simulation>(test::paper_scene(), geometric(Mode::Train, seed));
    for (long i = 1; i <= 1500 && completed_at < 0; ++i)
      if (trained->step().exploration_complete) completed_at = i;
  }
  ASSERT_GT(completed_at, 0)
      << "no episode completed exploration in 1500 steps of seeds 1-4: the test shows nothing";
  Simulation& sim = *trained;
  EXPECT_EQ(sim.episode(), 2);
  Snapshot s;
  sim.fill(s);
  EXPECT_LT(s.coverage, 0.5) << "the new episode starts with a fresh map";
  EXPECT_FALSE(s.last) << "the new episode has taken no step yet";
  EXPECT_EQ(s.trail.size(), 1U);
}

TEST(Simulation, ASavedCheckpointLoadsBackIntoAnotherRun) {
  const std::string path = (std::filesystem::path(testing::TempDir()) / "gui_run.ckpt").string();
  Simulation a(test::paper_scene(), geometric(Mode::Train, 4));
  for (int i = 0; i < 12; ++i) a.step();
  EXPECT_NE(a.save(path).find("12 training steps"), std::string::npos);
  Simulation b(test::paper_scene(), geometric(Mode::Train, 9));
  EXPECT_NE(b.load(path).find("loaded the rl learner"), std::string::npos);
  Snapshot sa, sb;
  a.fill(sa);
  b.fill(sb);
  EXPECT_EQ(sb.training_steps, 12);
  EXPECT_EQ(sa.tau_next, sb.tau_next) << "the schedule goes on where the checkpoint left it";
  EXPECT_THROW(b.load(path + ".missing"), InputError);
}

TEST(Simulation, SearchModeShowsTheSearchersCandidateGoals) {
  Simulation sim(test::paper_scene(), geometric(Mode::Search, 3));
  for (int i = 0; i < 30; ++i) sim.step();
  Snapshot s;
  sim.fill(s);
  ASSERT_FALSE(s.candidates.empty()) << "a pair world's map has frontier clusters to go to";
  int chosen = 0;
  const Eigen::Vector2d lo = s.map_geometry.origin;
  const Eigen::Vector2d hi =
      lo + s.map_geometry.resolution * Eigen::Vector2d(s.map_geometry.width, s.map_geometry.height);
  for (const GoalCandidate& c : s.candidates) {
    chosen += c.chosen ? 1 : 0;
    EXPECT_TRUE(std::isfinite(c.value));
    EXPECT_GT(c.position.x(), lo.x());
    EXPECT_GT(c.position.y(), lo.y());
    EXPECT_LT(c.position.x(), hi.x());
    EXPECT_LT(c.position.y(), hi.y());
  }
  EXPECT_EQ(chosen, 1) << "one goal is the one driven to";
  EXPECT_TRUE(s.goal.has_value());
  EXPECT_EQ(s.training_steps, 30) << "the searcher learns as it goes";

  // The other modes show no candidates.
  sim.set_mode(Mode::Train);
  sim.fill(s);
  EXPECT_TRUE(s.candidates.empty());
}

TEST(Simulation, InASearchWorldTheSearcherCanBeSwitchedToFromAnotherMode) {
  // The runner is built once for every mode: it keeps the searched area the searcher needs even
  // when the run starts in a mode that does not search.
  app::SceneOptions o = app::default_scene_options();
  o.world_path = app::asset_dir() + "/worlds/generated/search_medium_example.yaml";
  const app::Scene scene = app::load_scene(o);
  Simulation sim(scene, geometric(Mode::Train, 2));
  for (int i = 0; i < 5; ++i) sim.step();
  sim.set_mode(Mode::Search);
  for (int i = 0; i < 20; ++i) EXPECT_NO_THROW(sim.step());
  Snapshot s;
  sim.fill(s);
  EXPECT_FALSE(s.candidates.empty());
}

TEST(Simulation, ASearcherCheckpointLoadsBackIntoAnotherRun) {
  const std::string path =
      (std::filesystem::path(testing::TempDir()) / "gui_searcher.ckpt").string();
  Simulation a(test::paper_scene(), geometric(Mode::Search, 4));
  for (int i = 0; i < 12; ++i) a.step();
  const std::string saved = a.save(path);
  EXPECT_NE(saved.find("saved the searcher learner"), std::string::npos) << saved;
  EXPECT_NE(saved.find("12 training steps"), std::string::npos) << saved;
  Simulation b(test::paper_scene(), geometric(Mode::Train, 9));
  const std::string loaded = b.load(path);
  EXPECT_NE(loaded.find("loaded the searcher learner"), std::string::npos) << loaded;
  Snapshot sb;
  b.fill(sb);
  EXPECT_EQ(sb.training_steps, 12);
}

TEST(Simulation, AnUnknownSensorBackendIsRefusedAndTheRunGoesOn) {
  Simulation sim(test::paper_scene(), geometric(Mode::Train, 1));
  sim.step();
  EXPECT_THROW(sim.set_sensors("sonar"), InputError);
  EXPECT_EQ(sim.sensors(), "geometric");
  EXPECT_EQ(sim.step().step, 2);
}

}  // namespace
}  // namespace sar::gui

namespace sar::gui {
namespace {

TEST(Simulation, RenderedSensorsRenderOnTheWorkersOwnHeadlessContext) {
  SimulationSettings s;
  s.sensors = "rendered";
  s.seed = 1;
  Simulation sim(test::paper_scene(), s);
  const experiment::StepRecord r = sim.step();
  EXPECT_GE(r.frames, 1);
  Snapshot snap;
  sim.fill(snap);
  ASSERT_TRUE(snap.has_frame);
  EXPECT_EQ(snap.frame.width, test::paper_scene().config.kinect.width);
  EXPECT_EQ(snap.frame.height, test::paper_scene().config.kinect.height);
  EXPECT_EQ(snap.frame.rgb.size(),
            static_cast<std::size_t>(snap.frame.width * snap.frame.height * 3));
  sim.set_sensors("geometric");  // the rendered context goes, the run goes on
  EXPECT_EQ(sim.step().step, 2);
}

}  // namespace
}  // namespace sar::gui
