#include "app/cli/bench_run.h"

#include <array>
#include <chrono>
#include <ctime>
#include <memory>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "app/common/render_session.h"
#include "engine/experiment/agent_factory.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/training_run.h"
#include "engine/learning/boltzmann.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/sensors/laser_scan.h"
#include "engine/sensors/rendered_sensors.h"
#include "engine/sensors/tag_detector.h"
#include "render/gl.h"

namespace sar::cli {
namespace {

using WallClock = std::chrono::steady_clock;

double seconds_since(WallClock::time_point start) {
  return std::chrono::duration<double>(WallClock::now() - start).count();
}

/// CPU seconds of the whole process so far.
double process_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// The floor of the rendered backend: the same frames rendered and read back (what the rendered
/// sensors draw and read: the scan band of depth and the grey image where a tag can be; all of
/// it with noise on) and searched for tags, with nothing else in the loop (no physics, scan, map
/// or learning).
/// `overlapped`: as the rendered sensors take them, llvmpipe drawing frame k + 1 while the
/// detector reads frame k; otherwise one frame after the other. Wall and CPU seconds.
std::pair<double, double> floor_seconds(RenderSession& session, const Scene& scene,
                                        const std::vector<Pose2>& poses, bool overlapped) {
  sensors::TagDetector detector(scene.config.detector);
  const sensors::ScanGeometry band(session.camera(), scene.config.scan);
  sensors::RgbdSource& source = session.kinect_source();
  const bool whole = scene.config.kinect.noise;
  overlapped = overlapped && !whole;
  std::array<sensors::RgbdFrame, 2> frames;
  std::array<sensors::TagRegions, 2> regions;
  sensors::FrameParts parts;
  std::vector<sensors::TagDetection> tags;
  const bool in_regions = scene.config.detector.regions;
  // What the rendered sensors draw and read of frame i: the scan band, and the grey image where a
  // tag can be (all of it without regions).
  const auto plan = [&](std::size_t i) -> const sensors::FrameParts& {
    if (in_regions) detector.regions(session.camera(), poses[i], scene.world, regions[i % 2]);
    parts.first_row = band.first_row();
    parts.rows = band.rows();
    parts.whole_grey = !in_regions || regions[i % 2].full_frame;
    parts.grey = regions[i % 2].regions;
    return parts;
  };
  source.capture(poses.front(), frames[0]);  // sizes the buffers
  const WallClock::time_point start = WallClock::now();
  const double cpu_start = process_cpu_seconds();
  if (overlapped) source.begin(poses.front(), plan(0));
  for (std::size_t i = 0; i < poses.size(); ++i) {
    sensors::RgbdFrame& frame = frames[i % 2];
    if (whole) {
      if (in_regions) detector.regions(session.camera(), poses[i], scene.world, regions[i % 2]);
      source.capture(poses[i], frame);
    } else if (!overlapped) {
      source.capture_parts(poses[i], frame, plan(i));
    } else {
      source.finish_parts(frame);
      if (i + 1 < poses.size()) source.begin(poses[i + 1], plan(i + 1));
    }
    // As the rendered sensors detect: in the regions where a tag can be, unless the config says
    // the whole frame.
    if (in_regions)
      detector.detect(frame, session.camera(), scene.world, regions[i % 2], tags);
    else
      detector.detect(frame, session.camera(), scene.world, tags);
  }
  return {seconds_since(start), process_cpu_seconds() - cpu_start};
}

}  // namespace

BackendBench bench_backend(const Scene& scene, const std::string& backend, long steps,
                           std::uint64_t seed) {
  BackendBench b;
  b.backend = backend;
  std::optional<RenderSession> session;
  std::unique_ptr<sensors::Sensors> sensors;
  std::shared_ptr<const sensors::DetectionRates> rates;
  if (backend == "rendered") {
    session.emplace(scene);
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    b.gl_renderer = renderer != nullptr ? renderer : "?";
    sensors = std::make_unique<sensors::RenderedSensors>(session->kinect_source(), scene.world,
                                                         session->camera(), scene.config, seed);
  } else {
    rates = app::detection_rates_for(scene.config);
    sensors = std::make_unique<sensors::GeometricSensors>(
        scene.world, sensors::CameraModel::from_config(scene.config.kinect), scene.config, seed,
        rates.get());
  }
  experiment::Agent agent = experiment::make_agent("rl", scene.world, scene.config, seed, true);
  experiment::EpisodeRunner runner(scene.world, scene.config, *sensors, *agent.policy, seed);
  experiment::TrainingRun run(runner, learning::TauSchedule(scene.config.learning.tau_max,
                                                            scene.config.learning.tau_min, steps));
  run.start();  // the first frame also compiles llvmpipe's shaders: not timed

  std::vector<Pose2> poses;  // every frame's pose (of steps and of episode starts), for the floor
  poses.reserve(static_cast<std::size_t>(steps) * 8);
  runner.observe_frames([&poses](const sensors::SensorFrame& f) { poses.push_back(f.pose); });

  StageClock clock;
  clock.install();
  const WallClock::time_point start = WallClock::now();
  const double cpu_start = process_cpu_seconds();
  while (!run.finished()) b.sim_s += run.step().sim_seconds;
  b.frames = static_cast<long>(poses.size());
  b.wall_s = seconds_since(start);
  b.cpu_s = process_cpu_seconds() - cpu_start;
  clock.uninstall();
  b.steps = steps;
  for (std::size_t s = 0; s < b.stage_ms.size(); ++s)
    b.stage_ms[s] = clock.ms(static_cast<Stage>(s));

  if (session && !poses.empty()) {
    std::tie(b.floor_s, b.floor_cpu_s) = floor_seconds(*session, scene, poses, false);
    std::tie(b.overlapped_floor_s, std::ignore) = floor_seconds(*session, scene, poses, true);
  }
  return b;
}

}  // namespace sar::cli
