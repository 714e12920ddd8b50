#pragma once
/// Measurements of `sar bench`: fixed-seed training steps of one sensor backend with the
/// per-stage breakdown of StageClock, and for the rendered backend the render + detection floor.

#include <array>
#include <cstdint>
#include <string>

#include "app/cli/common.h"
#include "engine/core/stage_clock.h"

namespace sar::cli {

/// What one backend's run measured.
struct BackendBench {
  std::string backend;               ///< "rendered" or "geometric"
  long steps = 0;                    ///< timed training steps
  long frames = 0;                   ///< Kinect frames taken during them
  double wall_s = 0.0;               ///< wall time of the timed steps
  double cpu_s = 0.0;                ///< CPU time of the whole process (every thread) meanwhile
  double sim_s = 0.0;                ///< robot (simulated) time they covered
  double floor_s = -1.0;             ///< rendered only: render + readback + detection of the same
                                     ///< frames, one after the other, nothing else in the loop
  double floor_cpu_s = -1.0;         ///< the process CPU time of that floor loop
  double overlapped_floor_s = -1.0;  ///< the same with llvmpipe drawing frame k + 1 during frame
                                     ///< k's detection, as the rendered sensors do
  std::array<double, static_cast<std::size_t>(Stage::Count)> stage_ms{};  ///< totals per stage
  std::string gl_renderer;  ///< GL_RENDERER of the context (rendered only)

  double steps_per_s() const { return wall_s > 0.0 ? static_cast<double>(steps) / wall_s : 0.0; }
  /// Steps per second the floor loop allows (negative when not measured).
  double floor_steps_per_s() const {
    return floor_s > 0.0 ? static_cast<double>(steps) / floor_s : -1.0;
  }
  double overlapped_floor_steps_per_s() const {
    return overlapped_floor_s > 0.0 ? static_cast<double>(steps) / overlapped_floor_s : -1.0;
  }
  double frames_per_step() const {
    return steps > 0 ? static_cast<double>(frames) / static_cast<double>(steps) : 0.0;
  }
  /// Process CPU milliseconds per step (all threads: llvmpipe's too), which load on a shared
  /// machine disturbs less than wall time.
  double cpu_ms_per_step() const {
    return steps > 0 ? 1e3 * cpu_s / static_cast<double>(steps) : 0.0;
  }
  /// Simulated seconds per wall second.
  double sim_speed() const { return wall_s > 0.0 ? sim_s / wall_s : 0.0; }
  /// Milliseconds per step charged to stage s.
  double ms_per_step(Stage s) const {
    return steps > 0 ? stage_ms[static_cast<std::size_t>(s)] / static_cast<double>(steps) : 0.0;
  }
};

/// Trains the RL agent for `steps` steps (seeded, tau decaying over them) with the named backend
/// and times it; the first observation of the episode is taken before the clock starts.
BackendBench bench_backend(const Scene& scene, const std::string& backend, long steps,
                           std::uint64_t seed);

}  // namespace sar::cli
