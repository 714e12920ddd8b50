#pragma once
/// QLearner: Q-learning with a neural network (paper §II.II, §III.III): the Q-update of eq. 2
/// sets the chosen output's target, and one back-propagation step trains the network on it; then
/// learning.replay transitions drawn from a replay buffer are trained on the same way.

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "engine/config/config.h"
#include "engine/learning/mlp.h"
#include "engine/learning/replay_buffer.h"

namespace sar::learning {

/// What one update did, for logs.
struct QUpdate {
  double q_before = 0.0;  ///< Q(s, a) before the update
  double target = 0.0;    ///< eq. 2: (1 − α_RL)·Q(s, a) + α_RL·[r + γ·max_a' Q(s', a')]
  double max_next = 0.0;  ///< max over the motion actions of Q(s', a')
  double q_after = 0.0;   ///< Q(s, a) after the training step
};

/// The Q-network: outputs 0 .. motion_actions − 1 are motion Q-values, the last output is the
/// victim output ("victim here" when > 0.5). Plain copyable state (a copy is a checkpoint).
class QLearner {
 public:
  /// Motion actions plus the victim output.
  static constexpr int kDefaultOutputs = kNetworkOutputs;

  /// Network inputs-hidden...-outputs (hidden from config.hidden; inputs by default
  /// state_inputs(config), the state's length), weights from seed (and the replay sampler from
  /// it too); throws sar::Error for outputs < 2 or bad layer sizes.
  QLearner(const LearningConfig& config, std::uint64_t seed, int inputs = -1,
           int outputs = kDefaultOutputs);

  /// All outputs for state s; the reference is overwritten by the next q() or update().
  const Eigen::VectorXd& q(const Eigen::VectorXd& s);

  /// Trains on the transition (s, action, reward, s_next): the chosen output's target is eq. 2,
  /// the victim output's is victim_target when given (1 valid pair in view, 0 invalid pair),
  /// every other target is the output's current value; one Mlp::train step with α_NN, β_NN.
  /// Then stores the transition and trains on learning.replay stored ones drawn uniformly (each
  /// with eq. 2 recomputed from the current network). The result describes the first step.
  QUpdate update(const Eigen::VectorXd& s, int action, double reward, const Eigen::VectorXd& s_next,
                 std::optional<double> victim_target);

  /// The eq. 2 target from Q(s, a), the reward and max_a' Q(s', a').
  double q_target(double q_sa, double reward, double max_next) const;

  /// True when the victim output of q (from q()) is above 0.5.
  bool victim_here(const Eigen::VectorXd& q) const { return q[victim_index()] > 0.5; }

  /// Number of motion actions (outputs before the victim output).
  int motion_actions() const { return network_.outputs() - 1; }
  /// Index of the victim output (the last one).
  int victim_index() const { return network_.outputs() - 1; }

  /// The network (for checkpoints; set_parameters / set_momentum keep the layer sizes).
  const Mlp& network() const { return network_; }
  /// Mutable network, to restore a checkpoint into.
  Mlp& network() { return network_; }
  /// The learning parameters in use.
  const LearningConfig& config() const { return config_; }
  /// The transitions kept for replay (for checkpoints).
  const ReplayBuffer& replay() const { return replay_; }
  ReplayBuffer& replay() { return replay_; }

 private:
  LearningConfig config_;
  /// One eq. 2 target and one back-propagation step.
  QUpdate train_on(const Eigen::VectorXd& s, int action, double reward,
                   const Eigen::VectorXd& s_next, std::optional<double> victim_target);

  Mlp network_;
  ReplayBuffer replay_;
  Eigen::VectorXd target_;      ///< scratch: the training target
  Eigen::VectorXd s_, s_next_;  ///< scratch: a replayed transition's states
};

}  // namespace sar::learning
