#pragma once
/// CRC-32 (IEEE 802.3, the zlib/PNG polynomial) for checkpoint files, computed by zlib.

#include <cstdint>
#include <string_view>

namespace sar::learning {

/// CRC-32 of bytes: reflected polynomial 0xEDB88320, initial and final XOR 0xFFFFFFFF
/// (crc32("123456789") == 0xCBF43926).
std::uint32_t crc32(std::string_view bytes);

}  // namespace sar::learning
