#pragma once
/// config_hash: a fingerprint of every field of a Config, stored in checkpoints.

#include <cstdint>
#include <string>

#include "engine/config/config.h"

namespace sar {

/// Every field as "section.key=value" lines (doubles exact, %.17g), in a fixed order.
std::string canonical_text(const Config& config);
/// 64-bit FNV-1a of canonical_text(config).
std::uint64_t config_hash(const Config& config);

}  // namespace sar
