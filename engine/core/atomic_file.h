#pragma once
/// AtomicFile: writes a file under a temporary name and renames it into place on commit().

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/unfinished_outputs.h"

namespace sar {

/// What becomes of a file that is never committed.
enum class IfUnfinished {
  discard,  ///< removed: a file written in one go, worth nothing half-written (a PNG)
  keep,     ///< kept as "<path>.partial" and noted (the rows of a per-step log)
};

/// A half-written file never replaces a good one: until commit() the data lives in
/// "<path>.tmp.<pid>" next to the target. Destroying an uncommitted AtomicFile removes that
/// temporary, or with IfUnfinished::keep renames it to partial_path(path) and notes it
/// (note_unfinished); a signal that ends the process does the same (TempFileSlot).
class AtomicFile {
 public:
  /// Opens the temporary file for binary writing; throws RuntimeFailure when it cannot.
  explicit AtomicFile(std::string path, IfUnfinished unfinished = IfUnfinished::discard);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The open stream to write into.
  std::FILE* stream() { return file_; }
  /// Flushes, syncs and renames over the target; throws RuntimeFailure on any I/O error.
  void commit();
  /// Closes the file and renames it to partial_path(path), leaving the target as it was; notes
  /// and returns that name ("" when the rename failed and the temporary was removed instead).
  std::string keep_partial();

 private:
  std::string path_;
  std::string temp_;
  std::FILE* file_ = nullptr;
  IfUnfinished unfinished_;
  std::optional<TempFileSlot> slot_;
};

/// Writes bytes to path atomically.
void write_file_atomic(const std::string& path, const std::string& bytes);

}  // namespace sar

namespace sar {

/// Files a run writes into a directory (frames). They replace same-named files there only when
/// the run succeeds: until commit() they are written into "<dir>.partial/", and commit() moves
/// them into dir. A run that ends early leaves dir as it was and its files in "<dir>.partial/"
/// (noted, note_unfinished).
class StagedDirectory {
 public:
  /// Creates dir and its staging directory; throws RuntimeFailure when it cannot.
  explicit StagedDirectory(const std::string& dir);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  /// Where to write the file `name` (no '/') now: in the staging directory.
  std::string path(const std::string& name);
  /// Moves every file into dir and removes the staging directory; throws RuntimeFailure on an
  /// I/O error.
  void commit();
  /// The staging directory, "<dir>.partial".
  const std::string& staging() const { return staging_; }

 private:
  std::string dir_;
  std::string staging_;
  std::vector<std::string> names_;
  bool committed_ = false;
  std::optional<TempFileSlot> slot_;
};

}  // namespace sar
