// A whole training step (choose, act in Simbody, sense, map, encode, reward, learn) per backend,
// as `sar train` runs it; the per-stage split of the same loop is `sar bench`'s. The geometric
// step also runs on the 10 x 10 m paper room and the 40 x 40 m warehouse (16 times the cells) in
// one run, so that the two compare on the same machine: a step's cost should not grow with the
// map (docs/performance.md).
#include <memory>

#include <benchmark/benchmark.h>

#include "engine/agents/rl_policy.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/training_run.h"
#include "engine/learning/q_learner.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/sensors/rendered_sensors.h"
#include "engine/world/world_loader.h"
#include "tests/bench/bench_scene.h"

namespace sar::bench {
namespace {

/// Runs training steps of the RL agent (seed 1, tau fixed at tau_max) with the given sensors in
/// world (the paper room by default).
void run_steps(benchmark::State& state, sensors::Sensors& sensors,
               const world::World* world = nullptr) {
  test::GlScene& g = test::gl_scene();
  const world::World& w = world != nullptr ? *world : g.world;
  learning::QLearner q(g.config.learning, 1);
  agents::RlPolicy policy(q, w, g.config.learning, std::nullopt, true);
  experiment::EpisodeRunner runner(w, g.config, sensors, policy, 1);
  runner.reset_episode();
  long step = 0, frames = 0;
  for (auto _ : state) {
    frames += experiment::training_step(runner, ++step, g.config.learning.tau_max).frames;
  }
  state.counters["frames_per_step"] =
      benchmark::Counter(static_cast<double>(frames) / static_cast<double>(step));
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(step), benchmark::Counter::kIsRate);
}

void BM_StepGeometric(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  sensors::GeometricSensors sensors(g.world, g.camera, g.config, 1);
  run_steps(state, sensors);
}
BENCHMARK(BM_StepGeometric)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

/// The geometric step in the world named by the benchmark's argument: 0 = the paper room
/// (10 x 10 m, 208 x 208 cells), 1 = warehouse_40 (40 x 40 m, 800 x 800 cells).
void BM_StepGeometricByWorld(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  const world::World w = world::load_world(
      test::asset_path(state.range(0) == 0 ? "worlds/paper_room.yaml" : "worlds/warehouse_40.yaml"),
      g.config.robot.radius);
  state.SetLabel(w.name);
  sensors::GeometricSensors sensors(w, g.camera, g.config, 1);
  run_steps(state, sensors, &w);
}
BENCHMARK(BM_StepGeometricByWorld)
    ->ArgName("world")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_StepRendered(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  sensors::RenderedSensors sensors(*g.kinect, g.world, g.camera, g.config, 1);
  run_steps(state, sensors);
}
BENCHMARK(BM_StepRendered)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
}  // namespace sar::bench
