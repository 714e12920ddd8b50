#pragma once
/// Options and loaders shared by every subcommand that simulates or renders.

#include <string>

#include <CLI/CLI.hpp>

#include "engine/config/config.h"
#include "engine/core/pose2.h"
#include "engine/world/world.h"

namespace sar::cli {

/// --world and --config, with the defaults of DESIGN.md §8.
struct SceneOptions {
  std::string world_path;
  std::string config_path;
};

/// Adds --world and --config to a subcommand.
void add_scene_options(CLI::App& app, SceneOptions& options);

/// The loaded scene a subcommand works on.
struct Scene {
  Config config;
  world::World world;
};

/// Loads config then world (the world's start check uses the config's robot radius).
Scene load_scene(const SceneOptions& options);

/// Parses "X,Y,YAW" (metres, metres, radians); throws sar::Error naming the flag.
Pose2 parse_pose(const std::string& text, const std::string& flag);
/// Checks that a robot at pose stands inside the world, clear of every obstacle.
void check_pose_free(const Scene& scene, const Pose2& pose, const std::string& flag);

/// The repository's assets directory: $SAR_ASSET_DIR, else the source tree's assets/.
std::string asset_dir();

/// Creates a directory (and its parents) when it is missing and checks that files can be created
/// in it; throws sar::InputError naming `flag` when it cannot. Subcommands call it for every output
/// before their first step, so that a long run cannot fail only at its end.
void ensure_writable_dir(const std::string& dir, const std::string& flag);
/// The same for the directory an output file goes to; also refuses a path that is a directory.
void ensure_writable_file(const std::string& path, const std::string& flag);

}  // namespace sar::cli
