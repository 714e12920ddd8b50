#include "engine/experiment/frontier_cue.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/mapping/frontier.h"

namespace sar::experiment {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

bool greater(const std::pair<float, int>& a, const std::pair<float, int>& b) {
  return a.first > b.first;
}

}  // namespace

FrontierCue::FrontierCue(const mapping::GridGeometry& geometry, const CueParams& params)
    : geometry_(geometry), params_(params) {
  const auto n = static_cast<std::size_t>(geometry_.cells());
  g_.assign(n, kInf);
  parent_.assign(n, -1);
  stamp_.assign(n, 0);
  closed_.assign(n, 0);
  // 16 probes: 8 directions on the robot's radius and on half of it, in whole cells.
  for (const double r : {params_.robot_radius, 0.5 * params_.robot_radius}) {
    for (int k = 0; k < 8; ++k) {
      const double a = k * kPi / 4.0;
      const Eigen::Vector2i p(
          static_cast<int>(std::lround(r * std::cos(a) / geometry_.resolution)),
          static_cast<int>(std::lround(r * std::sin(a) / geometry_.resolution)));
      if (p != Eigen::Vector2i::Zero() &&
          std::find(probes_.begin(), probes_.end(), p) == probes_.end())
        probes_.push_back(p);
    }
  }
}

bool FrontierCue::passable(const mapping::Costmap& map, int x, int y) const {
  if (map.at(x, y) != mapping::Costmap::kFree) return false;
  for (const Eigen::Vector2i& p : probes_) {
    const int px = x + p.x(), py = y + p.y();
    if (!geometry_.contains(px, py) || map.at(px, py) == mapping::Costmap::kLethal) return false;
  }
  return true;
}

bool FrontierCue::frontier(const mapping::Costmap& map, int x, int y) const {
  if (!mapping::FrontierFinder::is_frontier(map, x, y)) return false;
  int neighbours = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if ((dx == 0 && dy == 0) || !geometry_.contains(x + dx, y + dy)) continue;
      if (mapping::FrontierFinder::is_frontier(map, x + dx, y + dy) && ++neighbours >= 2)
        return true;
    }
  return false;
}

CueReading FrontierCue::read(const mapping::Costmap& map, const Pose2& pose) {
  CueReading out;
  settled_ = 0;
  const auto start = map.world_to_cell(pose.position());
  if (!start || !(map.geometry() == geometry_)) return out;
  if (++search_ == 0) {  // the stamps wrapped: start them over
    std::fill(stamp_.begin(), stamp_.end(), 0U);
    std::fill(closed_.begin(), closed_.end(), 0U);
    search_ = 1;
  }
  const double res = geometry_.resolution;
  const double min_cells = params_.min_distance / res, free_cells = params_.free_start / res;
  const auto max_cost = static_cast<float>(params_.max_distance / res);
  const int s = geometry_.index(start->x(), start->y());
  const auto us = static_cast<std::size_t>(s);
  g_[us] = 0.0f;
  parent_[us] = -1;
  stamp_[us] = search_;
  open_.clear();
  open_.emplace_back(0.0f, s);
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static const float kStep[8] = {
      1.0f, 1.0f, 1.0f, 1.0f, std::sqrt(2.0f), std::sqrt(2.0f), std::sqrt(2.0f), std::sqrt(2.0f)};
  int goal = -1;
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), greater);
    const auto [f, c] = open_.back();
    open_.pop_back();
    const auto uc = static_cast<std::size_t>(c);
    if (closed_[uc] == search_ || f > g_[uc]) continue;
    closed_[uc] = search_;
    ++settled_;
    const int cx = c % geometry_.width, cy = c / geometry_.width;
    const double dx0 = cx - start->x(), dy0 = cy - start->y();
    const double from_robot = std::sqrt(dx0 * dx0 + dy0 * dy0);
    if (from_robot >= min_cells && frontier(map, cx, cy)) {
      goal = c;
      break;
    }
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (!geometry_.contains(nx, ny)) continue;
      const int n = geometry_.index(nx, ny);
      const auto un = static_cast<std::size_t>(n);
      if (closed_[un] == search_) continue;
      const float cost = f + kStep[k];
      if (cost > max_cost || (stamp_[un] == search_ && cost >= g_[un])) continue;
      const double ddx = nx - start->x(), ddy = ny - start->y();
      const bool near = ddx * ddx + ddy * ddy <= free_cells * free_cells;
      if (near ? map.at(nx, ny) != mapping::Costmap::kFree : !passable(map, nx, ny)) continue;
      g_[un] = cost;
      parent_[un] = c;
      stamp_[un] = search_;
      open_.emplace_back(cost, n);
      std::push_heap(open_.begin(), open_.end(), greater);
    }
  }
  if (goal < 0) return out;
  out.found = true;
  out.distance = static_cast<double>(g_[static_cast<std::size_t>(goal)]) * res;
  // The waypoint: the last cell of the path (from the robot) within lookahead of path length.
  const auto look = static_cast<float>(params_.lookahead / res);
  int waypoint = goal;
  while (parent_[static_cast<std::size_t>(waypoint)] >= 0 &&
         g_[static_cast<std::size_t>(waypoint)] > look)
    waypoint = parent_[static_cast<std::size_t>(waypoint)];
  if (waypoint == s) waypoint = goal;  // (a lookahead shorter than one cell)
  out.frontier = geometry_.cell_center(goal % geometry_.width, goal / geometry_.width);
  out.waypoint = geometry_.cell_center(waypoint % geometry_.width, waypoint / geometry_.width);
  const Eigen::Vector2d d = out.waypoint - pose.position();
  out.bearing = wrap_angle(std::atan2(d.y(), d.x()) - pose.yaw);
  return out;
}

std::array<double, FrontierCue::kInputs> FrontierCue::inputs(const CueReading& r,
                                                             const CueParams& params) {
  if (!r.found) return {0.0, 0.0, 1.0};
  return {std::sin(r.bearing), std::cos(r.bearing),
          std::min(1.0, r.distance / params.max_distance)};
}

}  // namespace sar::experiment
