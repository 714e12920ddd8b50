// Cost-map ray tracing of one 640-beam scan, and the coverage count and exploration tracker that
// follow every step, on the paper room and (argument 1) the 40 x 40 m warehouse: what a step
// costs here should not depend on the map's size.
#include <benchmark/benchmark.h>

#include "engine/mapping/costmap.h"
#include "engine/mapping/exploration_tracker.h"
#include "engine/mapping/ground_truth.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/world/world_loader.h"
#include "tests/bench/bench_scene.h"

namespace sar::bench {
namespace {

void BM_CostmapUpdate(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  sensors::GeometricSensors sensors(g.world, g.camera, g.config, 1);
  const std::vector<Pose2> poses = sample_poses();
  std::vector<sensors::SensorFrame> frames(poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) sensors.capture(poses[k], frames[k]);
  mapping::Costmap map(g.world, g.config.mapping);
  std::size_t i = 0;
  for (auto _ : state) {
    const sensors::SensorFrame& f = frames[i++ % frames.size()];
    const Eigen::Isometry3d cam = g.camera.world_from_optical(f.pose);
    map.update(cam.translation().head<2>(), f.pose.yaw, f.scan);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_CostmapUpdate)->Unit(benchmark::kMicrosecond);

/// The world of argument 0 (paper room) or 1 (warehouse_40).
world::World bench_world(const benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  return world::load_world(
      test::asset_path(state.range(0) == 0 ? "worlds/paper_room.yaml" : "worlds/warehouse_40.yaml"),
      g.config.robot.radius);
}

/// One frame's update, then the coverage and the exploration tracker at the frame's pose, as a
/// step does after its frames; a walk along a line of poses from the world's start.
void BM_MapCoverageTracker(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  const world::World w = bench_world(state);
  state.SetLabel(w.name);
  sensors::GeometricSensors sensors(w, g.camera, g.config, 1);
  mapping::Costmap map(w, g.config.mapping);
  const mapping::GroundTruth truth(w, map);
  mapping::ExplorationTracker tracker(g.config.mapping);
  std::vector<sensors::SensorFrame> frames(24);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Pose2 p{w.start.x + 0.1 * static_cast<double>(k), w.start.y, w.start.yaw + 0.26 * k};
    sensors.capture(p, frames[k]);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const sensors::SensorFrame& f = frames[i++ % frames.size()];
    if (i % frames.size() == 0) {
      map.reset();
      tracker.reset();
    }
    const Eigen::Isometry3d cam = g.camera.world_from_optical(f.pose);
    map.update(cam.translation().head<2>(), f.pose.yaw, f.scan);
    benchmark::DoNotOptimize(truth.coverage(map));
    benchmark::DoNotOptimize(tracker.update(map, w.bounds, f.pose.position()));
  }
}
BENCHMARK(BM_MapCoverageTracker)->ArgName("world")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

/// The full recount that coverage() keeps up incrementally (what it cost per step before).
void BM_CoverageFullCount(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  const world::World w = bench_world(state);
  state.SetLabel(w.name);
  mapping::Costmap map(w, g.config.mapping);
  const mapping::GroundTruth truth(w, map);
  for (auto _ : state) benchmark::DoNotOptimize(truth.count_known_free_cells(map));
}
BENCHMARK(BM_CoverageFullCount)->ArgName("world")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sar::bench
