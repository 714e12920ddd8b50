#pragma once
/// Worker processes of an experiment: copies of `sar` itself (hidden `sar experiment worker ...`
/// subcommands), at most `parallel` at a time, each printing "progress DONE TOTAL" lines on
/// stdout, shown together as one progress display (docs/architecture.md §10).

#include <sys/types.h>

#include <string>
#include <vector>

namespace sar::cli {

/// One worker process.
struct WorkerJob {
  std::string label;              ///< what it runs, for messages ("rl-1000 seed 3")
  std::vector<std::string> args;  ///< its arguments after the executable's name
  std::string log;                ///< its stderr goes to this file
  long total = 0;                 ///< progress units it will report in all

  // While it runs.
  long done = 0;
  pid_t pid = -1;
  int pipe = -1;
  std::string buffer;
  bool finished = false;
};

/// The path of the running executable (/proc/self/exe).
std::string self_executable();

/// A copy of sar itself, started by spawn_self().
struct SpawnedSar {
  pid_t pid = -1;
  int out = -1;  ///< the read end of its stdout
};
/// Starts self_executable() with `args` (after the executable's name), its stdout a pipe, its
/// stderr written to the file `log`; throws sar::RuntimeFailure when it cannot start.
SpawnedSar spawn_self(const std::vector<std::string>& args, const std::string& log);
/// The last line of text that is not empty ("" for none).
std::string last_nonempty_line(const std::string& text);

/// Runs the jobs, longest first as listed, at most `parallel` at once, with one progress display
/// titled `title`. Once one fails no new one starts; when every started job has ended, throws
/// sar::RuntimeFailure naming the first failure and the last line of its log.
void run_workers(std::vector<WorkerJob>& jobs, int parallel, const std::string& title);

}  // namespace sar::cli
