// Simbody: one discrete action, closed loop, with no sensor attached.
#include <benchmark/benchmark.h>

#include "engine/config/config_loader.h"
#include "engine/sim/robot.h"
#include "engine/world/world_loader.h"

namespace sar::bench {
namespace {

struct SimScene {
  Config config = load_config(std::string(SAR_SOURCE_DIR) + "/assets/config/paper.yaml");
  world::World world = world::load_world(
      std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml", config.robot.radius);
};

const SimScene& sim_scene() {
  static const SimScene s;
  return s;
}

/// Executes `action` from a free pose in the open (reset every iteration, outside the timing).
void execute(benchmark::State& state, sim::Action action) {
  const SimScene& s = sim_scene();
  sim::Robot robot(s.world, s.config);
  const Pose2 start{-3.0, -3.0, 0.5};
  double sim_time = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    robot.reset(start);
    state.ResumeTiming();
    sim_time += robot.execute(action).sim_time;
  }
  state.counters["sim_s"] = benchmark::Counter(sim_time / static_cast<double>(state.iterations()));
}

void BM_RobotForward(benchmark::State& state) { execute(state, sim::Action::Forward); }
BENCHMARK(BM_RobotForward)->Unit(benchmark::kMillisecond);

void BM_RobotTurn(benchmark::State& state) { execute(state, sim::Action::L60); }
BENCHMARK(BM_RobotTurn)->Unit(benchmark::kMillisecond);

/// Forward into the north wall from 0.3 m: contact, bumper stop and settling.
void BM_RobotForwardIntoWall(benchmark::State& state) {
  const SimScene& s = sim_scene();
  sim::Robot robot(s.world, s.config);
  const Pose2 start{-3.0, 4.5, 1.5707963267948966};
  for (auto _ : state) {
    state.PauseTiming();
    robot.reset(start);
    state.ResumeTiming();
    benchmark::DoNotOptimize(robot.execute(sim::Action::Forward));
  }
}
BENCHMARK(BM_RobotForwardIntoWall)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sar::bench
