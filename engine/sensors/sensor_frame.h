#pragma once
/// SensorFrame and Sensors: what one Kinect frame yields (scan, tags, pairs), and the two
/// backends that produce it — rendered (OpenGL + apriltag) and geometric (ray casting).

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/pose2.h"
#include "engine/sensors/laser_scan.h"
#include "engine/sensors/tag_detector.h"

namespace sar::sensors {

/// How the base moves while a frame is exposed (its own frame): what blurs a rendered image and
/// what the geometric backend's measured detection rates are looked up by.
struct Motion {
  double forward = 0.0;   ///< m/s
  double yaw_rate = 0.0;  ///< rad/s, left positive
};

/// The sensing results of one Kinect frame.
struct SensorFrame {
  Pose2 pose;                      ///< base pose the frame was taken from
  LaserScan scan;                  ///< depth -> scan
  std::vector<TagDetection> tags;  ///< world tags seen, ascending id
  std::vector<int> pairs;          ///< pairs with both tags in this frame, ascending
  /// Those of pairs whose two detections are genuine (detection_faults.h); equal to pairs
  /// without detection faults.
  std::vector<int> genuine_pairs;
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

  /// The base's motion for the frames submitted or captured from now on (at rest until set).
  void set_motion(const Motion& motion) { motion_ = motion; }
  /// The motion set last.
  const Motion& motion() const { return motion_; }

  /// Starts a frame from a base at pose. By default it only remembers the pose and the motion.
  virtual void submit(const Pose2& pose) {
    queued_[static_cast<std::size_t>((first_ + pending_) % kMaxPending)] = {pose, motion_};
    ++pending_;
  }
  /// Finishes the oldest pending frame into frame. By default: capture() at its pose, with the
  /// motion it was submitted with.
  virtual void collect(SensorFrame& frame) {
    const auto [pose, motion] = queued_[static_cast<std::size_t>(first_)];
    first_ = (first_ + 1) % kMaxPending;
    --pending_;
    const Motion now = motion_;
    motion_ = motion;
    capture(pose, frame);
    motion_ = now;
  }

 private:
  Motion motion_;
  std::array<std::pair<Pose2, Motion>, kMaxPending> queued_{};
  int first_ = 0;
  int pending_ = 0;
};

}  // namespace sar::sensors
