#include "app/common/scene.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>

#include "engine/config/config_loader.h"
#include "engine/core/error.h"
#include "engine/core/unfinished_outputs.h"
#include "engine/experiment/run_footprint.h"
#include "engine/sensors/camera_effects.h"
#include "engine/world/world_loader.h"

namespace sar::app {

std::string asset_dir() {
  if (const char* d = std::getenv("SAR_ASSET_DIR"); d != nullptr && *d != '\0') return d;
  return std::string(SAR_SOURCE_DIR) + "/assets";
}

std::string world_set_path(const std::string& set) {
  if (set.find('/') == std::string::npos && set.find('.') == std::string::npos)
    return asset_dir() + "/worlds/sets/" + set + ".yaml";
  return set;
}

SceneOptions default_scene_options() {
  return {asset_dir() + "/worlds/paper_room.yaml", asset_dir() + "/config/paper.yaml"};
}

Scene load_scene(const SceneOptions& options) {
  Scene s;
  s.config = load_config(options.config_path);
  s.world = world::load_world(options.world_path, s.config.robot.radius);
  experiment::check_run_fits(s.world, s.config);  // before any grid is allocated
  return s;
}

std::string detection_rates_path(const Config& config) {
  return config.detection.rate_table.empty() ? asset_dir() + "/calibration/detector_rates.csv"
                                             : config.detection.rate_table;
}

std::shared_ptr<const sensors::DetectionRates> detection_rates_for(const Config& config) {
  if (sensors::resolve_rgb_effects(config.kinect_rgb).clean()) return nullptr;
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const sensors::DetectionRates>> loaded;
  const std::string path = detection_rates_path(config);
  std::shared_ptr<const sensors::DetectionRates> rates;
  {
    const std::lock_guard lock(mutex);
    auto& slot = loaded[path];
    if (!slot)
      slot = std::make_shared<const sensors::DetectionRates>(sensors::DetectionRates::load(path));
    rates = slot;
  }
  if (!rates->has_level(config.kinect_rgb.level))
    throw InputError(path + ": kinect.rgb.level '" + config.kinect_rgb.level +
                     "' was not measured (sar calibrate detector --levels)");
  return rates;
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
    throw InputError(flag + ": " +
                     (why.rfind("cannot", 0) == 0 ? why : "cannot write in " + dir + ": " + why));
}

void ensure_writable_file(const std::string& path, const std::string& flag) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(flag + ": " + path + " is a directory, not a file");
  if (const std::string why =
          unwritable_because(std::filesystem::path(path).parent_path().string());
      !why.empty())
    throw InputError(flag + ": " +
                     (why.rfind("cannot", 0) == 0 ? why : "cannot write " + path + ": " + why));
}

namespace {

/// The file a path names: links followed (a link to a file not yet written too), relative
/// parts resolved as far as the path exists.
std::filesystem::path resolved(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path p = fs::absolute(path);
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) break;
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) break;
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : canonical;
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) { return resolved(a) == resolved(b); }

void check_distinct_outputs(const std::vector<NamedPath>& outputs,
                            const std::vector<NamedPath>& inputs,
                            const std::vector<NamedPath>& allowed) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [flag, path] = outputs[i];
    if (path.empty()) continue;
    const std::filesystem::path file = resolved(path);
    for (std::size_t j = i + 1; j < outputs.size(); ++j) {
      const auto& [other_flag, other] = outputs[j];
      if (other.empty()) continue;
      const std::filesystem::path other_file = resolved(other);
      if (file == other_file)
        throw InputError(flag + " and " + other_flag + " name the same file (" + path +
                         "): each output needs a file of its own");
      if (file == resolved(partial_path(other)) || other_file == resolved(partial_path(path)))
        throw InputError(flag + " (" + path + ") and " + other_flag + " (" + other +
                         "): one is where the other's unfinished output goes (NAME.partial)");
    }
    for (const auto& [input_flag, input] : inputs) {
      if (input.empty() || resolved(input) != file) continue;
      if (std::find(allowed.begin(), allowed.end(), NamedPath{flag, input_flag}) != allowed.end())
        continue;
      throw InputError(flag + ": " + path + " is the " + input_flag +
                       " input; writing it would replace that file");
    }
  }
}

}  // namespace sar::app
