#pragma once
/// World loader: reads and validates a world YAML file (format: assets/worlds/paper_room.yaml).
///
/// Every problem is a sar::Error "<file>:<line>: <item>: <message>", items named "wall 'north'",
/// "box 'centre_box'", "tag 7", "pair 3" (0-based index into World::pairs), "start", "bounds".
/// Beyond types and ranges it checks that each tag's printed square fits on its face, is not
/// buried in a neighbouring obstacle (its corners, 1 cm out of the face, lie in no other
/// obstacle), does not overlap another tag on the same face; that pairs name existing pair tags,
/// each at most once; and that the start pose is inside the bounds and clear of every obstacle
/// by the robot radius. Each tag's kind comes from its id (world.h, tag_kind); each victim tag
/// becomes a valid pair of one tag after the listed pairs, and a world with victim tags may list
/// no valid pair.

#include <string>

#include "engine/world/world.h"

namespace sar::world {

/// Kobuki base radius the start pose must keep clear of obstacles by (docs/architecture.md §5).
inline constexpr double kDefaultRobotRadius = 0.176;

/// Loads the world file at path; a missing, unreadable, empty or binary file throws sar::Error.
World load_world(const std::string& path, double robot_radius = kDefaultRobotRadius);
/// Parses world YAML text; source_name is used in messages and stored as World::source.
World parse_world(const std::string& yaml_text, const std::string& source_name,
                  double robot_radius = kDefaultRobotRadius);

}  // namespace sar::world
