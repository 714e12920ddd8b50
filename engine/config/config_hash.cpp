#include "engine/config/config_hash.h"

#include <cstdio>

namespace sar {
namespace {

struct Writer {
  std::string out;
  void put(const char* key, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out += key;
    out += '=';
    out += buf;
    out += '\n';
  }
  void put(const char* key, const std::string& v) {
    out += key;
    out += '=';
    out += v;
    out += '\n';
  }
};

}  // namespace

std::string canonical_text(const Config& c) {
  Writer w;
  w.put("robot.radius", c.robot.radius);
  w.put("robot.base_height", c.robot.base_height);
  w.put("robot.mass", c.robot.mass);
  w.put("robot.forward_speed", c.robot.forward_speed);
  w.put("robot.turn_rate", c.robot.turn_rate);
  w.put("kinect.width", c.kinect.width);
  w.put("kinect.height", c.kinect.height);
  w.put("kinect.horizontal_fov_deg", c.kinect.horizontal_fov_deg);
  w.put("kinect.mount_x", c.kinect.mount_x);
  w.put("kinect.mount_y", c.kinect.mount_y);
  w.put("kinect.mount_z", c.kinect.mount_z);
  w.put("kinect.depth_min", c.kinect.depth_min);
  w.put("kinect.depth_max", c.kinect.depth_max);
  w.put("kinect.noise", c.kinect.noise ? 1.0 : 0.0);
  w.put("scan.scan_height", c.scan.scan_height);
  w.put("scan.range_min", c.scan.range_min);
  w.put("scan.range_max", c.scan.range_max);
  w.put("scan.sectors", c.scan.sectors);
  w.put("detector.family", c.detector.family);
  w.put("detector.decimate", c.detector.decimate);
  w.put("detector.sigma", c.detector.sigma);
  w.put("detector.refine_edges", c.detector.refine_edges ? 1.0 : 0.0);
  std::string hidden;
  for (int h : c.learning.hidden) hidden += std::to_string(h) + ",";
  w.put("learning.hidden", hidden);
  w.put("learning.alpha_nn", c.learning.alpha_nn);
  w.put("learning.beta_nn", c.learning.beta_nn);
  w.put("learning.alpha_rl", c.learning.alpha_rl);
  w.put("learning.gamma", c.learning.gamma);
  w.put("learning.tau_max", c.learning.tau_max);
  w.put("learning.tau_min", c.learning.tau_min);
  w.put("learning.forward_weight", c.learning.forward_weight);
  w.put("learning.replay", c.learning.replay);
  w.put("learning.replay_capacity", c.learning.replay_capacity);
  w.put("learning.tabular_proximity", c.learning.tabular_proximity);
  w.put("episode.coverage_complete", c.episode.coverage_complete);
  w.put("episode.eval_max_steps", c.episode.eval_max_steps);
  w.put("episode.learn_during_eval", c.episode.learn_during_eval ? 1.0 : 0.0);
  w.put("mapping.resolution", c.mapping.resolution);
  w.put("mapping.grid_cells", c.mapping.grid_cells);
  w.put("mapping.grid_cell_size", c.mapping.grid_cell_size);
  w.put("sim.accuracy", c.sim.accuracy);
  w.put("sim.max_step", c.sim.max_step);
  w.put("sim.control_period", c.sim.control_period);
  w.put("sim.sensor_period", c.sim.sensor_period);
  w.put("sim.forward_distance", c.sim.forward_distance);
  w.put("sim.timeout_factor", c.sim.timeout_factor);
  w.put("sim.bump_force", c.sim.bump_force);
  w.put("sim.contact_stiffness", c.sim.contact_stiffness);
  w.put("sim.contact_dissipation", c.sim.contact_dissipation);
  w.put("sim.contact_friction", c.sim.contact_friction);
  w.put("sim.traction", c.sim.traction);
  w.put("rewards.bump", c.rewards.bump);
  w.put("rewards.proximity_distance", c.rewards.proximity_distance);
  w.put("rewards.proximity_penalty", c.rewards.proximity_penalty);
  w.put("rewards.forward", c.rewards.forward);
  w.put("rewards.exploration", c.rewards.exploration);
  w.put("rewards.victim", c.rewards.victim);
  const FrontierConfig& f = c.frontier;
  w.put("frontier.min_cluster_size", f.min_cluster_size);
  w.put("frontier.size_weight", f.size_weight);
  w.put("frontier.inflation_margin", f.inflation_margin);
  w.put("frontier.clearance_distance", f.clearance_distance);
  w.put("frontier.clearance_cost", f.clearance_cost);
  w.put("frontier.lookahead", f.lookahead);
  w.put("frontier.heading_tolerance", f.heading_tolerance);
  w.put("frontier.target_radius", f.target_radius);
  w.put("frontier.no_progress_steps", f.no_progress_steps);
  w.put("frontier.bump_limit", f.bump_limit);
  w.put("frontier.blacklist_radius", f.blacklist_radius);
  return w.out;
}

std::uint64_t config_hash(const Config& config) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : canonical_text(config)) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace sar
