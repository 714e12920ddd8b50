#include "app/cli/common.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "engine/config/config_loader.h"
#include "engine/core/error.h"
#include "engine/world/world_loader.h"

namespace sar::cli {

std::string asset_dir() {
  if (const char* d = std::getenv("SAR_ASSET_DIR"); d != nullptr && *d != '\0') return d;
  return std::string(SAR_SOURCE_DIR) + "/assets";
}

void add_scene_options(CLI::App& app, SceneOptions& options) {
  options.world_path = asset_dir() + "/worlds/paper_room.yaml";
  options.config_path = asset_dir() + "/config/paper.yaml";
  app.add_option("--world", options.world_path, "World YAML file")->capture_default_str();
  app.add_option("--config", options.config_path, "Config YAML file")->capture_default_str();
}

Scene load_scene(const SceneOptions& options) {
  Scene s;
  s.config = load_config(options.config_path);
  s.world = world::load_world(options.world_path, s.config.robot.radius);
  return s;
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

namespace {

/// Why no file can be created in dir ("" when one can), after creating dir when it is missing.
/// Outputs are written under temporary names and renamed, so creating a file is what must work.
std::string unwritable_because(const std::string& dir) {
  const std::string where = dir.empty() ? "." : dir;
  std::error_code ec;
  std::filesystem::create_directories(where, ec);
  if (ec) return "cannot create directory " + where + ": " + ec.message();
  const std::string probe = where + "/.sar-write-check." + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return std::strerror(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return "";
}

}  // namespace

void ensure_writable_dir(const std::string& dir, const std::string& flag) {
  if (const std::string why = unwritable_because(dir); !why.empty())
    throw InputError(flag + ": cannot write in " + dir + ": " + why);
}

void ensure_writable_file(const std::string& path, const std::string& flag) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(flag + ": " + path + " is a directory, not a file");
  if (const std::string why = unwritable_because(std::filesystem::path(path).parent_path().string());
      !why.empty())
    throw InputError(flag + ": cannot write " + path + ": " + why);
}

}  // namespace sar::cli
