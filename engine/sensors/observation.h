#pragma once
/// Observation: what the learner sees after a step — where the base ended, the bumpers pressed
/// during the step, the last frame's scan and its sector means, and the tags and pairs of every
/// frame the step took.

#include <algorithm>
#include <limits>
#include <vector>

#include "engine/core/pose2.h"
#include "engine/sensors/laser_scan.h"
#include "engine/sensors/tag_detector.h"
#include "engine/sim/bumps.h"

namespace sar::sensors {

/// The observation of one step (or of an episode's first frame).
struct Observation {
  Pose2 pose;                      ///< base pose at the end of the step
  sim::Bumps bumps;                ///< arcs pressed during the step
  LaserScan scan;                  ///< the last frame's scan
  std::vector<double> sectors;     ///< its sector means (config.scan.sectors)
  std::vector<TagDetection> tags;  ///< tags seen in any frame of the step (latest sighting)
  std::vector<int> pairs;          ///< pairs with both tags in one frame, ascending
  /// Those pairs that one frame showed with both detections genuine (no detection fault made
  /// them up), ascending; equal to pairs without detection faults.
  std::vector<int> genuine_pairs;
  int frames = 0;  ///< Kinect frames taken during the step
};

/// The pair the victim classifier judges in obs: the nearest pair in view (both tags in one
/// frame), by the nearer of its two tags; -1 when no pair is in view.
inline int nearest_pair(const Observation& obs) {
  int best = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (const TagDetection& t : obs.tags) {
    if (t.pair < 0 || t.distance >= nearest) continue;
    if (!std::binary_search(obs.pairs.begin(), obs.pairs.end(), t.pair)) continue;
    nearest = t.distance;
    best = t.pair;
  }
  if (best < 0 && !obs.pairs.empty()) best = obs.pairs.front();  // tags without a distance
  return best;
}

}  // namespace sar::sensors
