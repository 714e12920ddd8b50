#include "app/cli/common.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "engine/core/error.h"

namespace sar::cli {

void add_scene_options(CLI::App& app, SceneOptions& options) {
  options = sar::app::default_scene_options();
  app.add_option("--world", options.world_path, "World YAML file")->capture_default_str();
  app.add_option("--config", options.config_path, "Config YAML file")->capture_default_str();
}

void add_sim_options(CLI::App& app, SimOptions& options) {
  app.add_option("--sensors", options.sensors, "Sensor backend")
      ->check(CLI::IsMember({"rendered", "geometric"}))
      ->capture_default_str();
  app.add_option("--seed", options.seed, "Random seed (Kinect noise, policies)")
      ->capture_default_str();
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

std::vector<double> parse_number_list(const std::string& text, const std::string& flag, Range range,
                                      const std::string& what) {
  std::vector<double> out;
  for (const std::string& item : split_list(text)) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size() || !std::isfinite(v) || !range.contains(v))
      throw InputError(flag + ": '" + item + "' is not a " + what + " " + range.describe());
    out.push_back(v);
  }
  return out;
}

Pose2 parse_pose(const std::string& text, const std::string& flag) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < part.size() && part[used] == ' ') ++used;
    if (part.empty() || used != part.size() || !std::isfinite(x))
      throw InputError(flag + ": '" + text + "' is not X,Y,YAW (three finite numbers: m, m, rad)");
    v.push_back(x);
  }
  if (v.size() != 3)
    throw InputError(flag + ": '" + text + "' is not X,Y,YAW (three finite numbers: m, m, rad)");
  return Pose2{v[0], v[1], wrap_angle(v[2])};
}

void check_pose_free(const Scene& scene, const Pose2& pose, const std::string& flag) {
  const Eigen::Vector2d p = pose.position();
  std::ostringstream where;
  where << flag << ": (" << pose.x << ", " << pose.y << ")";
  if (!scene.world.bounds.contains(p))
    throw InputError(where.str() + " is outside the world " + scene.world.name);
  if (scene.world.blocked(p, scene.config.robot.radius))
    throw InputError(where.str() + " puts the robot inside an obstacle of " + scene.world.name);
}

}  // namespace sar::cli
