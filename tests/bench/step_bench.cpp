// A whole training step (choose, act in Simbody, sense, map, encode, reward, learn) per backend,
// as `sar train` runs it; the per-stage split of the same loop is `sar bench`'s.
#include <memory>

#include <benchmark/benchmark.h>

#include "engine/agents/rl_policy.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/training_run.h"
#include "engine/learning/q_learner.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/sensors/rendered_sensors.h"
#include "tests/bench/bench_scene.h"

namespace sar::bench {
namespace {

/// Runs training steps of the RL agent (seed 1, tau fixed at tau_max) with the given sensors.
void run_steps(benchmark::State& state, sensors::Sensors& sensors) {
  test::GlScene& g = test::gl_scene();
  learning::QLearner q(g.config.learning, 1);
  agents::RlPolicy policy(q, g.world, g.config.learning, std::nullopt, true);
  experiment::EpisodeRunner runner(g.world, g.config, sensors, policy, 1);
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

void BM_StepRendered(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  sensors::RenderedSensors sensors(*g.kinect, g.world, g.camera, g.config, 1);
  run_steps(state, sensors);
}
BENCHMARK(BM_StepRendered)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
}  // namespace sar::bench
