#pragma once
/// The scheduler of `sar experiment run` (docs/architecture.md §10): runs a list of tasks, each
/// a child process of sar itself, longest first, on up to `local_slots` at once on this machine
/// and — under MPI — on every other rank, one at a time each. Rank 0 hands the tasks out as
/// slots free up and hears every outcome; the other ranks only run what they are sent
/// (serve_sweep). A task that fails is an outcome with its error, not the end of the sweep; a
/// rank that falls silent for `rank_timeout_s` while running a task is taken for dead, and its
/// task goes to another rank.

#include <functional>
#include <string>
#include <vector>

namespace sar::cli {

/// One task: a child `sar` with these arguments, which prints "progress DONE TOTAL" lines and
/// then one "result <JSON>" line on stdout, its messages on stderr.
struct SweepTask {
  std::string id;                 ///< unique; names the task in messages between ranks
  std::string label;              ///< for messages ("rl-1000 paper_room clean seed 3")
  long cost = 0;                  ///< progress units it reports in all; longest first
  std::vector<std::string> args;  ///< after the executable's name
};

/// How a task ended.
struct SweepOutcome {
  bool ok = false;
  std::string result;    ///< the JSON of its "result" line (ok)
  std::string error;     ///< why it failed: the last line of its stderr, or how it died
  std::string log;       ///< its stderr (at most the last 1 MiB)
  double wall_s = 0.0;   ///< from handing it out to hearing its outcome, on rank 0's clock
  double child_s = 0.0;  ///< the child process's life, on its rank's clock
  int rank = 0;          ///< the rank that ran it
};

struct SweepOptions {
  int local_slots = 1;          ///< tasks rank 0 runs at once itself
  double rank_timeout_s = 120;  ///< a busy rank silent this long is taken for dead
  std::string title = "experiment run";
};

/// Rank 0 (or the only process): runs every task and calls done(task, outcome) as each ends, in
/// the order they end, with one progress line across all ranks (stderr). `ranks` is the MPI
/// world's size (1: no MPI). A dead rank's task goes to another rank or a local slot, so every
/// task ends with an outcome.
void run_sweep(std::vector<SweepTask> tasks, int ranks, const SweepOptions& options,
               const std::function<void(const SweepTask&, const SweepOutcome&)>& done);
/// Rank 0, once it is done with the other ranks (after run_sweep, or instead of it when it
/// failed before): tells every rank 1..ranks-1 not taken for dead to stop.
void stop_sweep_ranks(int ranks) noexcept;
/// The other ranks: run the tasks rank 0 sends, one at a time, until it says stop.
void serve_sweep();

}  // namespace sar::cli
