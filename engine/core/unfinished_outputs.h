#pragma once
/// What a run that did not finish leaves of its outputs, and where: the rule that a failed or
/// interrupted run never replaces a user's file (docs/guarantees.md).
///
/// A writer whose run ends early moves what it wrote to "<target>.partial" and notes it here;
/// the CLI appends unfinished_outputs_note() to its error or interruption line. Files being
/// written are also held in fixed, allocation-free slots, so that a signal handler can settle
/// them (settle_temp_files_after_signal) when a signal ends the process before any destructor
/// runs.

#include <string>
#include <vector>

namespace sar {

/// The name what an unfinished run wrote for `target` is kept under: "<target>.partial".
std::string partial_path(const std::string& target);

/// Records that `target` was left as it was and that what the run wrote for it is in `kept_at`.
/// Thread-safe.
void note_unfinished(const std::string& target, const std::string& kept_at);
/// The places noted so far, in order ("" targets excluded), without duplicates.
std::vector<std::string> unfinished_outputs();
/// "" when nothing was noted, else "; nothing was replaced: what the run wrote is in A, B"
/// (the clause the CLI appends to an error line).
std::string unfinished_outputs_note();
/// Forgets the notes (tests; a process that runs several commands).
void clear_unfinished_outputs();

/// A file being written, registered for settle_temp_files_after_signal() while it lives: its
/// temporary name, and where its contents go if a signal ends the process ("" to remove it).
/// A path too long for a slot, or a 65th live file, is not registered (the temporary is then
/// what such a signal leaves, as before).
class TempFileSlot {
 public:
  TempFileSlot(const std::string& temp, const std::string& keep_at);
  ~TempFileSlot();
  TempFileSlot(const TempFileSlot&) = delete;
  TempFileSlot& operator=(const TempFileSlot&) = delete;
  /// Unregisters early (the file was committed, kept or removed).
  void release();

 private:
  int slot_ = -1;
};

/// Async-signal-safe: renames each registered temporary to its keep_at name (removing those
/// without one) and writes one line to stderr naming the kept files
/// ("interrupted (SIGINT); nothing was replaced: what the run wrote is in A"). For a handler
/// that then ends the process.
void settle_temp_files_after_signal(int sig);

}  // namespace sar
