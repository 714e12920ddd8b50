#include "engine/mapping/path_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "engine/core/error.h"

namespace sar::mapping {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSqrt2 = 1.41421356237309504880;
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr double kEscapeFactor = 2.0;  // a move out of the inflated zone costs this much more again

double octile(int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  return std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
}

}  // namespace

PathPlanner::PathPlanner(const GridGeometry& geometry, const PlannerParams& params)
    : geometry_(geometry), params_(params) {
  if (!(params.robot_radius >= 0.0) || !(params.inflation_margin >= 0.0) ||
      !(params.clearance_distance >= 0.0) || !(params.clearance_cost >= 0.0))
    throw LogicError("path planner: radius, margin, clearance distance and cost must be >= 0");
  inflated_ = params.robot_radius + params.inflation_margin;
  cap_ = inflated_ + params.clearance_distance;
  const double res = geometry.resolution;
  const int r = static_cast<int>(std::ceil(cap_ / res));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const double d = res * std::hypot(dx, dy);
      if (d < cap_) disc_.push_back({dx, dy, d});
    }
  const auto n = static_cast<std::size_t>(geometry.cells());
  clearance_.assign(n, cap_);
  g_.assign(n, kInf);
  parent_.assign(n, -1);
  stamp_.assign(n, 0);
  closed_.assign(n, 0);
}

void PathPlanner::reset() {
  std::fill(clearance_.begin(), clearance_.end(), cap_);
  remembered_epoch_ = 0;
}

void PathPlanner::add_obstacle(int x, int y) {
  if (!geometry_.contains(x, y) || is_obstacle(x, y)) return;
  for (const DiscCell& c : disc_) {
    const int nx = x + c.dx, ny = y + c.dy;
    if (!geometry_.contains(nx, ny)) continue;
    double& v = clearance_[index(nx, ny)];
    v = std::min(v, c.distance);
  }
}

void PathPlanner::remember_obstacles(const Costmap& map) {
  if (!(map.geometry() == geometry_)) throw LogicError("path planner: the map is on another grid");
  // Obstacles are only ever added, so an unchanged map has nothing new to add.
  if (remembered_epoch_ == map.epoch() && remembered_version_ == map.version()) return;
  remembered_epoch_ = map.epoch();
  remembered_version_ = map.version();
  const std::uint8_t* cells = map.data();
  for (int y = 0; y < geometry_.height; ++y)
    for (int x = 0; x < geometry_.width; ++x)
      if (cells[index(x, y)] == Costmap::kLethal) add_obstacle(x, y);
}

bool PathPlanner::traversable(const Costmap& map, int x, int y) const {
  return map.at(x, y) == Costmap::kFree && clearance(x, y) >= inflated_;
}

double PathPlanner::cost_factor(std::size_t i) const {
  const double c = clearance_[i];
  if (c < inflated_) return (1.0 + params_.clearance_cost) * kEscapeFactor;
  if (params_.clearance_distance <= 0.0) return 1.0;
  const double closeness = 1.0 - (c - inflated_) / params_.clearance_distance;
  return 1.0 + params_.clearance_cost * std::max(0.0, closeness);
}

bool PathPlanner::search(const Costmap& map, const Eigen::Vector2i& start, int goal) {
  if (++search_ == 0) {  // the stamps wrapped: clear them once every 2^32 searches
    std::fill(stamp_.begin(), stamp_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    search_ = 1;
  }
  start_ = -1;
  if (!geometry_.contains(start.x(), start.y())) return false;
  const double res = geometry_.resolution;
  const int w = geometry_.width;
  const int gx = goal >= 0 ? goal % w : 0, gy = goal >= 0 ? goal / w : 0;
  const auto heuristic = [&](int x, int y) {
    return goal >= 0 ? res * octile(x - gx, y - gy) : 0.0;
  };
  const std::uint8_t* cells = map.data();

  start_ = geometry_.index(start.x(), start.y());
  open_.clear();
  g_[static_cast<std::size_t>(start_)] = 0.0;
  parent_[static_cast<std::size_t>(start_)] = -1;
  stamp_[static_cast<std::size_t>(start_)] = search_;
  open_.emplace_back(heuristic(start.x(), start.y()), start_);
  const auto later = std::greater<std::pair<double, int>>();
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), later);
    const int cur = open_.back().second;
    open_.pop_back();
    const auto ci = static_cast<std::size_t>(cur);
    if (closed_[ci] == search_) continue;  // a stale duplicate
    closed_[ci] = search_;
    if (cur == goal) return true;
    const int x = cur % w, y = cur / w;
    const bool escaping = clearance_[ci] < inflated_ || cells[ci] != Costmap::kFree;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (!geometry_.contains(nx, ny)) continue;
      const std::size_t ni = index(nx, ny);
      if (closed_[ni] == search_ || cells[ni] != Costmap::kFree) continue;
      const double c = clearance_[ni];
      if (c < inflated_ && !(escaping && c > clearance_[ci])) continue;
      const double step = res * (k < 4 ? 1.0 : kSqrt2) * cost_factor(ni);
      const double ng = g_[ci] + step;
      if (stamp_[ni] == search_ && ng >= g_[ni]) continue;
      g_[ni] = ng;
      parent_[ni] = cur;
      stamp_[ni] = search_;
      open_.emplace_back(ng + heuristic(nx, ny), static_cast<int>(ni));
      std::push_heap(open_.begin(), open_.end(), later);
    }
  }
  return goal < 0;
}

std::optional<Path> PathPlanner::plan(const Costmap& map, const Eigen::Vector2i& start,
                                      const Eigen::Vector2i& goal) {
  if (!geometry_.contains(goal.x(), goal.y())) return std::nullopt;
  remember_obstacles(map);
  if (!traversable(map, goal.x(), goal.y()) && goal != start) return std::nullopt;
  if (!search(map, start, geometry_.index(goal.x(), goal.y()))) return std::nullopt;
  return path_to(goal);
}

void PathPlanner::sweep(const Costmap& map, const Eigen::Vector2i& start) {
  remember_obstacles(map);
  search(map, start, -1);
}

double PathPlanner::cost_to(const Eigen::Vector2i& cell) const {
  if (!geometry_.contains(cell.x(), cell.y()) || start_ < 0) return kInf;
  const std::size_t i = index(cell.x(), cell.y());
  return stamp_[i] == search_ ? g_[i] : kInf;
}

std::optional<Path> PathPlanner::path_to(const Eigen::Vector2i& cell) const {
  const double cost = cost_to(cell);
  if (!std::isfinite(cost)) return std::nullopt;
  Path p;
  p.cost = cost;
  const int w = geometry_.width;
  for (int i = geometry_.index(cell.x(), cell.y()); i >= 0;
       i = parent_[static_cast<std::size_t>(i)])
    p.cells.emplace_back(i % w, i / w);
  std::reverse(p.cells.begin(), p.cells.end());
  for (std::size_t k = 1; k < p.cells.size(); ++k) {
    const Eigen::Vector2i d = p.cells[k] - p.cells[k - 1];
    p.length += geometry_.resolution * octile(d.x(), d.y());
  }
  return p;
}

bool PathPlanner::segment_clear(const Costmap& map, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b, double min_clearance,
                                bool allow_unknown) const {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * geometry_.resolution))));
  for (int k = 0; k <= n; ++k) {
    const auto c = geometry_.world_to_cell(a + (b - a) * (static_cast<double>(k) / n));
    if (!c) return false;
    if (clearance(c->x(), c->y()) < min_clearance) return false;
    const std::uint8_t v = map.at(c->x(), c->y());
    if (v == Costmap::kLethal || (!allow_unknown && v != Costmap::kFree)) return false;
  }
  return true;
}

}  // namespace sar::mapping
