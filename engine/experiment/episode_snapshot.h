#pragma once
/// EpisodeSnapshot: an episode in progress, between two steps, in the form a checkpoint carries
/// (a checkpoint's `episode state` field). With the learner and the action generator,
/// saved beside it, a training run continues step for step as if it had never stopped.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/mapping/exploration_tracker.h"
#include "engine/sensors/observation.h"
#include "engine/sim/robot.h"

namespace sar::experiment {

/// What EpisodeRunner needs to go on with an episode (everything else it holds is derived from
/// these: the state vector, the coverage, the exploration tracker's memory).
struct EpisodeSnapshot {
  std::uint32_t episode = 0;         ///< the episode's number, from 1
  std::string sensors;               ///< the backend that sensed it ("geometric", "rendered")
  sim::RobotState robot;             ///< Simbody state, drive command, integrator step
  std::string noise;                 ///< Sensors::random_state(), "" without Kinect noise
  std::string cells;                 ///< the cost-map's cells (Costmap::data())
  mapping::ExplorationStep grid;     ///< the exploration grid after the last step
  std::vector<int> discovered;       ///< valid pairs discovered this episode, in order
  sensors::Observation observation;  ///< what the last step observed
  std::uint64_t steps = 0;           ///< steps taken in the episode so far
  std::string searched;              ///< the searched area's cells, "" when the policy keeps none
  std::string policy;                ///< the policy's memory (Policy::episode_memory), or ""
};

/// The snapshot's bytes. Field order: u32 episode; str sensors; robot q[3], u[3], time, drive
/// command t0, t1, v0, v1, omega0, omega1, step size (f64 each); str noise; str cells; grid
/// exploring[8], sensing[16], the two unknown areas and the two deltas (f64); [i32] discovered; the
/// observation (pose x, y, yaw; u8 bumper bits; scan angle_min, angle_max, angle_increment,
/// range_min, range_max; [f32] ranges; [f64] bearings; [f64] sectors; u64 tag count and each tag's
/// fields; [i32] pairs; i32 frames); u64 steps; str searched; str policy. Every float and double
/// is stored as its bits, so any bytes that decode encode back to themselves.
std::string encode_episode(const EpisodeSnapshot& snapshot);
/// Parses encode_episode's bytes; throws sar::Error "<where>: corrupt episode: ..." for bytes that
/// cannot be a snapshot (overruns, trailing bytes, a tag role or bumper bits out of range, ranges
/// and bearings of different lengths, a non-finite pose, a negative count). Whether it fits a
/// world, config and policy is EpisodeRunner::restore's check.
EpisodeSnapshot decode_episode(const std::string& bytes, const std::string& where);

}  // namespace sar::experiment
