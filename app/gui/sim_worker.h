#pragma once
/// SimWorker: the thread that owns the simulation. It applies the UI's commands between steps,
/// runs steps at the requested pace and publishes Snapshots; the UI thread never waits on it.

#include <atomic>
#include <chrono>
#include <deque>
#include <memory>
#include <string>
#include <thread>

#include "app/common/scene.h"
#include "app/gui/command_queue.h"
#include "app/gui/simulation.h"
#include "app/gui/snapshot_buffer.h"

namespace sar::gui {

/// What the worker did over its life, for the exit summary.
struct WorkerTotals {
  long steps = 0;
  double busy_seconds = 0.0;  ///< wall time spent stepping and publishing snapshots
  double sim_seconds = 0.0;   ///< simulated time of those steps
};

/// Runs a Simulation on its own thread.
class SimWorker {
 public:
  /// Starts the thread; the simulation is built there. `play` starts it running; `verbose`
  /// prints one "gui: <command> -> <state>" line on stderr per command applied.
  SimWorker(const app::Scene& scene, const SimulationSettings& settings, bool play, bool verbose,
            CommandQueue& queue, SnapshotBuffer& out);
  /// Asks the thread to quit and joins it.
  ~SimWorker();
  SimWorker(const SimWorker&) = delete;
  SimWorker& operator=(const SimWorker&) = delete;

  /// Quits and joins (idempotent).
  void stop();
  /// Totals so far (complete once stopped).
  WorkerTotals totals() const;

 private:
  void run();
  bool apply(const Command& c);  // false: quit
  bool busy() const;
  void step_once();
  void publish();
  void log(const std::string& what);
  std::string state_text() const;

  const app::Scene& scene_;
  SimulationSettings settings_;
  CommandQueue& queue_;
  SnapshotBuffer& out_;
  std::unique_ptr<Simulation> sim_;
  Snapshot back_;

  bool running_;
  bool verbose_;
  int steps_per_frame_ = 1;
  long single_steps_ = 0;
  long run_remaining_ = 0;
  std::deque<sim::Action> teleop_;
  long credit_ = 0;
  long applied_ = 0;
  std::string message_;       // what the command being applied has to say
  std::string notice_;        // the last such message, shown in the controls
  std::exception_ptr error_;  // the error behind notice_, when it is one
  std::string pending_log_;   // printed once the step(s) a command asked for are done
  std::uint64_t version_ = 0;
  bool dirty_ = true;

  // Rates: a window of at least half a second while busy.
  std::chrono::steady_clock::time_point window_start_, last_publish_;
  long window_steps_ = 0;
  double window_sim_ = 0.0;
  double steps_per_second_ = 0.0, realtime_factor_ = 0.0;

  mutable std::mutex totals_mutex_;
  WorkerTotals totals_;

  std::thread thread_;
};

}  // namespace sar::gui
