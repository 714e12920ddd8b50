#pragma once
/// Progress: a progress bar with steps/s and ETA on a terminal, plain lines otherwise (stderr).

#include <chrono>
#include <string>

namespace sar::cli {

/// Reports progress of a run of `total` steps.
class Progress {
 public:
  Progress(std::string label, long total);
  /// Reports that `done` steps are done; `extra` is appended (coverage, episode, ...).
  void update(long done, const std::string& extra = "");
  /// Prints "warning: <message>" on a line of its own (a terminal bar is redrawn by the next
  /// update).
  void warn(const std::string& message);
  /// Ends the bar with a final line.
  void finish(const std::string& extra = "");
  /// Steps per second so far.
  double rate() const;

 private:
  void print(long done, const std::string& extra, bool final);

  std::string label_;
  long total_;
  long first_ = -1;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_print_;
  int last_decile_ = -1;
  long done_ = 0;
  long last_done_ = -1;     // what the last printed line showed
  std::string last_extra_;  // ...
};

}  // namespace sar::cli
