#include "engine/config/config_loader.h"

#include <optional>

#include "engine/core/error.h"
#include "engine/core/yaml_reader.h"

namespace sar {
namespace {

constexpr Range kOpenUnit{0.0, 1.0, true, false};      // (0, 1]
constexpr Range kUnitBelowOne{0.0, 1.0, false, true};  // [0, 1)
constexpr Range kImageSide{16.0, 8192.0, false, false};

/// The value at a dotted path ("kinect.height") when the file gives it.
std::optional<YamlValue> lookup(const YamlValue& root, const std::string& path) {
  const auto dot = path.find('.');
  const auto section = root.find(path.substr(0, dot));
  if (!section) return std::nullopt;
  return section->find(path.substr(dot + 1));
}

/// Fails when a relation between two fields does not hold, located at whichever of them the
/// file gives (the second when both are given).
void require(bool ok, const YamlValue& root, const std::string& a, const std::string& b,
             const std::string& message) {
  if (ok) return;
  auto at = lookup(root, b);
  if (!at) at = lookup(root, a);
  throw input_error(root.source(), at ? at->line() : 0, message);
}

std::string num(double x) { return format_number(x); }

void read_robot(const YamlValue& s, RobotConfig& c) {
  s.expect_keys({"radius", "base_height", "mass", "forward_speed", "turn_rate"});
  s.read("radius", c.radius, Range::positive());
  s.read("base_height", c.base_height, Range::positive());
  s.read("mass", c.mass, Range::positive());
  s.read("forward_speed", c.forward_speed, Range::positive());
  s.read("turn_rate", c.turn_rate, Range::positive());
}

void read_kinect(const YamlValue& s, KinectConfig& c) {
  s.expect_keys({"width", "height", "horizontal_fov_deg", "mount_x", "mount_y", "mount_z", "depth_min",
                 "depth_max", "noise"});
  s.read("width", c.width, kImageSide);
  s.read("height", c.height, kImageSide);
  s.read("horizontal_fov_deg", c.horizontal_fov_deg, Range{0.0, 180.0, true, true});
  s.read("mount_x", c.mount_x);
  s.read("mount_y", c.mount_y);
  s.read("mount_z", c.mount_z, Range::positive());
  s.read("depth_min", c.depth_min, Range::positive());
  s.read("depth_max", c.depth_max, Range::positive());
  s.read("noise", c.noise);
}

void read_scan(const YamlValue& s, ScanConfig& c) {
  s.expect_keys({"scan_height", "range_min", "range_max", "sectors"});
  s.read("scan_height", c.scan_height, Range::at_least(1.0));
  s.read("range_min", c.range_min, Range::positive());
  s.read("range_max", c.range_max, Range::positive());
  s.read("sectors", c.sectors, Range::at_least(1.0));
}

void read_detector(const YamlValue& s, DetectorConfig& c) {
  s.expect_keys({"family", "decimate", "sigma", "threads", "refine_edges"});
  if (const auto family = s.find("family")) {
    c.family = family->as_string();
    if (c.family != "tag36h11")
      family->fail("'" + c.family + "' is not supported (the tags are tag36h11)");
  }
  s.read("decimate", c.decimate, Range::at_least(1.0));
  s.read("sigma", c.sigma, Range::at_least(0.0));
  s.read("threads", c.threads, Range::closed(1.0, 1024.0));
  s.read("refine_edges", c.refine_edges);
}

void read_learning(const YamlValue& s, LearningConfig& c) {
  s.expect_keys({"hidden", "alpha_nn", "beta_nn", "alpha_rl", "gamma", "tau_max", "tau_min",
                 "forward_weight", "replay", "replay_capacity", "tabular_proximity"});
  if (const auto hidden = s.find("hidden")) {
    const auto layers = hidden->items();
    if (layers.empty()) hidden->fail("must list at least one hidden layer size");
    c.hidden.clear();
    for (const YamlValue& layer : layers) c.hidden.push_back(layer.as_int(Range::closed(1.0, 4096.0)));
  }
  s.read("alpha_nn", c.alpha_nn, Range::positive());
  s.read("beta_nn", c.beta_nn, kUnitBelowOne);
  s.read("alpha_rl", c.alpha_rl, kOpenUnit);
  s.read("gamma", c.gamma, kUnitBelowOne);
  s.read("tau_max", c.tau_max, Range::positive());
  s.read("tau_min", c.tau_min, Range::positive());
  s.read("forward_weight", c.forward_weight, Range::positive());
  s.read("replay", c.replay, Range::closed(0.0, 1000.0));
  s.read("replay_capacity", c.replay_capacity, Range::closed(1.0, 100000.0));
  s.read("tabular_proximity", c.tabular_proximity, Range::positive());
}

void read_episode(const YamlValue& s, EpisodeConfig& c) {
  s.expect_keys({"coverage_complete", "eval_max_steps", "learn_during_eval"});
  s.read("coverage_complete", c.coverage_complete, kOpenUnit);
  s.read("eval_max_steps", c.eval_max_steps, Range::at_least(1.0));
  s.read("learn_during_eval", c.learn_during_eval);
}

void read_mapping(const YamlValue& s, MappingConfig& c) {
  s.expect_keys({"resolution", "grid_cells", "grid_cell_size"});
  s.read("resolution", c.resolution, Range::positive());
  s.read("grid_cells", c.grid_cells, Range::at_least(1.0));
  if (c.grid_cells % 2 == 0)
    s.at("grid_cells").fail("must be odd (the robot sits in the centre cell), got " + std::to_string(c.grid_cells));
  s.read("grid_cell_size", c.grid_cell_size, Range::positive());
}

void read_sim(const YamlValue& s, SimConfig& c) {
  s.expect_keys({"accuracy", "max_step", "control_period", "sensor_period", "forward_distance",
                 "timeout_factor", "bump_force", "contact_stiffness", "contact_dissipation",
                 "contact_friction", "traction"});
  // Bounds keep Simbody out of trouble, each measured here: below them an action never ends
  // (the integrator or a sensor period creeping by 1e-9 s) or a wall too soft to trip the bumper
  // lets the base drive through it; above them RK3 cannot advance (StepFailed) or a turn against
  // a wall takes minutes of wall time. All are far outside anything physical for a TurtleBot.
  s.read("accuracy", c.accuracy, Range::closed(1e-8, 0.1));
  s.read("max_step", c.max_step, Range::closed(1e-4, 0.05));
  s.read("control_period", c.control_period, Range::closed(1e-3, 0.5));
  s.read("sensor_period", c.sensor_period, Range::closed(1e-3, 60.0));
  s.read("forward_distance", c.forward_distance, Range{0.0, 10.0, true, false});
  s.read("timeout_factor", c.timeout_factor, Range::closed(1.0, 100.0));
  s.read("bump_force", c.bump_force, Range{0.0, 1000.0, true, false});
  s.read("contact_stiffness", c.contact_stiffness, Range::closed(1e3, 1e10));
  s.read("contact_dissipation", c.contact_dissipation, Range::closed(0.0, 100.0));
  s.read("contact_friction", c.contact_friction, Range::closed(0.0, 10.0));
  s.read("traction", c.traction, Range{0.0, 10.0, true, false});
}

void read_rewards(const YamlValue& s, RewardConfig& c) {
  s.expect_keys({"bump", "proximity_distance", "proximity_penalty", "forward", "exploration", "victim"});
  s.read("bump", c.bump);
  s.read("proximity_distance", c.proximity_distance, Range::at_least(0.0));
  s.read("proximity_penalty", c.proximity_penalty);
  s.read("forward", c.forward);
  s.read("exploration", c.exploration);
  s.read("victim", c.victim);
}

void read_frontier(const YamlValue& s, FrontierConfig& c) {
  s.expect_keys({"min_cluster_size", "size_weight", "inflation_margin", "clearance_distance", "clearance_cost",
                 "lookahead", "heading_tolerance", "target_radius", "no_progress_steps", "bump_limit",
                 "blacklist_radius"});
  s.read("min_cluster_size", c.min_cluster_size, Range::at_least(1.0));
  s.read("size_weight", c.size_weight, Range::at_least(0.0));
  s.read("inflation_margin", c.inflation_margin, Range::at_least(0.0));
  s.read("clearance_distance", c.clearance_distance, Range::at_least(0.0));
  s.read("clearance_cost", c.clearance_cost, Range::at_least(0.0));
  s.read("lookahead", c.lookahead, Range::positive());
  s.read("heading_tolerance", c.heading_tolerance, Range{0.0, 1.5, true, false});
  s.read("target_radius", c.target_radius, Range::positive());
  s.read("no_progress_steps", c.no_progress_steps, Range::at_least(1.0));
  s.read("bump_limit", c.bump_limit, Range::at_least(1.0));
  s.read("blacklist_radius", c.blacklist_radius, Range::at_least(0.0));
}

Config parse(const std::string& text, const std::string& source) {
  const YamlValue root = parse_yaml(text, source);
  root.expect_keys({"robot", "kinect", "scan", "detector", "learning", "episode", "mapping", "sim", "rewards",
                   "frontier"});
  Config c;
  c.source = source;
  if (const auto s = root.find("robot")) read_robot(*s, c.robot);
  if (const auto s = root.find("kinect")) read_kinect(*s, c.kinect);
  if (const auto s = root.find("scan")) read_scan(*s, c.scan);
  if (const auto s = root.find("detector")) read_detector(*s, c.detector);
  if (const auto s = root.find("learning")) read_learning(*s, c.learning);
  if (const auto s = root.find("episode")) read_episode(*s, c.episode);
  if (const auto s = root.find("mapping")) read_mapping(*s, c.mapping);
  if (const auto s = root.find("sim")) read_sim(*s, c.sim);
  if (const auto s = root.find("rewards")) read_rewards(*s, c.rewards);
  if (const auto s = root.find("frontier")) read_frontier(*s, c.frontier);

  const KinectConfig& k = c.kinect;
  require(k.depth_min < k.depth_max, root, "kinect.depth_min", "kinect.depth_max",
          "kinect.depth_min (" + num(k.depth_min) + ") must be < kinect.depth_max (" + num(k.depth_max) + ")");
  const ScanConfig& sc = c.scan;
  require(sc.range_min < sc.range_max, root, "scan.range_min", "scan.range_max",
          "scan.range_min (" + num(sc.range_min) + ") must be < scan.range_max (" + num(sc.range_max) + ")");
  require(sc.scan_height <= k.height, root, "kinect.height", "scan.scan_height",
          "scan.scan_height (" + std::to_string(sc.scan_height) + ") must be <= kinect.height (" +
              std::to_string(k.height) + ")");
  require(sc.sectors <= k.width, root, "kinect.width", "scan.sectors",
          "scan.sectors (" + std::to_string(sc.sectors) + ") must be <= kinect.width (" +
              std::to_string(k.width) + "), one beam per image column");
  const LearningConfig& l = c.learning;
  require(l.tau_min <= l.tau_max, root, "learning.tau_max", "learning.tau_min",
          "learning.tau_min (" + num(l.tau_min) + ") must be <= learning.tau_max (" + num(l.tau_max) + ")");
  require(c.sim.max_step <= c.sim.control_period, root, "sim.control_period", "sim.max_step",
          "sim.max_step (" + num(c.sim.max_step) + ") must be <= sim.control_period (" +
              num(c.sim.control_period) + ")");
  return c;
}

}  // namespace

Config parse_config(const std::string& yaml_text, const std::string& source_name) {
  try {
    return parse(yaml_text, source_name);
  } catch (const YAML::Exception& e) {
    throw yaml_error(source_name, e);
  }
}

Config load_config(const std::string& path) { return parse_config(read_text_file(path), path); }

}  // namespace sar
