#pragma once
/// StepCsv: the per-step log of a training or evaluation run, one row per StepRecord.
///
/// Rows go to "<path>.tmp.<pid>" as they come and the file is renamed to <path> by close(), when
/// the run has ended well. A run that ends early (an error, a signal) never reaches close(): its
/// rows are kept as "<path>.partial" and <path> is left as it was. Numbers are printed with
/// fixed formats, so the same run gives byte-identical files.

#include <optional>
#include <string>

#include "engine/core/atomic_file.h"
#include "engine/experiment/episode_runner.h"

namespace sar::experiment {

/// Writes the per-step CSV.
class StepCsv {
 public:
  /// Opens the temporary file and writes the header; throws RuntimeFailure when it cannot.
  explicit StepCsv(std::string path);
  ~StepCsv();
  StepCsv(const StepCsv&) = delete;
  StepCsv& operator=(const StepCsv&) = delete;

  /// Appends one row.
  void write(const StepRecord& r);
  /// Flushes, syncs and renames into place; throws RuntimeFailure on an I/O error.
  void close();
  /// Keeps the rows so far as "<path>.partial" (an interrupted run); returns that name.
  std::string keep_partial();

  /// The column names, comma-separated.
  static const char* header();

 private:
  std::optional<AtomicFile> file_;
};

}  // namespace sar::experiment
