#pragma once
/// The shipped paper room (assets/worlds/paper_room.yaml), loaded once per test process; engine
/// only (no GL), for the unit tests that need a real world.

#include <string>

#include "engine/world/world.h"
#include "engine/world/world_loader.h"

namespace sar::test {

inline const world::World& paper_room() {
  static const world::World w =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml");
  return w;
}

}  // namespace sar::test
