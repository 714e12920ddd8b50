#pragma once
/// SensorFrame and Sensors: what one Kinect frame yields (scan, tags, pairs), and the two
/// backends that produce it — rendered (OpenGL + apriltag) and geometric (ray casting).

#include <array>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/pose2.h"
#include "engine/sensors/laser_scan.h"
#include "engine/sensors/tag_detector.h"

namespace sar::sensors {

/// The sensing results of one Kinect frame.
struct SensorFrame {
  Pose2 pose;                      ///< base pose the frame was taken from
  LaserScan scan;                  ///< depth -> scan
  std::vector<TagDetection> tags;  ///< world tags seen, ascending id
  std::vector<int> pairs;          ///< pairs with both tags in this frame, ascending
};

/// A sensor backend. Implementations reuse the frame's buffers between calls.
///
/// Besides capture(), frames can be taken in two halves so that a backend works on one while its
/// caller goes on (the rendered backend lets llvmpipe draw frame k + 1 while the detector reads
/// frame k, and while Simbody runs): submit() starts a frame, collect() finishes the oldest frame
/// submitted and not yet collected, in submission order. At most kMaxPending frames may be
/// pending; capture() needs none. The results are those capture() gives at the same poses.
class Sensors {
 public:
  /// Frames that may be submitted and not yet collected.
  static constexpr int kMaxPending = 2;

  virtual ~Sensors() = default;
  /// Senses from a base at pose into frame (with no frame pending).
  virtual void capture(const Pose2& pose, SensorFrame& frame) = 0;
  /// "rendered" or "geometric".
  virtual const char* name() const = 0;

  /// The state of the backend's random streams (the Kinect noise), for a checkpoint taken between
  /// steps; "" when it has none.
  virtual std::string random_state() const { return {}; }
  /// Continues from random_state(); throws sar::Error when it does not fit this backend.
  virtual void restore_random_state(const std::string& state) {
    if (!state.empty())
      throw InputError("sensors: a random state was saved, but this backend has none");
  }

  /// Starts a frame from a base at pose. By default it only remembers the pose.
  virtual void submit(const Pose2& pose) {
    queued_[static_cast<std::size_t>((first_ + pending_) % kMaxPending)] = pose;
    ++pending_;
  }
  /// Finishes the oldest pending frame into frame. By default: capture() at its pose.
  virtual void collect(SensorFrame& frame) {
    const Pose2 pose = queued_[static_cast<std::size_t>(first_)];
    first_ = (first_ + 1) % kMaxPending;
    --pending_;
    capture(pose, frame);
  }

 private:
  std::array<Pose2, kMaxPending> queued_{};
  int first_ = 0;
  int pending_ = 0;
};

}  // namespace sar::sensors
