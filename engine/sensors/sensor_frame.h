#pragma once
/// SensorFrame and Sensors: what one Kinect frame yields (scan, tags, pairs), and the two
/// backends that produce it — rendered (OpenGL + apriltag) and geometric (ray casting).

#include <string>
#include <vector>

#include "engine/core/pose2.h"
#include "engine/sensors/laser_scan.h"
#include "engine/sensors/tag_detector.h"

namespace sar::sensors {

/// The sensing results of one Kinect frame.
struct SensorFrame {
  Pose2 pose;                        ///< base pose the frame was taken from
  LaserScan scan;                    ///< depth -> scan
  std::vector<TagDetection> tags;    ///< world tags seen, ascending id
  std::vector<int> pairs;            ///< pairs with both tags in this frame, ascending
};

/// A sensor backend. Implementations reuse the frame's buffers between calls.
class Sensors {
 public:
  virtual ~Sensors() = default;
  /// Senses from a base at pose into frame.
  virtual void capture(const Pose2& pose, SensorFrame& frame) = 0;
  /// "rendered" or "geometric".
  virtual const char* name() const = 0;
};

}  // namespace sar::sensors
