#pragma once
/// Signals that end a run: SIGINT, SIGTERM and SIGHUP never leave a temporary file behind or
/// replace a user's file (engine/core/unfinished_outputs.h).
///
/// Outside an InterruptGuard such a signal settles the files being written (each kept as
/// "<name>.partial" or removed), prints one line saying so and ends the process by the signal.
/// Inside one, the first SIGINT or SIGTERM only sets a flag, so that a long run can finish its
/// step, keep what it has and exit cleanly; a second one ends the process as outside.

namespace sar::cli {

/// Thrown by a subcommand to end the program quietly with this exit status (its messages are
/// already printed), e.g. 130 after a SIGINT that was handled.
struct ExitStatus {
  int status = 0;
};

/// Installs the process's handlers (cli::run does, before anything is written).
void install_signal_handlers();

/// While it lives, SIGINT and SIGTERM are requests to stop (requested()).
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// The signal that asked to stop (SIGINT or SIGTERM), or 0.
  static int requested();
  /// The conventional exit status for it: 128 + the signal number.
  static int exit_status() { return 128 + requested(); }
  /// "SIGINT" or "SIGTERM".
  static const char* name();
};

}  // namespace sar::cli
