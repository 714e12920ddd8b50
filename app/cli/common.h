#pragma once
/// The options every subcommand that simulates or renders shares (--world, --config, --sensors,
/// --seed, poses), over the scene and sensors of app/common.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/common/render_session.h"
#include "app/common/scene.h"
#include "app/common/sensor_stack.h"
#include "engine/core/pose2.h"
#include "engine/core/yaml_reader.h"

namespace sar::cli {

using app::check_distinct_outputs;
using app::ensure_writable_dir;
using app::ensure_writable_file;
using app::load_scene;
using app::RenderSession;
using app::same_file;
using app::Scene;
using app::SceneOptions;
using app::SensorStack;
using app::SimOptions;

/// Adds --world and --config to a subcommand, defaulting to the paper's room and config.
void add_scene_options(CLI::App& app, SceneOptions& options);
/// Adds --sensors rendered|geometric and --seed to a subcommand.
void add_sim_options(CLI::App& app, SimOptions& options);

/// The comma-separated items of a list option ("" has none).
std::vector<std::string> split_list(const std::string& text);
/// A comma-separated list of numbers, each inside `range`; throws sar::InputError
/// "<flag>: '<item>' is not a <what> <range>" for one that is not (e.g. "--misses: '1.5' is not
/// a rate in (0, 1]").
std::vector<double> parse_number_list(const std::string& text, const std::string& flag, Range range,
                                      const std::string& what = "number");

/// Parses "X,Y,YAW" (metres, metres, radians); throws sar::Error naming the flag.
Pose2 parse_pose(const std::string& text, const std::string& flag);
/// Checks that a robot at pose stands inside the world, clear of every obstacle.
void check_pose_free(const Scene& scene, const Pose2& pose, const std::string& flag);

}  // namespace sar::cli
