#include "engine/agents/goal_driver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace sar::agents {
namespace {

/// The six turns of the RL agent's action set (docs/architecture.md §6), by angle.
constexpr std::array<std::pair<double, sim::Action>, 6> kTurns = {{
    {-kPi / 3, sim::Action::R60},
    {-kPi / 6, sim::Action::R30},
    {-kPi / 12, sim::Action::R15},
    {kPi / 12, sim::Action::L15},
    {kPi / 6, sim::Action::L30},
    {kPi / 3, sim::Action::L60},
}};

Eigen::Vector2d direction(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }

}  // namespace

sim::Action nearest_turn(double angle) {
  auto best = kTurns[0];
  for (const auto& t : kTurns)
    if (std::abs(t.first - angle) < std::abs(best.first - angle)) best = t;
  return best.second;
}

GoalDriver::GoalDriver(const Config& config) : config_(config) {}

void GoalDriver::reset() {
  if (planner_) planner_->reset();
  commit_forward_ = false;
}

void GoalDriver::plan_on(const mapping::GridGeometry& geometry) {
  if (planner_ && planner_->geometry() == geometry) return;
  const FrontierConfig& f = config_.frontier;
  planner_.emplace(geometry, mapping::PlannerParams{config_.robot.radius, f.inflation_margin,
                                                    f.clearance_distance, f.clearance_cost});
}

GoalDriver::Memory GoalDriver::memory() const {
  Memory m;
  m.commit_forward = commit_forward_;
  m.commit_tight = commit_tight_;
  if (planner_) {
    const mapping::GridGeometry& g = planner_->geometry();
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        if (planner_->is_obstacle(x, y)) m.obstacles.push_back(g.index(x, y));
  }
  return m;
}

bool GoalDriver::restore(const Memory& m, const mapping::Costmap& map) {
  const int cells = map.geometry().cells();
  for (std::size_t i = 0; i < m.obstacles.size(); ++i)
    if (m.obstacles[i] < 0 || m.obstacles[i] >= cells ||
        (i > 0 && m.obstacles[i] <= m.obstacles[i - 1]))
      return false;
  plan_on(map.geometry());
  planner_->reset();
  // The clearance of a cell is its distance to the nearest obstacle, whatever order they came in.
  for (const int i : m.obstacles)
    planner_->add_obstacle(i % map.geometry().width, i / map.geometry().width);
  commit_forward_ = m.commit_forward;
  commit_tight_ = m.commit_tight;
  return true;
}

bool GoalDriver::prepare(const mapping::Costmap& map, const sensors::Observation& obs) {
  plan_on(map.geometry());
  const bool bumped = obs.bumps.any();
  if (bumped) {
    mark_bumps(obs.pose, obs.bumps);
    commit_forward_ = false;
  }
  planner_->remember_obstacles(map);
  return bumped;
}

void GoalDriver::mark_bumps(const Pose2& pose, const sim::Bumps& bumps) {
  const double reach = config_.robot.radius + 0.5 * config_.mapping.resolution;
  const std::pair<bool, double> arcs[3] = {
      {bumps.left, kPi / 3}, {bumps.front, 0.0}, {bumps.right, -kPi / 3}};
  for (const auto& [pressed, angle] : arcs) {
    if (!pressed) continue;
    const Eigen::Vector2d p = pose.position() + reach * direction(pose.yaw + angle);
    if (const auto c = planner_->geometry().world_to_cell(p))
      planner_->add_obstacle(c->x(), c->y());
  }
}

bool GoalDriver::forward_clear(const mapping::Costmap& map, const Pose2& pose, double yaw,
                               bool tight) const {
  const Eigen::Vector2d from = pose.position();
  const auto cell = map.world_to_cell(from);
  // Inside the inflated zone (after a bump) a move that gets no nearer to an obstacle is allowed.
  const double here = cell ? planner_->clearance(cell->x(), cell->y()) : 0.0;
  const double keep = tight ? config_.robot.radius + map.resolution() : planner_->inflated_radius();
  const double need = std::min(keep, here - map.resolution());
  return planner_->segment_clear(map, from, from + config_.sim.forward_distance * direction(yaw),
                                 need, true);
}

sim::Action GoalDriver::steer(const mapping::Costmap& map, const Pose2& pose,
                              const std::vector<Eigen::Vector2i>& path) {
  const Eigen::Vector2d pos = pose.position();
  if (commit_forward_) {
    commit_forward_ = false;
    if (forward_clear(map, pose, pose.yaw, commit_tight_)) return sim::Action::Forward;
  }
  // The waypoint: the farthest path cell within the lookahead seen along a clear, known line.
  const auto cell = map.world_to_cell(pos);
  const double here = cell ? planner_->clearance(cell->x(), cell->y()) : 0.0;
  const double need = std::min(planner_->inflated_radius(), here - map.resolution());
  Eigen::Vector2d waypoint = map.cell_to_world(path.back().x(), path.back().y());
  double arc = 0.0;
  bool found = false;
  for (std::size_t k = 1; k < path.size(); ++k) {
    arc += map.resolution() * (path[k] - path[k - 1]).cast<double>().norm();
    if (arc > config_.frontier.lookahead && found) break;
    const Eigen::Vector2d p = map.cell_to_world(path[k].x(), path[k].y());
    if (!found || planner_->segment_clear(map, pos, p, need, false)) {
      waypoint = p;
      found = true;
    }
  }
  const Eigen::Vector2d to = waypoint - pos;
  const double error = wrap_angle(std::atan2(to.y(), to.x()) - pose.yaw);
  if (std::abs(error) > config_.frontier.heading_tolerance) return nearest_turn(error);
  if (forward_clear(map, pose, pose.yaw, false)) return sim::Action::Forward;
  // Aligned, but forward would run into the inflated zone (the path bends just ahead): the turn
  // nearest the waypoint after which forward is clear, then forward.
  auto turns = kTurns;
  std::sort(turns.begin(), turns.end(), [&](const auto& a, const auto& b) {
    return std::abs(a.first - error) < std::abs(b.first - error);
  });
  for (const bool tight : {false, true}) {
    // No turn clears the inflated zone (a path past a corner nearer than one 0.5 m step can
    // follow): the same choice keeping only the robot's own radius and one cell clear, so that
    // it drives on instead of turning there and back on the spot.
    if (tight && forward_clear(map, pose, pose.yaw, true)) return sim::Action::Forward;
    for (const auto& [angle, action] : turns) {
      if (forward_clear(map, pose, pose.yaw + angle, tight)) {
        commit_forward_ = true;
        commit_tight_ = tight;
        return action;
      }
    }
  }
  return error >= 0.0 ? sim::Action::L60 : sim::Action::R60;
}

}  // namespace sar::agents
