#include "app/gui/agent_set.h"

namespace sar::gui {

AgentSet::AgentSet(const cli::Scene& scene, std::uint64_t seed)
    : scene_(scene),
      seed_(seed),
      network_(std::make_unique<learning::QLearner>(scene.config.learning, seed)),
      table_(std::make_unique<learning::TabularQ>(scene.config.learning)),
      frontier_(scene.config) {
  const LearningConfig& lc = scene.config.learning;
  train_ = std::make_unique<agents::RlPolicy>(*network_, scene.world, lc, std::nullopt, true, "rl");
  evaluate_ = std::make_unique<agents::RlPolicy>(*network_, scene.world, lc, std::nullopt,
                                                 scene.config.episode.learn_during_eval, "rl");
  random_ = std::make_unique<agents::RlPolicy>(*network_, scene.world, lc, 1.0, false, "random");
  tabular_ = std::make_unique<agents::TabularPolicy>(*table_, scene.config, true);
  weights_[0] = lc.forward_weight;
  for (int i = 1; i < 7; ++i) weights_[i] = 1.0;
}

agents::Policy* AgentSet::policy(Mode mode) {
  switch (mode) {
    case Mode::Train: return train_.get();
    case Mode::Evaluate: return evaluate_.get();
    case Mode::RandomWalk: return random_.get();
    case Mode::Tabular: return tabular_.get();
    case Mode::Teleop: return &teleop_;
    case Mode::Frontier: return &frontier_;
  }
  return nullptr;
}

void AgentSet::set_learning_rates(std::optional<double> alpha_nn, std::optional<double> alpha_rl) {
  LearningConfig lc = scene_.config.learning;
  if (alpha_nn) lc.alpha_nn = *alpha_nn;
  if (alpha_rl) lc.alpha_rl = *alpha_rl;
  overridden_ = alpha_nn.has_value() || alpha_rl.has_value();
  // The learners copy their rates at construction: rebuild them in place (the policies hold
  // references to these objects) and carry the weights, momentum, replay buffer and table over.
  learning::QLearner network(lc, seed_);
  network.network() = network_->network();
  network.replay() = network_->replay();  // the transitions gathered so far, and their sampler
  *network_ = std::move(network);
  learning::TabularQ table(lc);
  table.set_table(std::vector<double>(table_->table().begin(), table_->table().end()));
  *table_ = table;
}

experiment::AgentState AgentSet::state(const std::string& learner, std::mt19937_64& rng) {
  return experiment::AgentState{learner, network_.get(), table_.get(), &rng};
}

}  // namespace sar::gui
