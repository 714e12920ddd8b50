#include "engine/core/bounded_read.h"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "engine/core/error.h"

namespace sar {
namespace {

/// What a file that is not a regular one is, for the message.
const char* file_type(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

/// Why stat or open failed, in words.
std::string reason(int err) {
  switch (err) {
    case ENOENT:
      return "no such file";
    case ENOTDIR:
      return "no such file (a part of its path is not a directory)";
    case ELOOP:
      return "a loop of symbolic links, not a file";
    case EACCES:
      return "permission denied";
    case ENAMETOOLONG:
      return "the path is too long";
    default:
      return std::string("cannot open for reading: ") + std::strerror(err);
  }
}

}  // namespace

InputFile open_input_file(const std::string& path, std::string_view kind) {
  const std::string what(kind);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw input_error(path, 0, reason(errno));
  if (S_ISDIR(st.st_mode)) throw input_error(path, 0, "is a directory, not a " + what + " file");
  if (!S_ISREG(st.st_mode))
    throw input_error(path, 0,
                      std::string("is not a regular file (") + file_type(st.st_mode) +
                          "): give a " + what + " file");
  // O_NONBLOCK: should the path become a FIFO after the check, the open does not wait.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw input_error(path, 0, reason(errno));
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw input_error(path, 0, "is not a regular file: give a " + what + " file");
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  std::FILE* file = ::fdopen(fd, "rb");
  if (file == nullptr) {
    ::close(fd);
    throw input_error(path, 0, reason(errno));
  }
  return {file, std::fclose};
}

bool read_up_to(std::FILE* file, std::size_t limit, std::string& out) {
  char buffer[1 << 16];
  while (out.size() < limit) {
    const std::size_t want = std::min(sizeof buffer, limit - out.size());
    const std::size_t got = std::fread(buffer, 1, want, file);
    out.append(buffer, got);
    if (got < want) break;
  }
  return std::ferror(file) == 0;
}

}  // namespace sar
