#pragma once
/// AgentSet: the learners the GUI keeps across mode switches (one Q-network, one Q-table) and the
/// policy of every mode built on them.

#include <memory>
#include <optional>
#include <random>
#include <string>

#include "app/cli/common.h"
#include "app/gui/modes.h"
#include "app/gui/teleop_policy.h"
#include "engine/agents/frontier_policy.h"
#include "engine/agents/rl_policy.h"
#include "engine/agents/tabular_policy.h"
#include "engine/experiment/agent_checkpoint.h"
#include "engine/learning/q_learner.h"
#include "engine/learning/tabular_q.h"

namespace sar::gui {

/// Train, evaluate and random walk share the network (so evaluating shows what training
/// learned); the random walk (tau 1) does not learn, evaluation learns when the config says so
/// (episode.learn_during_eval); the tabular learner has its own table; frontier exploration and
/// teleop learn nothing.
class AgentSet {
 public:
  /// Fresh network weights from seed; learning rates from the scene's config.
  AgentSet(const cli::Scene& scene, std::uint64_t seed);

  /// The policy of mode (nullptr for a mode that is not built).
  agents::Policy* policy(Mode mode);
  /// True when mode acts with the Q-table rather than the network.
  static bool uses_table(Mode mode) { return mode == Mode::Tabular; }

  learning::QLearner& network() { return *network_; }
  learning::TabularQ& table() { return *table_; }
  agents::TabularPolicy& tabular() { return *tabular_; }
  TeleopPolicy& teleop() { return teleop_; }
  agents::FrontierPolicy& frontier() { return frontier_; }
  /// Boltzmann weights of the 7 motion outputs (forward first).
  const double* motion_weights() const { return weights_; }

  /// Overrides alpha_NN and alpha_RL (nullopt: the config's); weights and table are kept.
  void set_learning_rates(std::optional<double> alpha_nn, std::optional<double> alpha_rl);
  /// The rates in effect.
  double alpha_nn() const { return network_->config().alpha_nn; }
  double alpha_rl() const { return network_->config().alpha_rl; }
  bool rates_overridden() const { return overridden_; }

  /// What a checkpoint of `learner` ("rl" or "tabular") packs; rng is the runner's.
  experiment::AgentState state(const std::string& learner, std::mt19937_64& rng);

 private:
  const cli::Scene& scene_;
  std::uint64_t seed_;
  std::unique_ptr<learning::QLearner> network_;
  std::unique_ptr<learning::TabularQ> table_;
  std::unique_ptr<agents::RlPolicy> train_, evaluate_, random_;
  std::unique_ptr<agents::TabularPolicy> tabular_;
  TeleopPolicy teleop_;
  agents::FrontierPolicy frontier_;
  double weights_[7];
  bool overridden_ = false;
};

}  // namespace sar::gui
