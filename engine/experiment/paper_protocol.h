#pragma once
/// The paper's experiment protocol (§IV.III; docs/architecture.md §10) for one run: an arm (an
/// RL agent trained for N steps, the random walk, the frontier baseline) evaluated for one
/// episode from the start pose, with the per-step curves the figures need.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/agents/policy.h"
#include "engine/config/config.h"
#include "engine/core/pose2.h"
#include "engine/experiment/agent_factory.h"
#include "engine/experiment/victim_tally.h"
#include "engine/mapping/costmap.h"
#include "engine/sensors/sensor_frame.h"
#include "engine/world/world.h"

namespace sar::experiment {

/// One arm of the comparison.
struct Arm {
  std::string name;      ///< "rl-250", "rl-500", "rl-1000", "rl-1000-blind", "random", "frontier"
  std::string policy;    ///< "rl", "random" or "frontier"
  long train_steps = 0;  ///< training steps before the evaluation (rl only)
  /// The ablation: the tag inputs held at 0 (learning.tag_inputs "none") and no victim reward,
  /// so the agent cannot target victims; pairs are still found and counted the same way.
  bool blind = false;
};

/// The paper's arms: RL after 250, 500 and 1000 training steps, the random walk, the frontier
/// baseline the paper could not run, and rl-1000-blind, the ablation it never ran (does the
/// agent find victims faster with the tag inputs and the victim reward than without?).
std::vector<Arm> paper_arms();
/// The arms of the generalisation experiment: rl-paper (trained in the paper's room
/// only), rl-mix (trained in a set's training worlds, episodes cycling through them), each for
/// train_steps steps, the random walk and the frontier baseline. Which worlds an arm trains in
/// is the experiment's to say (run_arm_across).
std::vector<Arm> generalisation_arms(long train_steps);
/// The arm called name, among paper_arms() and generalisation_arms(3000); throws sar::Error
/// listing the known names.
Arm arm_named(const std::string& name);

/// What one evaluation episode did.
struct RunResult {
  std::string arm;
  std::string world;  ///< the name of the world it was evaluated in
  std::uint64_t seed = 0;
  long train_steps = 0;
  long steps = 0;              ///< evaluation steps taken (it stops early once both goals are met)
  long steps_to_explore = -1;  ///< first step with coverage >= episode.coverage_complete, -1 never
  long steps_to_all_pairs = -1;  ///< first step with every valid pair found, -1 never
  double coverage = 0.0;         ///< at the end
  int valid_pairs = 0;
  /// The pairs found (one rule for every agent), their first sightings, and the victim
  /// classifier over every sighting of the evaluation.
  VictimTally victims;
  /// The agent has a victim classifier: the tally's confirmations and counts mean something.
  bool classifier = false;
  int bumped_steps = 0;
  int physics_resets =
      0;  ///< steps whose physics diverged (training and evaluation), each an episode reset
  bool learning_during_eval = false;
  std::vector<double> coverage_curve;  ///< after each evaluation step (steps entries)
  std::vector<int> pairs_curve;        ///< valid pairs found after each evaluation step
  std::vector<Pose2> trail;            ///< the start pose, then the pose after each step
  mapping::Costmap costmap;            ///< the map at the end of the evaluation
  /// The evaluation ended because the policy stopped (nothing left to search, or the
  /// searcher's stop choice) before the step limit.
  bool stopped = false;
  /// The searcher's victim classifier over the features it saw (none for other policies).
  std::optional<agents::Judgements> feature_judgements;

  /// Steps taken after the last victim was found (all of them when none was found).
  long steps_after_last_victim() const;
  /// Victims left unfound when the policy stopped before the step limit (0 otherwise).
  int victims_missed_by_stopping() const;
};

/// The config an arm runs under: config itself, or for a blind arm a copy with
/// learning.tag_inputs "none" and rewards.victim 0.
Config arm_config(const Config& config, const Arm& arm);

/// Progress: (steps done, steps in the whole run) — training and evaluation together.
using RunProgress = std::function<void(long done, long total)>;

/// A world and the sensors that belong to it (both must outlive the run).
struct WorldSensors {
  const world::World* world = nullptr;
  sensors::Sensors* sensors = nullptr;
};

/// Trains (rl arms: train_steps steps from the start pose, τ decaying τ_max → τ_min over them,
/// a new episode whenever exploration completes) and then evaluates one episode of at most
/// max_steps steps from the start pose: τ = τ_min for rl, 1 for the random walk; learning goes
/// on during it when config.episode.learn_during_eval says so (never for the frontier agent).
/// The episode ends early when exploration is complete and every valid pair is found, or
/// when the frontier agent has no frontier left. It runs under arm_config(). The sensors must
/// belong to world.
RunResult run_arm(const world::World& world, const Config& config, sensors::Sensors& sensors,
                  const Arm& arm, std::uint64_t seed, long max_steps,
                  const RunProgress& progress = {});

/// The same protocol across worlds (the generalisation experiment): an rl arm trains
/// once, its episodes cycling through the `train` worlds in order (TrainingRun; one runner and
/// one policy per world, one network), and is then evaluated in each `eval` world in turn, each
/// evaluation from a copy of the trained network (learning during one evaluation does not carry
/// into the next). The other arms only evaluate. One result per eval world, in order; with one
/// world in both lists it is run_arm() exactly.
std::vector<RunResult> run_arm_across(std::span<const WorldSensors> train,
                                      std::span<const WorldSensors> eval, const Config& config,
                                      const Arm& arm, std::uint64_t seed, long max_steps,
                                      const RunProgress& progress = {});
/// Where a trained agent is kept for the runs that would train it the same way (an experiment
/// spec's runs of one arm and seed in its train_worlds, which differ only in the world they
/// evaluate in). load() fills the learners and the training's physics resets and returns true
/// when the agent is stored; otherwise the run trains it and hands it to save().
struct AgentStore {
  std::function<bool(Learners& learners, int& training_resets)> load;
  std::function<void(Learners& learners, int training_resets)> save;
};

/// The same with the training under one config and the evaluation under another (an
/// experiment spec's evaluation conditions: the agent learns as `train_config` says and is then
/// judged with `eval_config`'s rules, step limit aside); each goes through arm_config(). With a
/// store, an agent trained before is loaded instead of trained again (the results are the same:
/// training is deterministic and the store keeps the learners bit for bit).
std::vector<RunResult> run_arm_across(std::span<const WorldSensors> train,
                                      std::span<const WorldSensors> eval,
                                      const Config& train_config, const Config& eval_config,
                                      const Arm& arm, std::uint64_t seed, long max_steps,
                                      const RunProgress& progress = {},
                                      const AgentStore* store = nullptr);

}  // namespace sar::experiment
