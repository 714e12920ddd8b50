#pragma once
/// LaserScan: a planar scan made from Kinect depth the way depthimage_to_laserscan does it.

#include <vector>

#include "engine/config/config.h"
#include "engine/sensors/camera_model.h"
#include "engine/sensors/rgbd_source.h"

namespace sar::sensors {

/// sensor_msgs/LaserScan in the camera's horizontal plane: index 0 is the rightmost beam
/// (angle_min < 0), one beam per image column. Ranges follow REP 117: a finite range lies in
/// [range_min, range_max]; +inf = no return within range_max; -inf = the surface is nearer than
/// range_min (the Kinect's blind zone), so the beam is blocked but its range is not measured.
struct LaserScan {
  double angle_min = 0.0;        ///< rad, bearing of ranges[0] (the image's right edge)
  double angle_max = 0.0;        ///< rad, bearing of the last beam (the left edge)
  double angle_increment = 0.0;  ///< rad, (angle_max - angle_min) / (n - 1), as ROS reports it
  double range_min = 0.0;        ///< m
  double range_max = 0.0;        ///< m
  std::vector<float> ranges;     ///< m
  std::vector<double> bearings;  ///< rad, the exact bearing of each beam, -atan((u - cx) / fx)
};

/// Beam geometry shared by the rendered and the geometric scan of one camera.
class ScanGeometry {
 public:
  /// Bearings of the camera's columns; ranges limits from the scan config.
  ScanGeometry(const CameraModel& camera, const ScanConfig& scan);

  /// A scan with the metadata filled and every range +inf.
  void init(LaserScan& scan) const;
  /// Image column of beam i (beam 0 = rightmost column).
  int column(int i) const { return width_ - 1 - i; }
  /// Number of beams.
  int beams() const { return width_; }
  /// First image row of the scan band and its height (depthimage_to_laserscan's offset).
  int first_row() const { return first_row_; }
  int rows() const { return rows_; }

  /// Fills scan from depth: per column the smallest sqrt(x^2 + z^2) over the band's rows that lies
  /// in [range_min, range_max]; with no valid value, -inf when a row of the column is too near
  /// (depth -inf, or a range below range_min), else +inf.
  void from_depth(const RgbdFrame& frame, LaserScan& scan) const;

 private:
  const CameraModel camera_;
  const ScanConfig config_;
  int width_;
  int first_row_;
  int rows_;
  std::vector<double> bearings_;
};

/// Mean range in each of `sectors` equal angular sectors spanning the beams' bearings, right to
/// left: finite ranges count as they are, too-near beams (-inf) as range_min, beams with no
/// return (+inf, NaN) not at all; a sector with no beam that counts reads range_max.
///
/// Counting blind-zone beams as range_min is what lets the learner tell a wall in front of the
/// bumper from open space: with them dropped, both read range_max (docs/architecture.md §11).
void sector_means(const LaserScan& scan, int sectors, std::vector<double>& out);

}  // namespace sar::sensors
