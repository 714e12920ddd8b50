#include "engine/core/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <unistd.h>

#include "engine/core/error.h"

namespace sar {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  temp_ = path_ + ".tmp." + std::to_string(::getpid());
  file_ = std::fopen(temp_.c_str(), "wb");
  if (file_ == nullptr) throw RuntimeFailure("cannot write " + path_ + ": " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::remove(temp_.c_str());
  }
}

void AtomicFile::commit() {
  const bool ok = std::fflush(file_) == 0 && ::fsync(::fileno(file_)) == 0;
  const int err = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) {
    std::remove(temp_.c_str());
    throw RuntimeFailure("cannot write " + path_ + ": " + std::strerror(err));
  }
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) {
    std::remove(temp_.c_str());
    throw RuntimeFailure("cannot write " + path_ + ": " + ec.message());
  }
}

void write_file_atomic(const std::string& path, const std::string& bytes) {
  AtomicFile f(path);
  if (std::fwrite(bytes.data(), 1, bytes.size(), f.stream()) != bytes.size())
    throw RuntimeFailure("cannot write " + path + ": " + std::strerror(errno));
  f.commit();
}

}  // namespace sar
