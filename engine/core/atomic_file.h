#pragma once
/// AtomicFile: writes a file under a temporary name and renames it into place on commit().

#include <cstdio>
#include <string>

namespace sar {

/// A half-written file never replaces a good one: until commit() the data lives in
/// "<path>.tmp.<pid>" next to the target; destroying an uncommitted AtomicFile removes it.
class AtomicFile {
 public:
  /// Opens the temporary file for binary writing; throws RuntimeFailure when it cannot.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The open stream to write into.
  std::FILE* stream() { return file_; }
  /// Flushes, syncs and renames over the target; throws RuntimeFailure on any I/O error.
  void commit();

 private:
  std::string path_;
  std::string temp_;
  std::FILE* file_ = nullptr;
};

/// Writes bytes to path atomically.
void write_file_atomic(const std::string& path, const std::string& bytes);

}  // namespace sar
