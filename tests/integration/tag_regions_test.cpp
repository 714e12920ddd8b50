// Detecting tags only where a tag can be (detector.regions, tag_regions.h) finds what searching
// the whole frame finds. Along real trajectories — the random walk and the frontier agent in
// four worlds (one generated), geometric episodes whose every Kinect frame is then rendered — the
// ids found in the regions must equal the whole frame's on >= 99.5 % of frames, with the same
// corners, on clean frames and (every fourth) on frames of camera level high turning at 1 rad/s
// (noise and 19 px of motion blur). The frames include tags cut by the image edge and tags behind
// an occluder (counted, and required). The detection time of both is printed, from the same frames.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/experiment/agent_factory.h"
#include "engine/experiment/episode_runner.h"
#include "engine/sensors/camera_effects.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/sensors/tag_detector.h"
#include "engine/sensors/tag_regions.h"
#include "engine/sensors/tag_visibility.h"
#include "tests/support/gl_scene.h"

namespace sar::test {
namespace {

/// The worlds: three drawn by hand and one generated (where a whole rendered episode once
/// parted from the whole frame's; docs/results/tag_regions_check).
std::vector<std::pair<std::string, GlWorld*>> worlds() {
  return {{"paper_room", &gl_world("paper_room")},
          {"two_rooms", &gl_world("two_rooms")},
          {"office", &gl_world("office")},
          {"small_2007", &gl_generated_world("small", 2007)}};
}

/// The pose of every Kinect frame of an episode of `arm` with geometric sensors.
std::vector<Pose2> poses_of(const world::World& w, const std::string& arm, std::uint64_t seed,
                            long steps) {
  GlScene& g = gl_scene();
  sensors::GeometricSensors sensors(w, g.camera, g.config, seed);
  experiment::Agent agent = experiment::make_agent(arm, w, g.config, seed, false);
  std::vector<Pose2> poses;
  experiment::EpisodeRunner runner(w, g.config, sensors, *agent.policy, seed);
  runner.observe_frames([&poses](const sensors::SensorFrame& f) { poses.push_back(f.pose); });
  runner.reset_episode();
  for (long i = 1; i <= steps && !agent.policy->done(); ++i)
    runner.step(i, g.config.learning.tau_min);
  return poses;
}

std::vector<int> ids_of(const std::vector<sensors::TagDetection>& tags) {
  std::vector<int> ids;
  for (const sensors::TagDetection& t : tags) ids.push_back(t.id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

/// The largest distance between the corners of the same id in both lists.
double corner_difference(const std::vector<sensors::TagDetection>& a,
                         const std::vector<sensors::TagDetection>& b) {
  double worst = 0.0;
  for (const sensors::TagDetection& x : a)
    for (const sensors::TagDetection& y : b)
      if (x.id == y.id)
        for (std::size_t i = 0; i < 4; ++i)
          worst = std::max(worst, (x.corners_px[i] - y.corners_px[i]).norm());
  return worst;
}

TEST(TagRegionDetection, EqualsTheWholeFrameAlongRealTrajectories) {
  GlScene& g = gl_scene();
  KinectRgbConfig high;
  high.level = "high";
  const sensors::RgbEffects effects = sensors::resolve_rgb_effects(high);
  for (const bool blurred : {false, true}) {
    sensors::TagDetector detector(g.config.detector);
    sensors::CameraEffects camera_effects(effects, g.camera, 7);
    const sensors::Motion turning{0.0, 1.0};
    int frames = 0, same = 0, with_tags = 0, same_corners = 0, cut_by_edge = 0, occluded = 0,
        searched_none = 0;
    std::vector<double> differences;
    double worst_corner = 0.0, full_s = 0.0, regions_s = 0.0;
    sensors::RgbdFrame frame;
    std::vector<sensors::TagDetection> full, in_regions;
    sensors::TagRegions regions;
    for (const auto& [world_name, world] : worlds()) {
      GlWorld& w = *world;
      std::vector<Pose2> poses;
      for (const auto& [arm, seed, steps] : {std::tuple{"random", 3, 40L}, {"frontier", 1, 80L}}) {
        const std::vector<Pose2> p =
            poses_of(w.world, arm, static_cast<std::uint64_t>(seed), steps);
        poses.insert(poses.end(), p.begin(), p.end());
      }
      // The blurred frames cost 50 ms each in camera effects: every fourth pose.
      for (std::size_t k = 0; k < poses.size(); k += blurred ? 4 : 1) {
        const Pose2& pose = poses[k];
        w.kinect->set_shaded(blurred);
        w.kinect->capture(pose, frame);
        if (blurred) camera_effects.apply(frame, turning);
        auto t0 = std::chrono::steady_clock::now();
        detector.detect(frame, g.camera, w.world, full);
        auto t1 = std::chrono::steady_clock::now();
        detector.detect(frame, g.camera, w.world, pose, in_regions);
        auto t2 = std::chrono::steady_clock::now();
        full_s += std::chrono::duration<double>(t1 - t0).count();
        regions_s += std::chrono::duration<double>(t2 - t1).count();
        ++frames;
        const bool equal = ids_of(full) == ids_of(in_regions);
        same += equal;
        with_tags += !full.empty();
        if (equal) {
          const double d = corner_difference(full, in_regions);
          worst_corner = std::max(worst_corner, d);
          same_corners += !full.empty() && d == 0.0;
          if (!full.empty()) differences.push_back(d);
        }
        sensors::tag_regions(g.camera, pose, w.world, {}, regions);
        searched_none += !regions.full_frame && regions.regions.empty();
        for (const world::Tag& tag : w.world.tags) {
          const sensors::TagViewDetail d = sensors::inspect_tag(w.world, g.camera, pose, tag);
          cut_by_edge += d.frame_margin_px < 0.0 && std::isfinite(d.frame_margin_px);
          occluded +=
              d.occluded_fraction > 0.0 || std::string(d.reason) == "occluded at the centre";
        }
        if (!equal)
          std::printf("  %s %s (%.3f, %.3f, %.3f): whole frame %zu tags, regions %zu\n",
                      blurred ? "high, turning" : "clean", world_name.c_str(), pose.x, pose.y,
                      pose.yaw, full.size(), in_regions.size());
      }
      w.kinect->set_shaded(false);
    }
    const double percent = 100.0 * same / frames;
    std::sort(differences.begin(), differences.end());
    const auto quantile = [&differences](double q) {
      return differences.empty()
                 ? 0.0
                 : differences[static_cast<std::size_t>(q * (differences.size() - 1))];
    };
    std::printf("  corner differences: median %.2g px, 95th percentile %.2g px\n", quantile(0.5),
                quantile(0.95));
    std::printf(
        "%s: %d frames (%d with tags, %d searched nowhere; tag views cut by the edge %d, "
        "occluded %d): same ids on %.2f %%, corners within %.3f px (bit-equal on %d of the frames "
        "with tags); detection %.2f ms a frame "
        "in the whole frame, %.2f ms in the regions (%.1fx)\n",
        blurred ? "level high, turning at 1 rad/s" : "clean", frames, with_tags, searched_none,
        cut_by_edge, occluded, percent, worst_corner, same_corners, 1e3 * full_s / frames,
        1e3 * regions_s / frames, full_s / regions_s);
    ASSERT_GE(frames, blurred ? 150 : 600);
    EXPECT_GE(with_tags, blurred ? 20 : 200);
    EXPECT_GE(cut_by_edge, blurred ? 10 : 40) << "too few tags cut by the image edge to mean much";
    EXPECT_GE(occluded, blurred ? 10 : 40) << "too few occluded tags to mean much";
    EXPECT_GE(percent, 99.5);
    EXPECT_LE(worst_corner, 0.5) << "a tag found in a region sits elsewhere than in the frame";
  }
}

}  // namespace
}  // namespace sar::test
