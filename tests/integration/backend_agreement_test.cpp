// The two sensor backends agree on what a robot on its way sees. At the pose of every Kinect
// frame of real episodes — the random walk (the untrained network at τ = 1), the RL agent after
// 400 steps of geometric training, and the frontier agent; two seeds each (frontier: one, it is
// deterministic without noise), in both worlds, the frontier agent in both modes — the rendered
// sensor (OpenGL Kinect, apriltag) and the geometric one (tag_visibility.h's model) must report
// the same pairs in view on >= 98 % of the poses and the same tag ids on >= 95 %. And the frontier
// agent finds the same pairs in either mode.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "engine/experiment/agent_factory.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/training_run.h"
#include "engine/learning/boltzmann.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/sensors/rendered_sensors.h"
#include "engine/sensors/tag_visibility.h"
#include "tests/support/gl_scene.h"

namespace sar::test {
namespace {

constexpr long kEpisodeSteps = 60;    ///< steps of a random-walk or RL episode
constexpr long kFrontierSteps = 150;  ///< at most, for the frontier agent
constexpr long kTrainingSteps = 400;  ///< geometric training before the RL agent's episode
const char* const kWorlds[] = {"paper_room", "two_rooms"};

/// One Kinect frame of an episode: where it was taken and what the backend that ran saw.
struct Frame {
  Pose2 pose;
  std::vector<int> tags;   ///< ids, ascending
  std::vector<int> pairs;  ///< ascending
};

/// The frames of one episode.
struct Episode {
  std::vector<Frame> frames;

  /// Every pair in view in some frame.
  std::set<int> pairs_seen() const {
    std::set<int> seen;
    for (const Frame& f : frames) seen.insert(f.pairs.begin(), f.pairs.end());
    return seen;
  }
};

Frame frame_of(const sensors::SensorFrame& f) {
  Frame out{f.pose, {}, f.pairs};
  for (const sensors::TagDetection& t : f.tags) out.tags.push_back(t.id);
  return out;
}

/// The pose of every Kinect frame of one episode of `arm`, from the world's start, and what the
/// sensors saw. "rl" is first trained for kTrainingSteps steps in geometric mode, then runs
/// with learning off at τ_min, as `sar eval` runs it; the random walk acts at τ = 1 whatever
/// it is given; frontier stops when it has no frontier left.
Episode run_episode(const world::World& w, const std::string& arm, std::uint64_t seed,
                    sensors::Sensors& sensors, long steps) {
  GlScene& g = gl_scene();
  const Config& config = g.config;
  experiment::Agent agent = experiment::make_agent(arm, w, config, seed, arm == "rl");
  if (arm == "rl") {
    sensors::GeometricSensors training_sensors(w, g.camera, config, seed);
    experiment::EpisodeRunner trainer(w, config, training_sensors, *agent.policy, seed);
    experiment::TrainingRun training(
        trainer,
        learning::TauSchedule(config.learning.tau_max, config.learning.tau_min, kTrainingSteps));
    training.start();
    while (!training.finished()) training.step();
    agent.policy = experiment::make_policy(arm, agent.learners, w, config, false);
  }
  Episode e;
  experiment::EpisodeRunner runner(w, config, sensors, *agent.policy, seed);
  runner.observe_frames([&e](const sensors::SensorFrame& f) { e.frames.push_back(frame_of(f)); });
  runner.reset_episode();
  for (long i = 1; i <= steps && !agent.policy->done(); ++i)
    runner.step(i, config.learning.tau_min);
  return e;
}

/// The episode of (world, arm, seed, backend), run once per process.
const Episode& episode(const std::string& world_name, const std::string& arm, std::uint64_t seed,
                       const std::string& backend) {
  static std::map<std::tuple<std::string, std::string, std::uint64_t, std::string>, Episode> cache;
  const auto key = std::make_tuple(world_name, arm, seed, backend);
  const auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  GlScene& g = gl_scene();
  GlWorld& w = gl_world(world_name);
  std::unique_ptr<sensors::Sensors> s;
  if (backend == "rendered")
    s = std::make_unique<sensors::RenderedSensors>(*w.kinect, w.world, g.camera, g.config, seed);
  else
    s = std::make_unique<sensors::GeometricSensors>(w.world, g.camera, g.config, seed);
  const long steps = arm == "frontier" ? kFrontierSteps : kEpisodeSteps;
  return cache.emplace(key, run_episode(w.world, arm, seed, *s, steps)).first->second;
}

std::string text(const std::vector<int>& ids) {
  std::string s = "{";
  for (std::size_t i = 0; i < ids.size(); ++i) s += (i ? ", " : "") + std::to_string(ids[i]);
  return s + "}";
}

std::string text(const std::set<int>& ids) {
  return text(std::vector<int>(ids.begin(), ids.end()));
}

struct Tally {
  int poses = 0;
  int same_tags = 0;
  int same_pairs = 0;
  int with_pairs = 0;  ///< poses where either backend has a pair in view
  int with_tags = 0;   ///< poses where either backend sees a tag

  void add(const Tally& t) {
    poses += t.poses;
    same_tags += t.same_tags;
    same_pairs += t.same_pairs;
    with_pairs += t.with_pairs;
    with_tags += t.with_tags;
  }
  double tags_percent() const { return 100.0 * same_tags / poses; }
  double pairs_percent() const { return 100.0 * same_pairs / poses; }
};

TEST(BackendAgreement, SameTagsAndPairsAtThePosesOfRealEpisodes) {
  GlScene& g = gl_scene();
  struct Run {
    const char* arm;
    std::uint64_t seed;
    const char* backend;  ///< the backend the episode ran with; the other is compared with it
  };
  const Run runs[] = {{"random", 1, "geometric"},   {"random", 2, "geometric"},
                      {"rl", 1, "geometric"},       {"rl", 2, "geometric"},
                      {"frontier", 1, "geometric"}, {"frontier", 1, "rendered"}};
  Tally total;
  int reported = 0;
  std::map<std::string, int> differences;  ///< tags one backend saw, by TagViewDetail::reason
  for (const char* world_name : kWorlds) {
    GlWorld& w = gl_world(world_name);
    sensors::RenderedSensors rendered(*w.kinect, w.world, g.camera, g.config, 1);
    sensors::GeometricSensors geometric(w.world, g.camera, g.config, 1);
    for (const Run& run : runs) {
      const Episode& e = episode(world_name, run.arm, run.seed, run.backend);
      const bool ran_rendered = std::string(run.backend) == "rendered";
      sensors::Sensors& other = ran_rendered ? static_cast<sensors::Sensors&>(geometric)
                                             : static_cast<sensors::Sensors&>(rendered);
      Tally t;
      sensors::SensorFrame f;
      for (const Frame& frame : e.frames) {
        other.capture(frame.pose, f);
        const Frame o = frame_of(f);
        const Frame& r = ran_rendered ? frame : o;
        const Frame& gm = ran_rendered ? o : frame;
        ++t.poses;
        t.same_tags += r.tags == gm.tags;
        t.same_pairs += r.pairs == gm.pairs;
        t.with_pairs += !r.pairs.empty() || !gm.pairs.empty();
        t.with_tags += !r.tags.empty() || !gm.tags.empty();
        if (r.tags == gm.tags) continue;
        const bool report = reported++ < 12;
        if (report)
          std::printf("  %s (%.3f, %.3f, %.3f): rendered %s, geometric %s;", world_name,
                      frame.pose.x, frame.pose.y, frame.pose.yaw, text(r.tags).c_str(),
                      text(gm.tags).c_str());
        for (const world::Tag& tag : w.world.tags) {
          const bool in_r = std::binary_search(r.tags.begin(), r.tags.end(), tag.id);
          const bool in_g = std::binary_search(gm.tags.begin(), gm.tags.end(), tag.id);
          if (in_r == in_g) continue;
          const sensors::TagViewDetail d =
              sensors::inspect_tag(w.world, g.camera, frame.pose, tag, geometric.visibility());
          ++differences[std::string(in_r ? "rendered only, " : "geometric only, ") + d.reason];
          if (report)
            std::printf(" tag %d %s (%s; %.2f m, %.1f deg, %.1f px, margin %.1f px)", tag.id,
                        sensors::tag_view_name(d.view), d.reason, d.distance,
                        d.facing_angle * 180.0 / std::numbers::pi, d.min_side_px,
                        d.frame_margin_px);
        }
        if (report) std::printf("\n");
      }
      std::printf(
          "%-10s %-8s seed %llu, ran %-9s: %4d poses (%3d with tags, %3d with pairs), "
          "same tags %5.1f %%, same pairs %5.1f %%; pairs seen %s\n",
          world_name, run.arm, static_cast<unsigned long long>(run.seed), run.backend, t.poses,
          t.with_tags, t.with_pairs, t.tags_percent(), t.pairs_percent(),
          text(e.pairs_seen()).c_str());
      total.add(t);
    }
  }
  std::printf(
      "%d poses (%d with tags, %d with pairs): same pairs in view on %.1f %%, same tag ids "
      "on %.1f %%\n",
      total.poses, total.with_tags, total.with_pairs, total.pairs_percent(), total.tags_percent());
  for (const auto& [why, count] : differences) std::printf("  %3d tags %s\n", count, why.c_str());
  ASSERT_GE(total.poses, 500);
  EXPECT_GE(total.with_pairs, 100) << "too few poses see a pair for the comparison to mean much";
  EXPECT_GE(total.pairs_percent(), 98.0);
  EXPECT_GE(total.tags_percent(), 95.0);
}

TEST(BackendAgreement, TheFrontierAgentFindsTheSamePairsInBothModes) {
  for (const char* world_name : kWorlds) {
    const std::set<int> geometric = episode(world_name, "frontier", 1, "geometric").pairs_seen();
    const std::set<int> rendered = episode(world_name, "frontier", 1, "rendered").pairs_seen();
    const world::World& w = gl_world(world_name).world;
    int valid = 0;
    for (int p : geometric) valid += w.pairs[static_cast<std::size_t>(p)].valid ? 1 : 0;
    std::printf(
        "%s: the frontier agent sees pairs %s in geometric mode (%d of %d valid), %s "
        "with rendered sensors\n",
        world_name, text(geometric).c_str(), valid, w.valid_pair_count(), text(rendered).c_str());
    EXPECT_EQ(geometric, rendered) << world_name;
  }
}

}  // namespace
}  // namespace sar::test
