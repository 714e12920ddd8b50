// Soak: long training runs must not leak — resident memory levels off, and the open files and
// the GL objects stay flat (docs/guarantees.md). Both backends, through the same
// EpisodeRunner as `sar train`.
#include <dirent.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include "engine/agents/rl_policy.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/training_run.h"
#include "engine/learning/boltzmann.h"
#include "engine/learning/q_learner.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/sensors/rendered_sensors.h"
#include "tests/support/gl_scene.h"

namespace sar::test {
namespace {

/// Resident set size of this process, kB (VmRSS).
long rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

/// Open file descriptors of this process.
int open_files() {
  DIR* d = opendir("/proc/self/fd");
  if (d == nullptr) return -1;
  int n = 0;
  while (readdir(d) != nullptr) ++n;
  closedir(d);
  return n - 3;  // ".", ".." and the directory's own descriptor
}

/// Live GL object names among the first 4096 of each kind (names are handed out from 1 up).
int gl_objects() {
  int n = 0;
  for (GLuint name = 1; name <= 4096; ++name)
    n += (glIsTexture(name) ? 1 : 0) + (glIsBuffer(name) ? 1 : 0) +
         (glIsFramebuffer(name) ? 1 : 0) + (glIsRenderbuffer(name) ? 1 : 0) +
         (glIsVertexArray(name) ? 1 : 0) + (glIsProgram(name) ? 1 : 0) + (glIsShader(name) ? 1 : 0);
  return n;
}

struct Sample {
  long rss_kb;
  int files;
  int gl;
};

/// Trains for `steps` steps and samples the resources once `warm_up` steps are done and at the end.
std::pair<Sample, Sample> soak(sensors::Sensors& sensors, const Config& config, long warm_up,
                               long steps) {
  GlScene& g = gl_scene();
  learning::QLearner q(config.learning, 7);
  agents::RlPolicy policy(q, g.world, config.learning, std::nullopt, true);
  experiment::EpisodeRunner runner(g.world, config, sensors, policy, 7);
  experiment::TrainingRun run(
      runner, learning::TauSchedule(config.learning.tau_max, config.learning.tau_min, steps));
  run.start();
  Sample at_warm_up{};
  while (!run.finished()) {
    run.step();
    if (run.steps_done() == warm_up) at_warm_up = {rss_kb(), open_files(), gl_objects()};
  }
  const int episodes = run.completed_episodes();
  const Sample end{rss_kb(), open_files(), gl_objects()};
  std::cout << "[ soak ] " << sensors.name() << ": " << steps << " steps, " << episodes
            << " episodes; after " << warm_up << " steps RSS " << at_warm_up.rss_kb << " kB, "
            << at_warm_up.files << " files, " << at_warm_up.gl << " GL objects; at the end "
            << end.rss_kb << " kB, " << end.files << " files, " << end.gl << " GL objects\n";
  return {at_warm_up, end};
}

TEST(Soak, TwentyThousandGeometricStepsLevelOffInMemoryAndFiles) {
  GlScene& g = gl_scene();
  Config config = g.config;
  config.learning.replay_capacity = 1000;  // full after 1000 steps: what grows after that leaks
  sensors::GeometricSensors sensors(g.world, g.camera, config, 7);
  const auto [warm, end] = soak(sensors, config, 5000, 20000);
  EXPECT_LT(end.rss_kb - warm.rss_kb, 2048) << "resident memory grew over 15000 steps";
  EXPECT_EQ(end.files, warm.files);
}

TEST(Soak, TwoThousandRenderedStepsKeepMemoryFilesAndGlObjectsFlat) {
  GlScene& g = gl_scene();
  Config config = g.config;
  config.learning.replay_capacity = 200;
  sensors::RenderedSensors sensors(*g.kinect, g.world, g.camera, config, 7);
  const auto [warm, end] = soak(sensors, config, 500, 2000);
  EXPECT_LT(end.rss_kb - warm.rss_kb, 4096) << "resident memory grew over 1500 rendered steps";
  EXPECT_EQ(end.files, warm.files);
  EXPECT_EQ(end.gl, warm.gl) << "GL objects are created in the loop and not deleted";
  EXPECT_GT(end.gl, 0) << "the GL object count sees nothing: the check would pass for any leak";
}

}  // namespace
}  // namespace sar::test
