#pragma once
/// config_hash: a fingerprint of every field of a Config that can change a result, stored in
/// checkpoints (engine/config/config_fields.h marks the fields it leaves out, and why).

#include <cstdint>
#include <string>

#include "engine/config/config.h"

namespace sar {

/// Every hashed field as "section.key=value" lines (doubles exact, %.17g), in table order.
std::string canonical_text(const Config& config);
/// 64-bit FNV-1a of canonical_text(config).
std::uint64_t config_hash(const Config& config);

}  // namespace sar
