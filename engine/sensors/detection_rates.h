#pragma once
/// DetectionRates: the rendered AprilTag detector's measured detection rate against distance and
/// viewing angle, per camera level (kinect.rgb.level) and motion of the base — the table
/// `sar calibrate detector` writes (assets/calibration/detector_rates.csv) and the geometric
/// backend draws its detections from, so that geometric training sees the misses the rendered
/// camera would cause.
///
/// CSV columns: level, motion (still, forward, turn), distance_m, angle_deg (between the tag's
/// normal and the direction to the camera), tag_size_m (the printed size calibrated), trials,
/// detected, rate. The grid of distances and angles is the same for every (level, motion).

#include <string>
#include <vector>

#include "engine/sensors/sensor_frame.h"

namespace sar::sensors {

/// The motion classes of the table.
enum class MotionKind { Still, Forward, Turn };
/// Turn when the yaw rate is at least 0.2 rad/s, else forward from 0.05 m/s, else still.
MotionKind motion_kind(const Motion& motion);
/// "still", "forward", "turn".
const char* motion_kind_name(MotionKind kind);

/// One measured cell.
struct RateCell {
  std::string level;
  MotionKind motion = MotionKind::Still;
  double distance = 0.0;   ///< m
  double angle_deg = 0.0;  ///< deg
  int trials = 0;
  int detected = 0;
  double rate() const { return trials > 0 ? static_cast<double>(detected) / trials : 0.0; }
};

/// A measured table; every (level, motion) covers the same grid.
class DetectionRates {
 public:
  /// Builds from cells (any order) of tags of printed size tag_size; throws sar::InputError when
  /// the grid is not complete.
  DetectionRates(std::vector<RateCell> cells, double tag_size, const std::string& source = "");
  /// Parses the CSV; throws sar::InputError with file:line for what is wrong.
  static DetectionRates parse(const std::string& text, const std::string& source);
  /// Reads and parses a file.
  static DetectionRates load(const std::string& path);
  /// The CSV.
  std::string to_csv() const;

  /// True when the table measured this level.
  bool has_level(const std::string& level) const;
  /// The rate for a tag of printed size `size` at `distance` m and `angle` rad, bilinear over
  /// the grid (distance scaled to the calibrated size, both clamped to the grid's span).
  double rate(const std::string& level, MotionKind motion, double distance, double angle,
              double size) const;

  const std::vector<RateCell>& cells() const { return cells_; }
  const std::vector<double>& distances() const { return distances_; }
  const std::vector<double>& angles_deg() const { return angles_; }
  double tag_size() const { return tag_size_; }
  const std::string& source() const { return source_; }

 private:
  /// The cell at (level index, motion, i, j).
  const RateCell& at(std::size_t level, MotionKind motion, std::size_t i, std::size_t j) const;

  std::vector<RateCell> cells_;  ///< sorted by level (as found), motion, distance, angle
  std::vector<std::string> levels_;
  std::vector<double> distances_, angles_;
  double tag_size_;
  std::string source_;
};

}  // namespace sar::sensors
