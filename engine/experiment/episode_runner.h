#pragma once
/// EpisodeRunner: one step of the loop for one agent, in stages — the policy chooses, Simbody
/// executes the action while the Kinect senses, the frames update the cost-map, the exploration
/// grid and the state are encoded, the pairs in view are tallied, the reward is computed and the
/// policy learns — and the episode's bookkeeping (coverage, pairs found).
/// docs/architecture.md §4 walks through the stages.

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/agents/policy.h"
#include "engine/config/config.h"
#include "engine/experiment/episode_snapshot.h"
#include "engine/experiment/frontier_cue.h"
#include "engine/experiment/reward_model.h"
#include "engine/experiment/state_encoder.h"
#include "engine/experiment/step_sensing.h"
#include "engine/experiment/victim_tally.h"
#include "engine/mapping/costmap.h"
#include "engine/mapping/exploration_tracker.h"
#include "engine/mapping/ground_truth.h"
#include "engine/sensors/camera_model.h"
#include "engine/sensors/observation.h"
#include "engine/sim/robot.h"

namespace sar::experiment {

/// Everything the per-step log records.
struct StepRecord {
  long step = 0;          ///< global step number, from 1
  int episode = 0;        ///< from 1
  agents::Choice choice;  ///< what the policy chose, and what it computed to choose it
  double tau = 0.0;       ///< the temperature the runner was given
  Reward reward;
  double coverage = 0.0;           ///< after the step
  int pairs_found = 0;             ///< valid pairs found so far this episode
  std::vector<int> pairs_in_view;  ///< pairs with both tags in one frame of the step
  std::vector<int> genuine_pairs;  ///< those of them no detection fault made up
  int judged_pair = -1;  ///< the one the classifier judged (sensors::nearest_pair), -1 none
  /// The victim classifier's output on the state after the step, when pairs were in view and
  /// the policy has a classifier (what VictimTally judged those sightings by).
  std::optional<double> sighting_output;
  Pose2 pose;                         ///< after the step
  sim::Bumps bumps;                   ///< during the step
  int frames = 0;                     ///< Kinect frames taken
  double sim_seconds = 0.0;           ///< simulated time the action took (0 for a physics reset)
  bool exploration_complete = false;  ///< coverage reached episode.coverage_complete
  /// The physics diverged during the action (physics_warning says how): the step was dropped, not
  /// learned from, and a new episode started; the fields after `tau` describe that new episode.
  bool physics_reset = false;
  std::string physics_warning;
};

/// The warning for a step whose physics diverged: "step N: <why>; episode E starts over at the
/// start pose (K physics resets so far)".
std::string physics_reset_message(const StepRecord& r, int resets_so_far);

/// Leaves out (NaN) the returns of scan that graze the face they hit — a beam within 30° of the
/// face's direction, estimated from the returns on either side — so that the searched area does
/// not count as searched a face no tag on which would be decoded from there.
void drop_grazing_returns(sensors::LaserScan& scan);

/// Called with every Kinect frame once it has updated the cost-map (displays, benchmarks).
using FrameObserver = std::function<void(const sensors::SensorFrame&)>;

/// Runs steps of one policy in one world. The world, sensors and policy must outlive it.
class EpisodeRunner {
 public:
  EpisodeRunner(const world::World& world, const Config& config, sensors::Sensors& sensors,
                agents::Policy& policy, std::uint64_t seed);
  ~EpisodeRunner();

  /// Starts a new episode: fresh map, the robot at the world's start, a first observation.
  void reset_episode();
  /// One step at temperature tau; `step` numbers the record. A step whose physics diverges is a
  /// warning and an episode reset: see StepRecord::physics_reset.
  StepRecord step(long step, double tau);
  /// What the policy makes of the current state at temperature tau, without choosing.
  agents::Choice assess(double tau);
  /// Every frame from now on, once mapped, also goes to observer (empty: none).
  void observe_frames(FrameObserver observer) { observer_ = std::move(observer); }
  /// Steps whose physics diverged since construction.
  int physics_resets() const { return physics_resets_; }

  double coverage() const { return coverage_; }
  /// Valid pairs found this episode (VictimTally's rule).
  int pairs_found() const { return victims_.pairs_found(); }
  int episode() const { return episode_; }
  /// Steps taken in this episode (a physics reset starts a new one; restore() counts from 0).
  long episode_steps() const { return episode_steps_; }
  /// The frontier cue's last reading (learning.frontier_cue; not found otherwise).
  const CueReading& cue() const { return cue_reading_; }
  bool exploration_complete() const { return coverage_ >= config_.episode.coverage_complete; }
  bool all_pairs_found() const { return victims_.all_found(); }
  /// This episode's pairs: found, sighted, confirmed; the first observation counts as step 0.
  const VictimTally& victims() const { return victims_; }
  const mapping::Costmap& costmap() const { return costmap_; }
  /// The searched area: what the scans saw within the policy's search_range() (nullptr when the
  /// policy asks for none). Free cells were seen within range, Lethal ones are obstacle faces
  /// seen within it, Unknown ones were not seen from that near.
  const mapping::Costmap* searched() const { return searched_ ? &*searched_ : nullptr; }
  const mapping::GroundTruth& ground_truth() const { return ground_truth_; }
  const sensors::Observation& observation() const { return obs_; }
  const Eigen::VectorXd& state() const { return state_; }
  const mapping::ExplorationStep& exploration() const { return grid_; }
  /// The frames of the last step (or of the episode's first observation).
  std::span<const sensors::SensorFrame> frames() const { return sensing_.frames(); }
  const agents::Policy& policy() const { return policy_; }
  const world::World& world() const { return world_; }
  const Config& config() const { return config_; }
  sim::Robot& robot() { return robot_; }
  std::mt19937_64& rng() { return rng_; }

  /// The episode in progress, between steps (see EpisodeSnapshot), with the searched area and
  /// the policy's memory of it.
  EpisodeSnapshot snapshot() const;
  /// Continues a snapshot() instead of starting with reset_episode(); one sensed by another
  /// backend is accepted (the caller may say so: the run then differs). Throws sar::InputError
  /// naming `where` when it does not fit this world and config (map size, pair indices, scan
  /// sectors, a pose off the map, a non-finite robot state, noise on one side only, a searched
  /// area or policy memory this policy cannot continue); nothing changes then. A snapshot without
  /// the policy's memory (an older checkpoint's) starts the policy's episode afresh.
  void restore(const EpisodeSnapshot& snapshot, const std::string& where);

 private:
  /// Stage 3, per frame: a frame updates the cost-map (called as each frame is collected, so
  /// that it overlaps the rendering of the next one).
  void map_frame(const sensors::SensorFrame& frame);
  /// Stage 3, after the action: the robot's footprint is cleared, the coverage measured, and the
  /// step's frames go to the observer.
  void finish_map();
  /// Stage 4: the state of obs and grid on the current map (with the frontier cue when the config
  /// asks for it).
  void encode(const sensors::Observation& obs, const mapping::ExplorationStep& grid,
              Eigen::VectorXd& state);
  /// Stage 5's result: the valid pairs found for the first time, the pair the classifier judged
  /// (-1 none) and its output (none when no pair was in view or the policy has no classifier).
  struct Sighting {
    int new_pairs = 0;
    int judged = -1;
    std::optional<double> output;
  };
  /// Stage 5: the pairs in view of obs in `state` go to the tally, with the classifier's output
  /// on the judged pair when pairs are in view.
  Sighting tally_pairs(long step, const sensors::Observation& obs, const Eigen::VectorXd& state);
  StepRecord record(long step, double tau, agents::Choice choice, const Reward& reward,
                    double sim_seconds) const;

  const world::World& world_;
  const Config& config_;
  sensors::CameraModel camera_;
  sim::Robot robot_;
  StepSensing sensing_;
  agents::Policy& policy_;
  mapping::Costmap costmap_;
  std::optional<mapping::Costmap> searched_;  // policy_.search_range() > 0 only
  sensors::LaserScan search_scan_;            // a frame's scan limited to the search range
  mapping::GroundTruth ground_truth_;
  mapping::ExplorationTracker tracker_;
  StateEncoder encoder_;
  std::optional<FrontierCue> cue_;  // learning.frontier_cue only
  RewardModel rewards_;
  std::mt19937_64 rng_;
  FrameObserver observer_;

  sensors::Observation obs_, next_obs_;
  Eigen::VectorXd state_, next_state_;
  mapping::ExplorationStep grid_;
  VictimTally victims_;
  double coverage_ = 0.0;
  CueReading cue_reading_;
  int episode_ = 0;
  long episode_steps_ = 0;
  int physics_resets_ = 0;
};

}  // namespace sar::experiment
