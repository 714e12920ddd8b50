#include "engine/learning/crc32.h"

#include <zlib.h>

namespace sar::learning {

std::uint32_t crc32(std::string_view bytes) {
  const auto* data = reinterpret_cast<const Bytef*>(bytes.data());
  return static_cast<std::uint32_t>(crc32_z(::crc32(0L, Z_NULL, 0), data, bytes.size()));
}

}  // namespace sar::learning
