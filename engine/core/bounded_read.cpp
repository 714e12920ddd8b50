#include "engine/core/bounded_read.h"

#include <algorithm>

namespace sar {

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
