#pragma once
/// Scene: the world and config a run works on, loaded from their files, and the checks of the
/// outputs a run will write — what the CLI subcommands and the GUI share.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/config/config.h"
#include "engine/sensors/detection_rates.h"
#include "engine/world/world.h"

namespace sar::app {

/// The files a scene is loaded from.
struct SceneOptions {
  std::string world_path;
  std::string config_path;
};

/// The loaded scene a run works on.
struct Scene {
  Config config;
  world::World world;
};

/// The rate table a config names: detection.rate_table, else the shipped
/// asset_dir()/calibration/detector_rates.csv.
std::string detection_rates_path(const Config& config);
/// The measured detection rates the geometric backend draws on under this config: null when
/// kinect.rgb's level is clean, else the table of detection_rates_path() (loaded once per path
/// and process); throws sar::InputError when it is missing, malformed or lacks the level.
std::shared_ptr<const sensors::DetectionRates> detection_rates_for(const Config& config);

/// The repository's assets directory: $SAR_ASSET_DIR, else the source tree's assets/.
std::string asset_dir();
/// A world set named small, medium or large (no '/' or '.') is its file in asset_dir()'s
/// worlds/sets/; anything else is a path to a set file.
std::string world_set_path(const std::string& set);
/// The paper's room and config in asset_dir(), the default scene.
SceneOptions default_scene_options();
/// Loads config then world (the world's start check uses the config's robot radius).
Scene load_scene(const SceneOptions& options);

/// Creates a directory (and its parents) when it is missing and checks that files can be created
/// in it; throws sar::InputError naming `flag` when it cannot. Runs call it for every output
/// before their first step, so that a long run cannot fail only at its end.
void ensure_writable_dir(const std::string& dir, const std::string& flag);
/// The same for the directory an output file goes to; also refuses a path that is a directory.
void ensure_writable_file(const std::string& path, const std::string& flag);

/// Whether two paths name one file (links and relative paths resolved; a missing file counts by
/// its path).
bool same_file(const std::string& a, const std::string& b);
/// A flag and the path it names.
using NamedPath = std::pair<std::string, std::string>;
/// Throws InputError unless the outputs of one command are distinct files, none of them another's
/// "<name>.partial", and none of them one of its inputs (links and relative paths resolved), so
/// that one output never overwrites another or an input. `allowed` lists (output flag, input
/// flag) pairs that may name one file (--save over --resume: a run continued in place). Empty
/// paths are skipped.
void check_distinct_outputs(const std::vector<NamedPath>& outputs,
                            const std::vector<NamedPath>& inputs = {},
                            const std::vector<NamedPath>& allowed = {});

}  // namespace sar::app
