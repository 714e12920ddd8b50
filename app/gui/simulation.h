#pragma once
/// Simulation: the simulation the GUI drives — sensors, learners, episode runner and the
/// bookkeeping the panels show. Lives on the worker thread only (a rendered backend's GL context is
/// current there); the UI sees it through Snapshots.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/common/scene.h"
#include "app/common/sensor_stack.h"
#include "app/gui/agent_set.h"
#include "app/gui/modes.h"
#include "app/gui/policy_switch.h"
#include "app/gui/snapshot.h"
#include "app/gui/step_history.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/evaluation_episode.h"

namespace sar::gui {

/// How a run starts.
struct SimulationSettings {
  Mode mode = Mode::Train;
  std::string sensors = "rendered";
  std::uint64_t seed = 1;
  long schedule_steps = 1000;  ///< tau decays from tau_max to tau_min over this many training steps
};

/// One GUI session's simulation; every method runs on the thread that built it.
class Simulation {
 public:
  /// Builds sensors (with their GL context when rendered), learners and the first episode.
  Simulation(const app::Scene& scene, const SimulationSettings& settings);
  ~Simulation();

  /// One step in the current mode; in train mode a completed exploration starts a new episode.
  experiment::StepRecord step();
  /// Fresh map, robot at the start pose.
  void reset_episode();
  /// New learners from seed, a new episode, counters back to 0.
  void restart(std::uint64_t seed);
  /// Switches the sensor backend (a new episode); throws sar::Error and keeps the old one on
  /// failure.
  void set_sensors(const std::string& backend);
  /// Switches mode; entering evaluate or frontier starts a fresh evaluation episode
  /// (experiment::EvaluationEpisode). Throws InputError for a mode this build lacks.
  void set_mode(Mode mode);
  void set_tau_override(std::optional<double> tau) { tau_override_ = tau; }
  void set_learning_rates(std::optional<double> alpha_nn, std::optional<double> alpha_rl) {
    agents_->set_learning_rates(alpha_nn, alpha_rl);
  }
  void set_schedule_steps(long steps);
  /// The action of the next teleop step.
  void set_teleop(sim::Action action) { agents_->teleop().set_next(action); }
  /// Writes a checkpoint of the mode's learner; returns a notice.
  std::string save(const std::string& path);
  /// Restores whichever learner the checkpoint holds; returns a notice; throws sar::Error.
  std::string load(const std::string& path);

  /// Evaluate and frontier modes run one evaluation episode, as `sar eval` does
  /// (experiment::EvaluationEpisode::done()).
  bool evaluation_done() const;
  /// True for the modes that run single evaluation episodes.
  static bool evaluates(Mode m) { return m == Mode::Evaluate || m == Mode::Frontier; }
  /// A line about how the evaluation went.
  std::string evaluation_summary() const;

  Mode mode() const { return mode_; }
  long steps() const { return step_; }
  int episode() const { return episodes_before_ + runner_->episode(); }
  /// Steps whose physics diverged (each an episode reset) since the episode runner was built.
  int physics_resets() const { return runner_->physics_resets(); }
  double sim_time() const { return sim_time_; }
  Pose2 pose() const { return runner_->observation().pose; }
  const std::string& sensors() const { return settings_.sensors; }
  std::uint64_t seed() const { return settings_.seed; }

  /// Fills the simulation part of a snapshot (not the worker's run state).
  void fill(Snapshot& s);

 private:
  void build_runner();
  double tau_for(Mode mode) const;
  /// A new episode: an evaluation episode in the modes that evaluate, else the runner's.
  void new_episode();
  /// The run's side of a new episode the runner has started (trail, counters, decision).
  void episode_started();

  const app::Scene& scene_;
  SimulationSettings settings_;
  Mode mode_;
  std::unique_ptr<AgentSet> agents_;
  PolicySwitch policy_;
  std::unique_ptr<app::SensorStack> stack_;
  std::unique_ptr<experiment::EpisodeRunner> runner_;
  std::unique_ptr<experiment::EvaluationEpisode> evaluation_;  ///< in the modes that evaluate
  std::optional<double> tau_override_;

  long step_ = 0;
  long training_steps_ = 0;
  long episode_step_ = 0;
  int episodes_before_ = 0;  ///< episodes of runners replaced by a sensor switch
  double sim_time_ = 0.0;    ///< simulated seconds of every step so far
  long frames_ = 0;
  std::optional<experiment::StepRecord> last_;  ///< this episode's last step
  bool show_choice_ = false;  ///< the snapshot shows last_'s choice (not a fresh assessment)
  StepHistory history_;
  std::vector<Eigen::Vector2f> trail_;
  std::vector<sensors::TagDetection> frame_tags_;  // of the last frame taken
};

}  // namespace sar::gui
