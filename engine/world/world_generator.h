#pragma once
/// World generator: deterministic, seeded floor plans of rooms joined by doors, with boxes and
/// tag pairs, written as world YAML that the loader accepts (docs/architecture.md §5).
///
/// The plan is a recursive binary space partition of the inner rectangle into rooms; every
/// partition wall has one door, so the rooms form a tree. Boxes stand inside rooms, clear of the
/// walls and of each other. Each tag pair sits side by side on one wall or box face, fits on it,
/// is not buried in a neighbour, overlaps no other tag and can be seen from reachable free space
/// within 3 m. A candidate whose robot-inflated free space is not one component containing the
/// start is dropped and the next sub-seed tried. Same parameters and seed give the same bytes.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/world/world.h"

namespace sar::world {

/// Bumped whenever the same parameters and seed would give a different world.
inline constexpr int kGeneratorVersion = 1;

/// What the generator makes; every length in metres.
struct GeneratorParams {
  std::string name = "generated";  ///< the world's name (the seed is appended: "<name>_<seed>")
  std::string source;              ///< the set file it was read from ("" when built in code)
  double width = 10.0;             ///< inner extent along x (between the outer walls' faces)
  double height = 10.0;            ///< inner extent along y
  int rooms_min = 1;               ///< rooms, drawn uniformly in [rooms_min, rooms_max]
  int rooms_max = 3;
  double min_room_size = 3.0;  ///< no room is narrower than this, either way
  int boxes_min = 0;           ///< boxes per room, drawn uniformly in [boxes_min, boxes_max]
  int boxes_max = 1;
  double box_size_min = 0.8;  ///< each side of a box, drawn in [box_size_min, box_size_max]
  double box_size_max = 1.6;
  double box_clearance = 0.8;  ///< free gap around every box (to walls, doors and other boxes)
  int pairs = 10;              ///< tag pairs (at most 10: the agent's tag input has 10 slots)
  int valid_pairs = 5;         ///< of which exactly this many are valid
  double door_min = 1.0;       ///< door widths, drawn in [door_min, door_max]; door_min >= 1
  double door_max = 1.6;
  double wall_thickness = 0.2;
  double wall_height = 1.0;
  double tag_size = 0.5;
  double tag_z = 0.35;
};

/// A set of generated worlds: parameters and the seeds to train and to test on.
struct WorldSet {
  std::string name;
  GeneratorParams params;
  std::vector<std::uint64_t> train_seeds;
  std::vector<std::uint64_t> test_seeds;
};

/// One generated world: its YAML and what the plan is made of.
struct GeneratedWorld {
  std::string yaml;  ///< the world file, with a header comment saying how to regenerate it
  int rooms = 0;     ///< rooms of the plan
  int doors = 0;     ///< doorways (rooms - 1: the rooms form a tree)
  int boxes = 0;     ///< boxes placed
  int attempts = 0;  ///< sub-seeds tried (1 when the first candidate passed)
};

/// Most sub-seeds tried before generation gives up with a sar::InputError.
inline constexpr int kGeneratorMaxAttempts = 64;
/// Robot radius the generator keeps every free cell reachable for (the Kobuki's).
inline constexpr double kGeneratorRobotRadius = 0.176;

/// Checks that params describe worlds the generator can make; throws sar::InputError, with
/// `where` ("<file>:<line>" or a flag) in front of the message.
void validate_generator_params(const GeneratorParams& params, const std::string& where);

/// Generates the world of params and seed; throws sar::InputError when invalid params or
/// kGeneratorMaxAttempts failed candidates.
GeneratedWorld generate(const GeneratorParams& params, std::uint64_t seed);
/// generate(params, seed).yaml.
std::string generate_world_yaml(const GeneratorParams& params, std::uint64_t seed);
/// parse_world of generate_world_yaml(params, seed).
World generate_world(const GeneratorParams& params, std::uint64_t seed);

/// Reads a set file (assets/worlds/sets/small.yaml): the generator's parameters, strict keys,
/// errors "<file>:<line>: ...". train_seeds and test_seeds may be absent (empty).
WorldSet load_world_set(const std::string& path);
/// load_world_set(path).params.
GeneratorParams load_generator_params(const std::string& path);

}  // namespace sar::world
