#include "engine/experiment/episode_snapshot.h"

#include <bit>
#include <cmath>
#include <cstdint>

#include "engine/core/binary_io.h"

namespace sar::experiment {

namespace {

void write_bumps(BinaryWriter& out, const sim::Bumps& b) {
  out.u((b.left ? 1U : 0U) | (b.front ? 2U : 0U) | (b.right ? 4U : 0U), 1);
}

sim::Bumps read_bumps(BinaryReader& in) {
  const std::uint64_t bits = in.u(1, "bumps");
  if (bits > 7) in.fail("bumper bits " + std::to_string(bits) + " out of range");
  return {(bits & 1U) != 0, (bits & 2U) != 0, (bits & 4U) != 0};
}

void write_tag(BinaryWriter& out, const sensors::TagDetection& t) {
  out.i32(t.id);
  out.i32(t.pair);
  out.i32(static_cast<int>(t.role));
  out.f64(t.center_px.x());
  out.f64(t.center_px.y());
  for (const Eigen::Vector2d& c : t.corners_px) {
    out.f64(c.x());
    out.f64(c.y());
  }
  out.f64(t.distance);
  out.f64(t.bearing);
  for (int i = 0; i < 3; ++i) out.f64(t.position_optical[i]);
  out.f64(t.decision_margin);
  out.i32(t.hamming);
}

sensors::TagDetection read_tag(BinaryReader& in) {
  sensors::TagDetection t;
  t.id = in.i32("tag id");
  t.pair = in.i32("tag pair");
  const int role = in.i32("tag role");
  if (role != static_cast<int>(world::TagRole::Feature) &&
      role != static_cast<int>(world::TagRole::Target))
    in.fail("tag role " + std::to_string(role) + " out of range");
  t.role = static_cast<world::TagRole>(role);
  t.center_px.x() = in.f64("tag centre");
  t.center_px.y() = in.f64("tag centre");
  for (Eigen::Vector2d& c : t.corners_px) {
    c.x() = in.f64("tag corner");
    c.y() = in.f64("tag corner");
  }
  t.distance = in.f64("tag distance");
  t.bearing = in.f64("tag bearing");
  for (int i = 0; i < 3; ++i) t.position_optical[i] = in.f64("tag position");
  t.decision_margin = in.f64("tag decision margin");
  t.hamming = in.i32("tag hamming");
  return t;
}

constexpr std::size_t kTagBytes = 4 * 3 + 8 * (2 + 8 + 2 + 3 + 1) + 4;

void write_observation(BinaryWriter& out, const sensors::Observation& obs) {
  out.f64(obs.pose.x);
  out.f64(obs.pose.y);
  out.f64(obs.pose.yaw);
  write_bumps(out, obs.bumps);
  const sensors::LaserScan& s = obs.scan;
  for (double v : {s.angle_min, s.angle_max, s.angle_increment, s.range_min, s.range_max})
    out.f64(v);
  out.u(s.ranges.size(), 8);
  for (float r : s.ranges) out.u(std::bit_cast<std::uint32_t>(r), 4);
  out.doubles(s.bearings);
  out.doubles(obs.sectors);
  out.u(obs.tags.size(), 8);
  for (const sensors::TagDetection& t : obs.tags) write_tag(out, t);
  out.ints(obs.pairs);
  out.i32(obs.frames);
}

sensors::Observation read_observation(BinaryReader& in) {
  sensors::Observation obs;
  obs.pose.x = in.f64("pose");
  obs.pose.y = in.f64("pose");
  obs.pose.yaw = in.f64("pose");
  if (!std::isfinite(obs.pose.x) || !std::isfinite(obs.pose.y) || !std::isfinite(obs.pose.yaw))
    in.fail("the observation's pose is not finite");
  obs.bumps = read_bumps(in);
  sensors::LaserScan& s = obs.scan;
  s.angle_min = in.f64("scan angle_min");
  s.angle_max = in.f64("scan angle_max");
  s.angle_increment = in.f64("scan angle_increment");
  s.range_min = in.f64("scan range_min");
  s.range_max = in.f64("scan range_max");
  s.ranges.resize(in.count("scan ranges", 4));
  for (float& r : s.ranges)
    r = std::bit_cast<float>(static_cast<std::uint32_t>(in.u(4, "scan ranges")));
  s.bearings = in.doubles("scan bearings");
  if (s.bearings.size() != s.ranges.size())
    in.fail(std::to_string(s.ranges.size()) + " scan ranges but " +
            std::to_string(s.bearings.size()) + " bearings");
  obs.sectors = in.doubles("scan sectors");
  obs.tags.resize(in.count("tags", kTagBytes));
  for (sensors::TagDetection& t : obs.tags) t = read_tag(in);
  obs.pairs = in.ints("pairs");
  // Which pairs were genuine only matters to the step that sensed them, which is over.
  obs.genuine_pairs = obs.pairs;
  obs.frames = in.i32("frames");
  if (obs.frames < 0) in.fail("a negative frame count");
  return obs;
}

void write_robot(BinaryWriter& out, const sim::RobotState& r) {
  for (double v : r.q) out.f64(v);
  for (double v : r.u) out.f64(v);
  out.f64(r.time);
  const sim::DriveCommand& c = r.command;
  for (double v : {c.t0, c.t1, c.v0, c.v1, c.omega0, c.omega1}) out.f64(v);
  out.f64(r.step_size);
}

sim::RobotState read_robot(BinaryReader& in) {
  sim::RobotState r;
  for (double& v : r.q) v = in.f64("robot q");
  for (double& v : r.u) v = in.f64("robot u");
  r.time = in.f64("robot time");
  sim::DriveCommand& c = r.command;
  for (double* v : {&c.t0, &c.t1, &c.v0, &c.v1, &c.omega0, &c.omega1}) *v = in.f64("drive command");
  r.step_size = in.f64("integrator step");
  return r;
}

void write_grid(BinaryWriter& out, const mapping::ExplorationStep& g) {
  for (double v : g.state.exploring) out.f64(v);
  for (double v : g.state.sensing) out.f64(v);
  out.f64(g.state.exploring_unknown_area);
  out.f64(g.state.sensing_unknown_area);
  out.f64(g.exploring_decrease);
  out.f64(g.sensing_increase);
}

mapping::ExplorationStep read_grid(BinaryReader& in) {
  mapping::ExplorationStep g;
  for (double& v : g.state.exploring) v = in.f64("exploring grid");
  for (double& v : g.state.sensing) v = in.f64("sensing grid");
  g.state.exploring_unknown_area = in.f64("exploring unknown area");
  g.state.sensing_unknown_area = in.f64("sensing unknown area");
  g.exploring_decrease = in.f64("exploring decrease");
  g.sensing_increase = in.f64("sensing increase");
  return g;
}

}  // namespace

std::string encode_episode(const EpisodeSnapshot& e) {
  BinaryWriter out;
  out.u(e.episode, 4);
  out.str(e.sensors);
  write_robot(out, e.robot);
  out.str(e.noise);
  out.str(e.cells);
  write_grid(out, e.grid);
  out.ints(e.discovered);
  write_observation(out, e.observation);
  out.u(e.steps, 8);
  out.str(e.searched);
  out.str(e.policy);
  return std::move(out.bytes());
}

EpisodeSnapshot decode_episode(const std::string& bytes, const std::string& where) {
  BinaryReader in(bytes, 0, bytes.size(), where, "episode");
  EpisodeSnapshot e;
  e.episode = static_cast<std::uint32_t>(in.u(4, "episode"));
  e.sensors = in.str("sensors");
  e.robot = read_robot(in);
  e.noise = in.str("sensor noise");
  e.cells = in.str("costmap");
  e.grid = read_grid(in);
  e.discovered = in.ints("discovered victims");
  e.observation = read_observation(in);
  e.steps = in.u(8, "steps");
  if (e.steps > (std::uint64_t{1} << 62)) in.fail("'steps' is beyond what a run counts");
  e.searched = in.str("searched area");
  e.policy = in.str("policy memory");
  if (in.left() != 0) in.fail(std::to_string(in.left()) + " unexpected bytes after the last field");
  return e;
}

}  // namespace sar::experiment
