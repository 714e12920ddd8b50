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

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/world/world.h"

namespace sar::world {

/// Bumped whenever the same parameters and seed would give a different world.
inline constexpr int kGeneratorVersion = 1;

/// A search world's tags (docs/architecture.md §5, "Search worlds"): victim tags and feature tags
/// instead of pairs. Features of the predictive classes (kFeatureClasses) are placed first; each
/// victim then lies within `radius` of a predictive feature of its own with probability
/// `probability` (one victim per feature at most), otherwise anywhere its tag can be seen from,
/// farther than `radius` from every feature; the decoy classes' features are placed last, farther
/// than `radius` from every victim. Victim tags are small and low (seen only up close), feature
/// tags are the set's tag_size at tag_z. With keep_lone_features false, the predictive features no
/// victim was placed near are taken out again at the end (every other tag stays where it was):
/// a predictive feature then always has a victim within `radius`.
struct SearchParams {
  int victims = 0;                          ///< victim tags; 0: a pair world (the paper's)
  std::array<int, 4> features{0, 0, 0, 0};  ///< feature tags per class (kFeatureClasses order)
  double radius = 2.0;                      ///< m, "near": tag centre to tag centre on the floor
  double probability = 0.9;                 ///< of a victim lying near a predictive feature
  double victim_tag_size = 0.2;             ///< m, the printed square with its white ring
  double victim_tag_z = 0.15;               ///< m, its centre above the floor
  /// m: the farthest view point the generator accepts for a victim tag (its decode range with a
  /// margin: the calibrated detector's measured range is in docs/architecture.md §5).
  double victim_view_far = 1.3;
  /// Keep the predictive features no victim lies near (true), or take them out (false).
  bool keep_lone_features = true;
};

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
  SearchParams search;  ///< victims and features instead of pairs when search.victims > 0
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
