#include "engine/core/atomic_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <unistd.h>

#include "engine/core/error.h"

namespace sar {

AtomicFile::AtomicFile(std::string path, IfUnfinished unfinished)
    : path_(std::move(path)), unfinished_(unfinished) {
  temp_ = path_ + ".tmp." + std::to_string(::getpid());
  // Registered before the file exists: a signal in between finds nothing to move.
  slot_.emplace(temp_, unfinished_ == IfUnfinished::keep ? partial_path(path_) : std::string());
  file_ = std::fopen(temp_.c_str(), "wb");
  if (file_ == nullptr) throw RuntimeFailure("cannot write " + path_ + ": " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (file_ == nullptr) return;
  if (unfinished_ == IfUnfinished::keep) {
    keep_partial();
    return;
  }
  std::fclose(file_);
  file_ = nullptr;
  std::remove(temp_.c_str());
}

void AtomicFile::commit() {
  const bool ok = std::fflush(file_) == 0 && ::fsync(::fileno(file_)) == 0;
  const int err = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) {
    std::remove(temp_.c_str());
    slot_.reset();
    throw RuntimeFailure("cannot write " + path_ + ": " + std::strerror(err));
  }
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  slot_.reset();
  if (ec) {
    std::remove(temp_.c_str());
    throw RuntimeFailure("cannot write " + path_ + ": " + ec.message());
  }
}

std::string AtomicFile::keep_partial() {
  if (file_ == nullptr) return "";
  std::fclose(file_);
  file_ = nullptr;
  const std::string kept = partial_path(path_);
  std::error_code ec;
  std::filesystem::rename(temp_, kept, ec);
  slot_.reset();
  if (ec) {
    std::remove(temp_.c_str());
    return "";
  }
  note_unfinished(path_, kept);
  return kept;
}

void write_file_atomic(const std::string& path, const std::string& bytes) {
  AtomicFile f(path);
  if (std::fwrite(bytes.data(), 1, bytes.size(), f.stream()) != bytes.size())
    throw RuntimeFailure("cannot write " + path + ": " + std::strerror(errno));
  f.commit();
}

}  // namespace sar

namespace sar {
namespace {

namespace fs = std::filesystem;

/// The directory's name without trailing separators, "." or ".." as its last part (for
/// "<dir>.partial" to be its sibling).
std::string plain_dir_name(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  if (p.empty() || p.filename() == "." || p.filename() == "..")
    p = fs::absolute(p).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.string();
}

}  // namespace

StagedDirectory::StagedDirectory(const std::string& dir) : dir_(plain_dir_name(dir)) {
  staging_ = partial_path(dir_);
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (!ec) fs::create_directories(staging_, ec);
  if (ec) throw RuntimeFailure("cannot write in " + dir + ": " + ec.message());
  slot_.emplace(staging_, staging_);  // a signal leaves it, and names it
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ec;
  if (names_.empty())
    fs::remove(staging_, ec);  // only when empty: nothing of an earlier run is touched
  else
    note_unfinished(dir_, staging_ + "/");
}

std::string StagedDirectory::path(const std::string& name) {
  if (std::find(names_.begin(), names_.end(), name) == names_.end()) names_.push_back(name);
  return staging_ + "/" + name;
}

void StagedDirectory::commit() {
  for (const std::string& name : names_) {
    std::error_code ec;
    fs::rename(staging_ + "/" + name, dir_ + "/" + name, ec);
    if (ec) throw RuntimeFailure("cannot write " + dir_ + "/" + name + ": " + ec.message());
  }
  committed_ = true;
  slot_.reset();
  std::error_code ec;
  fs::remove(staging_, ec);  // left when it holds files of an earlier run
}

}  // namespace sar
