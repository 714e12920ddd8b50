#include "engine/config/config_hash.h"

#include <cstdio>
#include <variant>

#include "engine/config/config_fields.h"
#include "engine/core/fnv1a.h"

namespace sar {
namespace {

// The text checkpoints were hashed from before the field table existed, byte for byte: every
// number as a double with %.17g (integers, and booleans as 1 or 0, too), a list as "26,".
std::string value_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string value_text(int v) { return value_text(static_cast<double>(v)); }
std::string value_text(bool v) { return value_text(v ? 1.0 : 0.0); }
std::string value_text(const std::string& v) { return v; }
std::string value_text(const std::vector<int>& v) {
  std::string out;
  for (int x : v) out += std::to_string(x) + ",";
  return out;
}

}  // namespace

std::string canonical_text(const Config& c) {
  static const Config kDefaults;
  std::string out;
  for_each_config_section([&](const auto& table) {
    const auto& section = c.*table.member;
    const auto& defaults = kDefaults.*table.member;
    for (const auto& field : table.fields) {
      if (!field.hashed()) continue;
      if (!field.hashed_at_default &&
          std::visit([&](auto member) { return section.*member == defaults.*member; },
                     field.member))
        continue;
      out.append(table.name).append(".").append(field.key).append("=");
      std::visit([&](auto member) { out += value_text(section.*member); }, field.member);
      out += '\n';
    }
  });
  return out;
}

std::uint64_t config_hash(const Config& config) { return fnv1a64(canonical_text(config)); }

}  // namespace sar
