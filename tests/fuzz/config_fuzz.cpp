/// libFuzzer target: the config loader on arbitrary bytes (scripts/check_sanitizers.sh).
///
/// parse_config must return a Config or throw sar::Error; any other exception, a crash, a
/// sanitizer report or a hang is a bug. Inputs that once failed live in tests/fuzz/regressions/
/// and are replayed by the unit tests.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/config/config_hash.h"
#include "engine/config/config_loader.h"
#include "engine/core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sar::Config config = sar::parse_config(text, "fuzz.yaml");
    // What a run does next with an accepted config.
    static_cast<void>(sar::config_hash(config));
  } catch (const sar::Error&) {
    // Bad input, reported the way the loader promises.
  }
  return 0;
}
