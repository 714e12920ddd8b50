#pragma once
/// DetectionFaults: what goes wrong in tag detection beyond what the camera sees, applied to the
/// tags of each frame by both sensor backends (config section `detection`), and the remedy that
/// waits for a pair to persist. Seeded and counter-based: a frame's faults depend only on the
/// seed, the frame's number and the detections, so a checkpoint saves a few integers.
///
/// In order, per frame:
/// 1. dropout: outside a dropout, one starts with probability dropout_rate and lasts
///    dropout_frames frames (this one included); nothing is detected in them;
/// 2. misses: each detection is dropped with probability miss_rate;
/// 3. misclassification: each remaining detection is, with probability misclassification_rate,
///    reported as another tag of the world (uniformly), at the same place;
/// 4. false positive: with probability false_positive_rate the frame gains one detection at a
///    uniform image position and a distance uniform in [1 m, 5 m]: a world tag's id
///    (false_positive_ids "world") or any of tag36h11's 587 ids ("any"; one that is not a world
///    tag is dropped, as the detector drops it);
/// 5. pairs: frame.pairs are the pairs with both tags among the detections, frame.genuine_pairs
///    those of them whose two detections are both genuine (a tag really there, reported by its
///    own id); with confirm_frames N > 1 a pair is kept only in the N-th consecutive frame that
///    shows it, and after.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/config/config.h"
#include "engine/sensors/camera_model.h"
#include "engine/sensors/sensor_frame.h"
#include "engine/world/world.h"

namespace sar::sensors {

/// What the faults did, for tests and reports.
struct FaultCounts {
  long frames = 0;           ///< frames processed
  long eligible = 0;         ///< frames that began outside a dropout
  long dropouts = 0;         ///< dropouts started
  long dropout_frames = 0;   ///< frames inside a dropout (the starting one included)
  long detections = 0;       ///< detections that reached step 2
  long missed = 0;           ///< dropped in step 2
  long classified = 0;       ///< detections that reached step 3
  long misclassified = 0;    ///< relabelled in step 3
  long false_positives = 0;  ///< drawn in step 4 (before an "any" id is dropped)
  long false_kept = 0;       ///< of them, world ids kept
  long pairs_held_back = 0;  ///< pair sightings step 5 withheld while confirming
};

/// The fault model of one backend; the world must outlive it.
class DetectionFaults {
 public:
  DetectionFaults(const DetectionConfig& config, const world::World& world,
                  const CameraModel& camera, std::uint64_t seed);

  /// True when some fault or the confirmation is on; off, finish() only computes the pairs.
  bool active() const { return active_; }
  /// Applies the faults to frame.tags (ascending id on return) and computes frame.pairs and
  /// frame.genuine_pairs.
  void finish(SensorFrame& frame);

  const FaultCounts& counts() const { return counts_; }
  /// The random state (the stream's key, frame counter, dropout left, confirmation streaks) as
  /// one line; the key makes a resume under another seed continue the saved faults.
  std::string state() const;
  /// Continues from state(); throws sar::InputError when it is not one of this world's.
  void restore(const std::string& state);

 private:
  /// A uniform in [0, 1) for draw k of frame n.
  double uniform(std::uint64_t n, std::uint64_t k) const;

  DetectionConfig config_;
  const world::World* world_;
  CameraModel camera_;
  std::uint64_t seed_;
  bool active_;
  std::uint64_t frame_ = 0;
  int dropout_left_ = 0;     ///< frames of the current dropout still to come
  std::vector<int> streak_;  ///< per pair: consecutive frames that showed it
  FaultCounts counts_;
};

/// Both backends' random state in one string: the Kinect noise's (as before, "" when off),
/// then one "name state" line per other stream that is on.
struct SensorStreams {
  std::string noise;
  std::string camera;  ///< CameraEffects::state(), "" when off
  std::string faults;  ///< DetectionFaults::state(), "" when off

  std::string join() const;
  /// Splits join() output; throws sar::InputError on a line it does not know.
  static SensorStreams split(const std::string& text);
};

}  // namespace sar::sensors
