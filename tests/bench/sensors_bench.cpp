// The per-frame work of the sensors: render + readback (whole, and only what sensing reads),
// depth -> scan, sector means, AprilTag detection on a rendered frame, a rendered frame through
// the submit/collect pipeline, and the geometric backend's whole frame.
#include <benchmark/benchmark.h>

#include "engine/sensors/camera_effects.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/sensors/laser_scan.h"
#include "engine/sensors/rendered_sensors.h"
#include "engine/sensors/tag_detector.h"
#include "tests/bench/bench_scene.h"

namespace sar::bench {
namespace {

/// The whole frame: RGB, grey and all of depth (what displays and PNGs get).
void BM_RenderAndReadback(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  const std::vector<Pose2> poses = sample_poses();
  sensors::RgbdFrame frame;
  std::size_t i = 0;
  for (auto _ : state) {
    g.kinect->capture(poses[i++ % poses.size()], frame);
    benchmark::DoNotOptimize(frame.depth.data());
  }
}
BENCHMARK(BM_RenderAndReadback)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// What the rendered sensors read back without tag regions: the grey image and the scan band.
void BM_RenderAndSensingReadback(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  const sensors::ScanGeometry band(g.camera, g.config.scan);
  const std::vector<Pose2> poses = sample_poses();
  sensors::FrameParts parts;  // the scan band and the whole grey image
  parts.first_row = band.first_row();
  parts.rows = band.rows();
  sensors::RgbdFrame frame;
  std::size_t i = 0;
  for (auto _ : state) {
    g.kinect->capture_parts(poses[i++ % poses.size()], frame, parts);
    benchmark::DoNotOptimize(frame.grey.data());
  }
}
BENCHMARK(BM_RenderAndSensingReadback)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// A whole rendered frame (render, read-back, scan, detection) with two frames in flight, as a
/// step takes them: llvmpipe draws the next frame while the detector reads this one.
void BM_RenderedFramePipelined(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  sensors::RenderedSensors sensors(*g.kinect, g.world, g.camera, g.config, 1);
  const std::vector<Pose2> poses = sample_poses();
  sensors::SensorFrame frame;
  std::size_t i = 0;
  sensors.submit(poses[i++ % poses.size()]);
  for (auto _ : state) {
    sensors.submit(poses[i++ % poses.size()]);
    sensors.collect(frame);
    benchmark::DoNotOptimize(frame.tags.data());
  }
  sensors.collect(frame);
}
BENCHMARK(BM_RenderedFramePipelined)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_DepthToScan(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  sensors::RgbdFrame frame;
  g.kinect->capture(sample_poses()[1], frame);
  const sensors::ScanGeometry geometry(g.camera, g.config.scan);
  sensors::LaserScan scan;
  for (auto _ : state) {
    geometry.from_depth(frame, scan);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
}
BENCHMARK(BM_DepthToScan)->Unit(benchmark::kMicrosecond);

void BM_SectorMeans(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  sensors::RgbdFrame frame;
  g.kinect->capture(sample_poses()[1], frame);
  const sensors::ScanGeometry geometry(g.camera, g.config.scan);
  sensors::LaserScan scan;
  geometry.from_depth(frame, scan);
  std::vector<double> sectors;
  for (auto _ : state) {
    sensors::sector_means(scan, g.config.scan.sectors, sectors);
    benchmark::DoNotOptimize(sectors.data());
  }
}
BENCHMARK(BM_SectorMeans)->Unit(benchmark::kMicrosecond);

/// The timed loop of the detection benchmarks: detects on each frame in turn, in the whole
/// frame, or (`poses` given) only where a tag can be for the pose each frame was drawn at.
void detect_each(benchmark::State& state, const std::vector<sensors::RgbdFrame>& frames,
                 const std::vector<Pose2>* poses = nullptr) {
  test::GlScene& g = test::gl_scene();
  sensors::TagDetector detector(g.config.detector);
  std::vector<sensors::TagDetection> tags;
  std::size_t i = 0, found = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % frames.size();
    if (poses)
      detector.detect(frames[k], g.camera, g.world, (*poses)[k], tags);
    else
      detector.detect(frames[k], g.camera, g.world, tags);
    found += tags.size();
  }
  state.counters["tags_per_frame"] =
      benchmark::Counter(static_cast<double>(found) / static_cast<double>(i));
}

/// Detection on each sample viewpoint's rendered frame in turn (two tags in most of them).
void BM_TagDetection(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  std::vector<sensors::RgbdFrame> frames;
  for (const Pose2& p : sample_poses()) {
    frames.emplace_back();
    g.kinect->capture(p, frames.back());
  }
  detect_each(state, frames);
}
BENCHMARK(BM_TagDetection)->Unit(benchmark::kMillisecond);

/// BM_TagDetection's frames searched only where a tag can be (detector.regions, the default).
void BM_TagDetectionInRegions(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  std::vector<sensors::RgbdFrame> frames;
  const std::vector<Pose2> poses = sample_poses();
  for (const Pose2& p : poses) {
    frames.emplace_back();
    g.kinect->capture(p, frames.back());
  }
  detect_each(state, frames, &poses);
}
BENCHMARK(BM_TagDetectionInRegions)->Unit(benchmark::kMillisecond);

/// The camera effects of a level (kinect.rgb) on a rendered frame: arg 0 clean-but-noisy
/// (noise and exposure only, the base at rest), 1 the same turning at 1 rad/s (motion blur too).
/// Level medium's settings; the frame is copied in each iteration, the copy is timed too.
void BM_CameraEffects(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  sensors::RgbdFrame source;
  g.kinect->capture(sample_poses().front(), source);
  KinectRgbConfig c;
  c.level = "medium";
  sensors::CameraEffects effects(sensors::resolve_rgb_effects(c), g.camera, 1);
  const sensors::Motion motion = state.range(0) == 0 ? sensors::Motion{} : sensors::Motion{0, 1};
  sensors::RgbdFrame frame;
  for (auto _ : state) {
    frame = source;
    effects.apply(frame, motion);
    benchmark::DoNotOptimize(frame.grey.data());
  }
}
BENCHMARK(BM_CameraEffects)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// Detection on noisy frames (level medium at rest), against BM_TagDetection's clean ones.
void BM_TagDetectionNoisy(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  KinectRgbConfig c;
  c.level = "medium";
  sensors::CameraEffects effects(sensors::resolve_rgb_effects(c), g.camera, 1);
  std::vector<sensors::RgbdFrame> frames;
  g.kinect->set_shaded(true);
  for (const Pose2& p : sample_poses()) {
    frames.emplace_back();
    g.kinect->capture(p, frames.back());
    effects.apply(frames.back(), {});
  }
  g.kinect->set_shaded(false);
  detect_each(state, frames);
}
BENCHMARK(BM_TagDetectionNoisy)->Unit(benchmark::kMillisecond);

void BM_GeometricFrame(benchmark::State& state) {
  test::GlScene& g = test::gl_scene();
  sensors::GeometricSensors sensors(g.world, g.camera, g.config, 1);
  const std::vector<Pose2> poses = sample_poses();
  sensors::SensorFrame frame;
  std::size_t i = 0;
  for (auto _ : state) {
    sensors.capture(poses[i++ % poses.size()], frame);
    benchmark::DoNotOptimize(frame.scan.ranges.data());
  }
}
BENCHMARK(BM_GeometricFrame)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sar::bench
