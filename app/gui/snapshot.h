#pragma once
/// Snapshot: a plain copy of everything the panels draw, made by the worker between two steps.
/// The UI never touches the simulation; it reads the latest Snapshot (see SnapshotBuffer).

#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/gui/modes.h"
#include "engine/agents/policy.h"
#include "engine/agents/searcher_policy.h"
#include "engine/experiment/episode_runner.h"
#include "engine/mapping/exploration_tracker.h"
#include "engine/mapping/grid_geometry.h"
#include "engine/sensors/observation.h"
#include "engine/sensors/rgbd_source.h"
#include "engine/sensors/tag_detector.h"

namespace sar::gui {

/// The policy's last decision (its Choice: values, probabilities, the output chosen), or before
/// the first step of an episode what it makes of the current state (choice.output -1).
struct Decision {
  bool tabular = false;  ///< the table's 3 actions instead of the network's 8 outputs
  agents::Choice choice;
  long step = 0;  ///< step the decision was made for
};

/// A goal the learned searcher weighed at its last decision, where the cost map draws it.
struct GoalCandidate {
  Eigen::Vector2d position{0, 0};  ///< world position of the goal cell's centre, m
  agents::SearcherPolicy::Candidate::Kind kind = agents::SearcherPolicy::Candidate::Kind::Frontier;
  double value = 0.0;  ///< its Q-value
  bool chosen = false;
};

/// Per-step series for the plots, oldest first, one entry per step since first_step.
struct History {
  long first_step = 1;
  std::vector<float> total, collision, exploration, victim;  ///< reward and its terms
  std::vector<float> coverage;                               ///< 0-1
  std::vector<float> victims;                                ///< valid pairs found this episode
  std::vector<float> tau;                                    ///< temperature used
  std::size_t size() const { return total.size(); }
};

/// The state of the run and of the current step.
struct Snapshot {
  std::uint64_t version = 0;  ///< increases with every publish

  // Run state (what the controls show).
  Mode mode = Mode::Train;
  bool running = false;       ///< playing (not paused)
  bool busy = false;          ///< steps are pending (running, a single step or a RunSteps)
  long applied_commands = 0;  ///< commands the worker has applied, in queue order
  int steps_per_frame = 1;    ///< 0 = as fast as possible
  std::optional<double> tau_override;
  double alpha_nn = 0.0, alpha_rl = 0.0;  ///< in effect
  bool alpha_overridden = false;
  long schedule_steps = 1000;
  double tau_next = 0.0;  ///< temperature the next step will use (NaN: none, teleop)
  std::string sensors;    ///< "rendered" or "geometric"
  std::uint64_t seed = 1;
  std::string message;  ///< the worker's last notice ("saved ...", "error: ...")
  /// The error behind message when it is one (InputError, RuntimeFailure, ...), to rethrow.
  std::exception_ptr error;
  /// Set when the simulation could not be built at all; fatal_message is its what().
  std::exception_ptr fatal;
  std::string fatal_message;

  // Counters and rates.
  long step = 0;            ///< steps taken since the start (all modes)
  long training_steps = 0;  ///< steps the tau schedule has advanced (train, tabular)
  long episode_step = 0;
  int episode = 0;
  double sim_time = 0.0;  ///< simulated seconds, all episodes
  double steps_per_second = 0.0;
  double realtime_factor = 0.0;  ///< simulated seconds per wall second while running

  // The last step and what the robot observed after it (the episode's first observation before
  // its first step).
  std::optional<experiment::StepRecord> last;  ///< none before the episode's first step
  sensors::Observation observation;
  double coverage = 0.0;
  int valid_pairs = 0;
  std::vector<int> discovered;  ///< valid pairs found this episode (both tags in one frame)
  /// The policy has a victim classifier; then the confirmations and counts below mean something.
  bool classifier = false;
  int victims_confirmed = 0;                       ///< valid pairs the classifier confirmed
  experiment::ClassifierCounts classifier_counts;  ///< this episode's sightings
  std::vector<sensors::TagDetection>
      frame_tags;                      ///< tags of the step's last frame (the image shown)
  std::vector<Eigen::Vector2f> trail;  ///< this episode's path, oldest first

  // Maps.
  mapping::GridGeometry map_geometry;
  std::vector<std::uint8_t> map_cells;  ///< Costmap::data(), row 0 = south
  mapping::ExplorationStep grid;
  // Frontier mode: the frontier cells found this step; frontier and search modes: the planned
  // path and its goal (cells).
  std::vector<Eigen::Vector2i> frontier_cells;
  std::vector<Eigen::Vector2i> plan;
  std::optional<Eigen::Vector2i> goal;
  // Search mode only: the candidate goals of the searcher's last decision that have a goal cell
  // (the stop choice has none); its path and goal are in plan and goal.
  std::vector<GoalCandidate> candidates;

  Decision decision;
  History history;

  // The last Kinect frame of the rendered backend (has_frame false for geometric sensors).
  bool has_frame = false;
  long frame_id = 0;  ///< changes when frame does
  sensors::RgbdFrame frame;
};

}  // namespace sar::gui
