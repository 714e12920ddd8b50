#pragma once
/// Costmap: the exploration cost-map of the paper (§III.IV), a costmap_2d-style grid of Unknown,
/// Free and Lethal cells built from laser scans.
///
/// Ray tracing (costmap_2d's ObstacleLayer, track_unknown_space true, inf_is_valid true):
/// - Each beam is a ray from the scan origin at heading + bearing that clears exactly the cells
///   the segment passes through (a supercover walk, not Bresenham's one cell per column; row
///   boundaries in 32.32 fixed point, exact to ~1e-8 cell). A ray through a cell corner also
///   clears one of the two cells it only touches there.
/// - A finite range r <= range_max clears every crossed cell before the one holding the end point
///   and marks that end cell Lethal. A beam with no return (+inf), or a finite range beyond
///   range_max, clears every crossed cell out to range_max, end cell included, and marks nothing.
///   NaN and -inf ranges are skipped.
/// - Clearing clears whatever it crosses, Lethal cells included: a later ray passing through an
///   earlier mark frees it, as costmap_2d's raytraceFreespace does, so a moved or misread obstacle
///   does not stay in the map for ever. Within one update every beam clears first and then every
///   hit is marked (costmap_2d's updateBounds order), so a beam's mark is never erased by a
///   neighbouring beam of the same scan that grazes past it.
/// - A ray that leaves the grid stops at its edge; its end cell is then only cleared (costmap_2d
///   clips the ray to the map and drops the mark). A scan whose origin is off the grid changes
///   nothing (costmap_2d drops such an observation).
///
/// A too-near beam (-inf, REP 117: blocked nearer than range_min) changes nothing: it must not
/// clear through the obstacle it hit, and its range is not known well enough to mark.
///
/// update() allocates only when a scan's bearings differ from the previous scan's (a camera's never
/// do) or it holds more hits than any scan before: none in steady use. Its cost grows with the
/// beams and their length, never with the map's size.
///
/// The change journal: the map records every cell whose known-ness changes (Unknown to Free or
/// Lethal, or back), in order, so that readers that keep something per cell (the exploration
/// tracker's previous map, the ground truth's coverage count) follow the map in time proportional
/// to the cells that changed instead of a pass over the whole map. Free <-> Lethal changes are not
/// journaled: nothing derived from known-ness sees them. The journal belongs to one epoch: every
/// reset(), assign() or copy starts a new one (a number no other map or epoch of any map has
/// had) with an empty journal; a reader that last looked in another epoch recomputes in full.
/// Between resets each cell enters the journal once per change of known-ness; a journal that
/// outgrows twice the map's cells (a caller that keeps setting cells back to Unknown) is also
/// restarted as a new epoch.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/config/config.h"
#include "engine/mapping/grid_geometry.h"
#include "engine/sensors/laser_scan.h"
#include "engine/world/world.h"

namespace sar::mapping {

/// An occupancy grid spanning the world with costmap_2d's cell values.
class Costmap {
 public:
  /// costmap_2d's FREE_SPACE.
  static constexpr std::uint8_t kFree = 0;
  /// costmap_2d's LETHAL_OBSTACLE.
  static constexpr std::uint8_t kLethal = 254;
  /// costmap_2d's NO_INFORMATION.
  static constexpr std::uint8_t kUnknown = 255;

  /// An all-unknown map spanning bounds (origin bounds.min(), ceil(extent / resolution) cells).
  Costmap(const Eigen::AlignedBox2d& bounds, double resolution);
  /// An all-unknown map spanning the world's bounds at the config's resolution.
  Costmap(const world::World& world, const MappingConfig& config);
  /// A copy of the cells in a new epoch of its own (see the change journal).
  Costmap(const Costmap& other);
  Costmap& operator=(const Costmap& other);
  Costmap(Costmap&&) noexcept = default;
  Costmap& operator=(Costmap&&) noexcept = default;
  ~Costmap() = default;

  /// The cell layout.
  const GridGeometry& geometry() const { return geometry_; }
  /// The box the map was built to span (the world's bounds).
  const Eigen::AlignedBox2d& bounds() const { return bounds_; }
  /// Cells along x.
  int width() const { return geometry_.width; }
  /// Cells along y.
  int height() const { return geometry_.height; }
  /// Cell side, m.
  double resolution() const { return geometry_.resolution; }
  /// The cell holding world point p, or nullopt when p is off the map.
  std::optional<Eigen::Vector2i> world_to_cell(const Eigen::Vector2d& p) const {
    return geometry_.world_to_cell(p);
  }
  /// World position of the centre of cell (x, y).
  Eigen::Vector2d cell_to_world(int x, int y) const { return geometry_.cell_center(x, y); }

  /// Value of cell (x, y), which must be on the map.
  std::uint8_t at(int x, int y) const;
  /// Sets cell (x, y), which must be on the map, to kFree, kLethal or kUnknown.
  void set(int x, int y, std::uint8_t value);

  /// Ray-traces one scan taken at origin (the optical centre) facing heading (radians, world).
  void update(const Eigen::Vector2d& origin, double heading, const sensors::LaserScan& scan);
  /// Frees the robot's footprint: every cell whose centre is within radius of centre, and the cell
  /// holding centre itself.
  void clear_footprint(const Eigen::Vector2d& centre, double radius);
  /// Makes every cell unknown again (a new episode).
  void reset();
  /// Replaces every cell with cells (as data() gives them, width() * height() bytes); throws
  /// sar::Error for another size or a value that is not kFree, kLethal or kUnknown.
  void assign(std::string_view cells);

  /// The change journal's epoch: unique to this map between two resets (see the class comment).
  std::uint64_t epoch() const { return epoch_; }
  /// The known-ness changes of this epoch, oldest first: index (y * width + x) of a cell that
  /// became known (Free or Lethal), ~index (negative) of one that became Unknown.
  const std::vector<int>& changes() const { return changes_; }
  /// Counts the calls that may have changed a cell in this epoch (update, set, clear_footprint):
  /// a reader that saw the same epoch and version saw the same cells.
  std::uint64_t version() const { return version_; }

  /// Cells that are Free or Lethal (a full pass over the map, a few µs).
  int known_cells() const;
  /// Cells holding value (a full pass over the map).
  int count(std::uint8_t value) const;
  /// The cells, row-major from the south-west corner (width() * height() bytes), for display.
  const std::uint8_t* data() const { return cells_.data(); }
  /// The same cells as bytes, what assign() takes back.
  std::string_view cells() const {
    return {reinterpret_cast<const char*>(cells_.data()), cells_.size()};
  }

 private:
  /// Clears the cells of one beam from the origin (grid units) and records its hit in marks_.
  void trace(double gx, double gy, double dx, double dy, double length, bool hit);
  /// Starts a new epoch with an empty journal.
  void new_epoch();

  static std::uint64_t next_epoch();

  GridGeometry geometry_;
  Eigen::AlignedBox2d bounds_;
  std::vector<std::uint8_t> cells_;
  std::vector<int> marks_;        // hit cells of the update in progress, marked after all clearing
  std::vector<double> bearings_;  // the bearings bearing_dirs_ were made from
  std::vector<Eigen::Vector2d> bearing_dirs_;  // (cos, sin) of each bearing
  std::uint64_t epoch_ = next_epoch();
  std::vector<int> changes_;  // the journal of this epoch
  std::uint64_t version_ = 0;
};

}  // namespace sar::mapping
