#include "engine/mapping/costmap.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <string>

#include "engine/core/error.h"

namespace sar::mapping {
namespace {

/// Frees cell i, journaling it when it was Unknown.
inline void clear_cell(std::uint8_t* cells, std::ptrdiff_t i, std::vector<int>& changes) {
  if (cells[i] == Costmap::kUnknown) changes.push_back(static_cast<int>(i));
  cells[i] = Costmap::kFree;
}

/// Clears the cells a segment crosses, walking the major axis a one cell at a time (the minor
/// axis b moves at most one cell per step). Coordinates are in grid units; the segment runs from
/// (a0, b0) in cell (ia0, ib0) to its end cell (ia1, ib1); sa and sb are the index strides of a
/// and b. Each column is entered in the row where the previous one was left and left in the row
/// its exit boundary lies in: both are cleared (the same cell twice when the row does not change),
/// which is every cell the segment passes through. Row boundaries run in 32.32 fixed point (exact
/// to ~1e-8 cell over a 5 m ray) and are clamped to [ib0, ib1], so rounding cannot leave the
/// segment's cell range or the grid. Cells that were Unknown go to the journal `changes`.
void clear_segment(std::uint8_t* cells, std::vector<int>& changes, std::ptrdiff_t sa,
                   std::ptrdiff_t sb, double a0, double b0, double da, double db, int ia0, int ib0,
                   int ia1, int ib1) {
  const int lo = std::min(ib0, ib1);
  const int hi = std::max(ib0, ib1);
  const int step = ia1 >= ia0 ? 1 : -1;
  const int n = std::abs(ia1 - ia0);
  std::ptrdiff_t col = ia0 * sa;
  int row = ib0;
  if (n > 0) {
    constexpr double kFixedOne = 4294967296.0;  // 2^32
    const double slope = db / da;
    const double first_exit = b0 + slope * (ia0 + (step > 0 ? 1 : 0) - a0);
    std::int64_t b = std::llround(first_exit * kFixedOne);
    const std::int64_t b_step = std::llround(slope * step * kFixedOne);
    const std::ptrdiff_t col_step = step * sa;
    for (int j = 0; j < n; ++j) {
      const int next = std::clamp(static_cast<int>(b >> 32), lo, hi);
      clear_cell(cells, col + row * sb, changes);
      clear_cell(cells, col + next * sb, changes);
      row = next;
      b += b_step;
      col += col_step;
    }
  }
  clear_cell(cells, col + row * sb, changes);
  clear_cell(cells, col + ib1 * sb, changes);
}

}  // namespace

Costmap::Costmap(const Eigen::AlignedBox2d& bounds, double resolution)
    : geometry_(GridGeometry::spanning(bounds, resolution)),
      bounds_(bounds),
      cells_(static_cast<std::size_t>(geometry_.cells()), kUnknown) {}

Costmap::Costmap(const world::World& world, const MappingConfig& config)
    : Costmap(world.bounds, config.resolution) {}

Costmap::Costmap(const Costmap& other)
    : geometry_(other.geometry_),
      bounds_(other.bounds_),
      cells_(other.cells_),
      bearings_(other.bearings_),
      bearing_dirs_(other.bearing_dirs_) {}

Costmap& Costmap::operator=(const Costmap& other) {
  if (this == &other) return *this;
  geometry_ = other.geometry_;
  bounds_ = other.bounds_;
  cells_ = other.cells_;
  bearings_ = other.bearings_;
  bearing_dirs_ = other.bearing_dirs_;
  new_epoch();
  return *this;
}

std::uint64_t Costmap::next_epoch() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

void Costmap::new_epoch() {
  epoch_ = next_epoch();
  changes_.clear();
  version_ = 0;
}

std::uint8_t Costmap::at(int x, int y) const {
  assert(geometry_.contains(x, y));
  return cells_[static_cast<std::size_t>(geometry_.index(x, y))];
}

void Costmap::set(int x, int y, std::uint8_t value) {
  assert(geometry_.contains(x, y));
  assert(value == kFree || value == kLethal || value == kUnknown);
  const int i = geometry_.index(x, y);
  ++version_;
  std::uint8_t& cell = cells_[static_cast<std::size_t>(i)];
  if ((cell == kUnknown) != (value == kUnknown)) {
    if (changes_.size() >= 2 * cells_.size()) new_epoch();  // bounds the journal
    changes_.push_back(value == kUnknown ? ~i : i);
  }
  cell = value;
}

void Costmap::update(const Eigen::Vector2d& origin, double heading,
                     const sensors::LaserScan& scan) {
  assert(scan.ranges.size() == scan.bearings.size());
  assert(std::isfinite(heading));
  marks_.clear();
  ++version_;
  const double inv = 1.0 / geometry_.resolution;
  const double gx = (origin.x() - geometry_.origin.x()) * inv;
  const double gy = (origin.y() - geometry_.origin.y()) * inv;
  if (!(gx >= 0.0 && gy >= 0.0 && gx < geometry_.width && gy < geometry_.height)) return;

  // Beam directions: heading rotates the bearings' unit vectors, cached while the bearings repeat
  // (a camera's bearings never change), so an update needs two products per beam, not a sincos.
  if (scan.bearings != bearings_) {
    bearings_ = scan.bearings;
    bearing_dirs_.resize(bearings_.size());
    for (std::size_t i = 0; i < bearings_.size(); ++i)
      bearing_dirs_[i] = {std::cos(bearings_[i]), std::sin(bearings_[i])};
  }
  const double ch = std::cos(heading);
  const double sh = std::sin(heading);
  const std::size_t n = std::min(scan.ranges.size(), bearing_dirs_.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double r = static_cast<double>(scan.ranges[i]);
    if (std::isnan(r) || r < 0.0) continue;  // -inf: blocked nearer than range_min, unmeasured
    const bool hit = r <= scan.range_max;    // false for +inf
    const double length = (hit ? r : scan.range_max) * inv;
    if (!(length >= 0.0)) continue;
    const Eigen::Vector2d& b = bearing_dirs_[i];
    trace(gx, gy, ch * b.x() - sh * b.y(), sh * b.x() + ch * b.y(), length, hit);
  }
  // Marking after all clearing, as costmap_2d's ObstacleLayer does.
  // The walk cleared every end cell, so marking changes no cell's known-ness.
  for (const int idx : marks_) {
    assert(cells_[static_cast<std::size_t>(idx)] != kUnknown);
    cells_[static_cast<std::size_t>(idx)] = kLethal;
  }
}

void Costmap::trace(double gx, double gy, double dx, double dy, double length, bool hit) {
  const int w = geometry_.width;
  const int h = geometry_.height;
  // Clip the segment to the grid [0, w] x [0, h] (grid units); the origin is inside it.
  double t = length;
  if (dx > 0.0) t = std::min(t, (w - gx) / dx);
  if (dx < 0.0) t = std::min(t, gx / -dx);
  if (dy > 0.0) t = std::min(t, (h - gy) / dy);
  if (dy < 0.0) t = std::min(t, gy / -dy);
  const double ex = gx + dx * t;
  const double ey = gy + dy * t;
  // A hit on or beyond the grid's east or north edge lies in no cell: clear, don't mark.
  if (t < length || !(ex < w && ey < h)) hit = false;

  const int x0 = static_cast<int>(gx);
  const int y0 = static_cast<int>(gy);
  const int x1 = std::clamp(static_cast<int>(std::floor(ex)), 0, w - 1);
  const int y1 = std::clamp(static_cast<int>(std::floor(ey)), 0, h - 1);
  // The walk clears the end cell too; its mark, if any, lands after all of the scan's clearing.
  if (std::abs(dx) >= std::abs(dy))
    clear_segment(cells_.data(), changes_, 1, w, gx, gy, dx, dy, x0, y0, x1, y1);
  else
    clear_segment(cells_.data(), changes_, w, 1, gy, gx, dy, dx, y0, x0, y1, x1);
  if (hit) marks_.push_back(y1 * w + x1);
}

void Costmap::clear_footprint(const Eigen::Vector2d& centre, double radius) {
  if (const auto own = world_to_cell(centre)) set(own->x(), own->y(), kFree);
  if (!(radius > 0.0)) return;
  // A cell wider than the disc's bounding box on each side; the distance test decides.
  const double reach = radius + geometry_.resolution;
  const auto [x_lo, x_hi] = geometry_.columns_between(centre.x() - reach, centre.x() + reach);
  const auto [y_lo, y_hi] = geometry_.rows_between(centre.y() - reach, centre.y() + reach);
  const double r2 = radius * radius;
  for (int y = y_lo; y < y_hi; ++y)
    for (int x = x_lo; x < x_hi; ++x)
      if ((cell_to_world(x, y) - centre).squaredNorm() <= r2) set(x, y, kFree);
}

void Costmap::reset() {
  std::fill(cells_.begin(), cells_.end(), kUnknown);
  new_epoch();
}

void Costmap::assign(std::string_view cells) {
  if (cells.size() != cells_.size())
    throw InputError("costmap: " + std::to_string(cells.size()) + " cells, this map has " +
                     std::to_string(cells_.size()) + " (" + std::to_string(width()) + " x " +
                     std::to_string(height()) + ")");
  for (char c : cells) {  // all checked before any changes
    const auto v = static_cast<std::uint8_t>(c);
    if (v != kFree && v != kLethal && v != kUnknown)
      throw InputError("costmap: cell value " + std::to_string(v) +
                       " is not free (0), lethal (254) or unknown (255)");
  }
  std::copy(cells.begin(), cells.end(), reinterpret_cast<char*>(cells_.data()));
  new_epoch();
}

int Costmap::known_cells() const { return geometry_.cells() - count(kUnknown); }

int Costmap::count(std::uint8_t value) const {
  return static_cast<int>(std::count(cells_.begin(), cells_.end(), value));
}

}  // namespace sar::mapping
