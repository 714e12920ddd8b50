#pragma once
/// Policy: what chooses the robot's next action — the RL agent, the random walk, the tabular
/// learner, frontier exploration, teleoperation.

#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/core/error.h"
#include "engine/mapping/costmap.h"
#include "engine/sensors/observation.h"
#include "engine/sim/action.h"

namespace sar::agents {

/// What a policy sees when it chooses.
struct PolicyInput {
  const Eigen::VectorXd& state;               ///< the 44 inputs of the current state
  const sensors::Observation& obs;            ///< the observation they were encoded from
  double tau;                                 ///< Boltzmann temperature for this step
  const mapping::Costmap* costmap = nullptr;  ///< the episode's map after obs (map-based policies)
  /// The area searched so far (obs included), for a policy whose search_range() is > 0.
  const mapping::Costmap* searched = nullptr;
};

/// A policy's choice, with what it computed to make it (the logs and the GUI show these).
struct Choice {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

  sim::Action action = sim::Action::Forward;
  /// The chosen output: its index in values for the learners; for the policies without values
  /// the network output of the action (-1 when the action has none: the table's 90° turns).
  int output = -1;
  double q = kNone;              ///< the chosen action's value (NaN when the policy has none)
  double victim_output = kNone;  ///< the network's victim output (NaN when the policy has none)
  double tau = kNone;            ///< the temperature the choice was drawn at (NaN: none)
  /// Every output the policy computed for the state: the network's motions then its victim
  /// output, or the table's row; empty for a policy without values (frontier, teleop).
  std::vector<double> values;
  /// The probability each motion output had of being chosen (values' first entries); empty
  /// when the choice was not drawn.
  std::vector<double> probabilities;
};

/// Which reward a policy learns from (experiment/reward_model.h computes both).
enum class LearningSignal {
  Shaped,     ///< the three terms: collision, exploration, victim
  Collision,  ///< the paper's first, tabular learner: collision avoidance only
};

/// One transition to learn from.
struct Transition {
  const Eigen::VectorXd& state;
  const sensors::Observation& obs;  ///< observation of `state`
  const Choice& choice;
  double reward;  ///< of the policy's learning_signal()
  const Eigen::VectorXd& next_state;
  const sensors::Observation& next_obs;  ///< observation of `next_state`
  int new_victims = 0;  ///< victims (valid pairs) the episode's tally found for the first time
};

/// A classifier's judgements against the ground truth.
struct Judgements {
  int true_positives = 0, false_positives = 0, false_negatives = 0, true_negatives = 0;
};

/// The interface every agent implements.
class Policy {
 public:
  virtual ~Policy() = default;
  /// "rl", "random", "tabular", ...
  virtual const char* name() const = 0;
  /// Chooses the next action.
  virtual Choice choose(const PolicyInput& input, std::mt19937_64& rng) = 0;
  /// What the policy makes of a state without choosing (no random draw): its values and the
  /// probabilities of its actions at input.tau; the action is not set. Empty by default.
  virtual Choice assess(const PolicyInput& /*input*/) { return {}; }
  /// Learns from a transition (fixed policies ignore it).
  virtual void learn(const Transition& /*t*/) {}
  /// True when learn() changes the policy.
  virtual bool learns() const { return false; }
  /// The reward learn() is given.
  virtual LearningSignal learning_signal() const { return LearningSignal::Shaped; }
  /// True for a policy with a victim classifier (victim_output() gives values).
  virtual bool classifies_victims() const { return false; }
  /// The victim classifier's output for `state` ("victim here" above 0.5): the RL agent's
  /// victim output. None for a policy without a classifier (the baselines). It never decides
  /// what is found (experiment/victim_tally.h): it is measured against the ground truth.
  virtual std::optional<double> victim_output(const Eigen::VectorXd& /*state*/) {
    return std::nullopt;
  }
  /// Called at the start of every episode.
  virtual void reset_episode() {}
  /// True once the policy has nothing left to do this episode (the frontier agent: no frontier
  /// left); the evaluation then ends. Decided in choose(), so the step on which it turns true
  /// has already been taken.
  virtual bool done() const { return false; }
  /// The learned searcher's victim classifier, judged on every feature it saw first this
  /// episode ("a victim lies within the world's radius of it" against the ground truth); none
  /// for a policy without one.
  virtual std::optional<Judgements> feature_judgements() const { return std::nullopt; }
  /// m: > 0 asks the episode for the searched area, what the scans saw within this range
  /// (PolicyInput::searched).
  virtual double search_range() const { return 0.0; }
  /// Training episodes, in labelled training worlds: a policy may be taught by the world's ground
  /// truth (the searcher's victim classifier). Otherwise (the default: evaluation) it learns only
  /// from what its own search finds.
  virtual void set_training(bool /*training*/) {}
  /// The policy's memory of the episode in progress, as the bytes a checkpoint carries beside the
  /// episode (experiment/episode_snapshot.h): what it must know to go on choosing as it would
  /// have. "" for a policy that keeps none (the Q-network and tabular agents).
  virtual std::string episode_memory() const { return {}; }
  /// Continues the episode whose episode_memory() `bytes` are, on `map` (the episode's cost-map,
  /// already restored), in place of reset_episode(); "" starts the episode afresh. Throws
  /// sar::InputError "<where>: corrupt ..." for bytes this policy cannot have written in this
  /// world, and changes nothing then.
  virtual void restore_episode_memory(const std::string& bytes, const mapping::Costmap& /*map*/,
                                      const std::string& where) {
    if (!bytes.empty())
      throw input_error(where, 0,
                        std::string("corrupt episode: a memory of ") +
                            std::to_string(bytes.size()) + " bytes for policy " + name() +
                            ", which keeps none");
    reset_episode();
  }
};

}  // namespace sar::agents
