// Cost-map ray tracing of one 640-beam scan, and the coverage count that follows every step.
#include <benchmark/benchmark.h>

#include "engine/mapping/costmap.h"
#include "engine/mapping/ground_truth.h"
#include "engine/sensors/geometric_sensors.h"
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

void BM_Coverage(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  mapping::Costmap map(g.world, g.config.mapping);
  const mapping::GroundTruth truth(g.world, map);
  for (auto _ : state) benchmark::DoNotOptimize(truth.coverage(map));
}
BENCHMARK(BM_Coverage)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sar::bench
