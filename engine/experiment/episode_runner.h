#pragma once
/// EpisodeRunner: the whole loop of DESIGN.md §1 for one agent — choose, act in Simbody, sense,
/// map, encode, reward, learn — and the episode bookkeeping (coverage, victims discovered).

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/agents/policy.h"
#include "engine/config/config.h"
#include "engine/experiment/episode_snapshot.h"
#include "engine/experiment/reward_model.h"
#include "engine/experiment/state_encoder.h"
#include "engine/experiment/step_sensing.h"
#include "engine/mapping/costmap.h"
#include "engine/mapping/exploration_tracker.h"
#include "engine/mapping/ground_truth.h"
#include "engine/sensors/camera_model.h"
#include "engine/sim/robot.h"

namespace sar::experiment {

/// Everything the per-step log records.
struct StepRecord {
  long step = 0;          ///< global step number, from 1
  int episode = 0;        ///< from 1
  sim::Action action = sim::Action::Forward;
  double tau = 0.0;
  Reward reward;
  double q = 0.0;             ///< the chosen action's value
  double victim_output = 0.0;
  double coverage = 0.0;      ///< after the step
  int victims = 0;            ///< valid pairs discovered so far this episode
  Pose2 pose;                 ///< after the step
  sim::Bumps bumps;           ///< during the step
  int frames = 0;             ///< Kinect frames taken
  bool exploration_complete = false;  ///< coverage reached episode.coverage_complete
  /// The physics diverged during the action (physics_warning says how): the step was dropped, not
  /// learned from, and a new episode started; the fields after `tau` describe that new episode.
  bool physics_reset = false;
  std::string physics_warning;
};

/// The warning for a step whose physics diverged: "step N: <why>; episode E starts over at the
/// start pose (K physics resets so far)".
std::string physics_reset_message(const StepRecord& r, int resets_so_far);

/// Runs steps of one policy in one world. The world, sensors and policy must outlive it.
class EpisodeRunner {
 public:
  EpisodeRunner(const world::World& world, const Config& config, sensors::Sensors& sensors,
                agents::Policy& policy, std::uint64_t seed);
  ~EpisodeRunner();

  /// Starts a new episode: fresh map, the robot at the world's start, a first observation.
  void reset_episode();
  /// One step at temperature tau; `step` numbers the record. A step whose physics diverges is a
  /// warning and an episode reset (STYLE.md habit 10): see StepRecord::physics_reset.
  StepRecord step(long step, double tau, const FrameCallback& on_frame = {});
  /// Steps whose physics diverged since construction.
  int physics_resets() const { return physics_resets_; }

  double coverage() const { return coverage_; }
  int victims() const { return static_cast<int>(discovered_.size()); }
  int episode() const { return episode_; }
  bool exploration_complete() const { return coverage_ >= config_.episode.coverage_complete; }
  bool all_victims_found() const { return victims() >= world_.valid_pair_count(); }
  const mapping::Costmap& costmap() const { return costmap_; }
  const mapping::GroundTruth& ground_truth() const { return ground_truth_; }
  const Observation& observation() const { return obs_; }
  const Eigen::VectorXd& state() const { return state_; }
  const mapping::ExplorationStep& exploration() const { return grid_; }
  sim::Robot& robot() { return robot_; }
  std::mt19937_64& rng() { return rng_; }
  /// Valid pairs discovered this episode, in order of discovery.
  const std::vector<int>& discovered() const { return discovered_; }

  /// The episode in progress, between steps (see EpisodeSnapshot). The policy's own episode
  /// memory is not in it: the learners (rl, tabular) have none.
  EpisodeSnapshot snapshot() const;
  /// Continues a snapshot() instead of starting with reset_episode(); one sensed by another
  /// backend is accepted (the caller may say so: the run then differs). Throws sar::Error naming
  /// `where` when it does not fit this world and config (map size, pair indices, scan sectors, a
  /// pose off the map, a non-finite robot state, noise on one side only); nothing changes then.
  void restore(const EpisodeSnapshot& snapshot, const std::string& where);

 private:
  void map_frame(const sensors::SensorFrame& frame);
  void after_sensing();
  StepRecord record(long step, double tau, const agents::Choice& choice, const Reward& reward) const;

  const world::World& world_;
  const Config& config_;
  sensors::CameraModel camera_;
  sim::Robot robot_;
  StepSensing sensing_;
  agents::Policy& policy_;
  mapping::Costmap costmap_;
  mapping::GroundTruth ground_truth_;
  mapping::ExplorationTracker tracker_;
  StateEncoder encoder_;
  RewardModel rewards_;
  std::mt19937_64 rng_;

  Observation obs_, next_obs_;
  Eigen::VectorXd state_, next_state_;
  mapping::ExplorationStep grid_;
  std::vector<int> discovered_;
  double coverage_ = 0.0;
  int episode_ = 0;
  int physics_resets_ = 0;
};

}  // namespace sar::experiment
