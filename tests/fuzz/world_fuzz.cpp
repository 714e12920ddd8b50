/// libFuzzer target: the world loader on arbitrary bytes (scripts/check_sanitizers.sh).
///
/// parse_world must return a World or throw sar::Error; any other exception, a crash, a
/// sanitizer report or a hang is a bug, and so is an accepted world that breaks what the loader
/// promises (pairs naming existing tags, a start inside the bounds and clear of obstacles).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "engine/core/error.h"
#include "engine/world/world_loader.h"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sar::world::World world;
  try {
    world = sar::world::parse_world(text, "fuzz.yaml");
  } catch (const sar::Error&) {
    return 0;  // bad input, reported the way the loader promises
  }
  require(!world.obstacles.empty());
  for (const sar::world::TagPair& p : world.pairs)
    require(world.find_tag(p.feature_id) != nullptr && world.find_tag(p.target_id) != nullptr);
  for (const sar::world::Tag& t : world.tags)
    require(t.pair >= -1 && t.pair < static_cast<int>(world.pairs.size()));
  require(world.bounds.contains(world.start.position()));
  require(!world.blocked(world.start.position(), sar::world::kDefaultRobotRadius));
  return 0;
}
