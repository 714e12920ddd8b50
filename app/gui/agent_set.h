#pragma once
/// AgentSet: the learners the GUI keeps across mode switches (one Q-network, one Q-table, the
/// searcher's goal network) and the policy of every mode built on them.

#include <memory>
#include <optional>
#include <random>
#include <string>

#include "app/gui/modes.h"
#include "app/gui/teleop_policy.h"
#include "engine/agents/frontier_policy.h"
#include "engine/agents/searcher_policy.h"
#include "engine/experiment/agent_checkpoint.h"
#include "engine/experiment/agent_factory.h"
#include "engine/learning/q_learner.h"
#include "engine/learning/tabular_q.h"
#include "engine/world/world.h"

namespace sar::gui {

/// Train, evaluate and random walk share the network (so evaluating shows what training
/// learned); the random walk (tau 1) does not learn, evaluation learns when the config says so
/// (episode.learn_during_eval); the tabular learner has its own table; the learned searcher has its
/// own goal network and learns; frontier exploration and teleop learn nothing.
class AgentSet {
 public:
  /// Fresh network weights from seed; learning rates from config. world and config must outlive it.
  AgentSet(const world::World& world, const Config& config, std::uint64_t seed);

  /// The policy of mode.
  agents::Policy& policy(Mode mode);
  /// True when mode acts with the Q-table rather than the network.
  static bool uses_table(Mode mode) { return mode == Mode::Tabular; }

  learning::QLearner& network() { return *learners_.network; }
  learning::TabularQ& table() { return *learners_.table; }
  TeleopPolicy& teleop() { return teleop_; }
  agents::FrontierPolicy& frontier() { return *frontier_; }
  agents::SearcherPolicy& searcher() { return *searcher_; }

  /// Overrides alpha_NN and alpha_RL (nullopt: the config's); weights and table are kept.
  void set_learning_rates(std::optional<double> alpha_nn, std::optional<double> alpha_rl);
  /// The rates in effect.
  double alpha_nn() const { return learners_.network->config().alpha_nn; }
  double alpha_rl() const { return learners_.network->config().alpha_rl; }
  bool rates_overridden() const { return overridden_; }

  /// What a checkpoint of `learner` ("rl", "tabular" or "searcher") packs; rng is the runner's.
  experiment::AgentState state(const std::string& learner, std::mt19937_64& rng);

 private:
  const Config& config_;
  std::uint64_t seed_;
  experiment::Learners learners_;
  std::unique_ptr<agents::Policy> train_, evaluate_, random_, tabular_;
  std::unique_ptr<agents::FrontierPolicy> frontier_;
  std::unique_ptr<agents::SearcherPolicy> searcher_;
  TeleopPolicy teleop_;
  bool overridden_ = false;
};

}  // namespace sar::gui
