#pragma once
/// InterruptGuard: while it lives, SIGINT and SIGTERM only set a flag, so that a long run can
/// finish its current step, write what it has (a final checkpoint, the CSV) and exit cleanly.

namespace sar::cli {

/// Thrown by a subcommand to end the program quietly with this exit status (its messages are
/// already printed), e.g. 130 after a SIGINT that was handled.
struct ExitStatus {
  int status = 0;
};

/// Installs the handlers; the previous ones come back when it is destroyed.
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
};

}  // namespace sar::cli
