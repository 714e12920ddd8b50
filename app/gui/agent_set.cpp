#include "app/gui/agent_set.h"

#include "engine/core/error.h"

namespace sar::gui {

AgentSet::AgentSet(const world::World& world, const Config& config, std::uint64_t seed)
    : config_(config), seed_(seed) {
  learners_.add_for("rl", config, seed);
  learners_.add_for("tabular", config, seed);
  learners_.add_for("searcher", config, seed);
  using experiment::make_policy;
  train_ = make_policy("rl", learners_, world, config, true);
  evaluate_ = make_policy("rl", learners_, world, config, config.episode.learn_during_eval);
  random_ = make_policy("random", learners_, world, config, false);
  tabular_ = make_policy("tabular", learners_, world, config, true);
  std::unique_ptr<agents::Policy> frontier =
      make_policy("frontier", learners_, world, config, false);
  frontier_.reset(dynamic_cast<agents::FrontierPolicy*>(frontier.get()));
  if (!frontier_) throw LogicError("AgentSet: 'frontier' is not the frontier policy");
  frontier.release();
  std::unique_ptr<agents::Policy> searcher =
      make_policy("searcher", learners_, world, config, true);
  searcher_.reset(dynamic_cast<agents::SearcherPolicy*>(searcher.get()));
  if (!searcher_) throw LogicError("AgentSet: 'searcher' is not the searcher policy");
  searcher.release();
  searcher_->set_training(true);  // it trains in the world it shows, as sar train does
}

agents::Policy& AgentSet::policy(Mode mode) {
  switch (mode) {
    case Mode::Train:
      return *train_;
    case Mode::Evaluate:
      return *evaluate_;
    case Mode::RandomWalk:
      return *random_;
    case Mode::Tabular:
      return *tabular_;
    case Mode::Teleop:
      return teleop_;
    case Mode::Frontier:
      return *frontier_;
    case Mode::Search:
      return *searcher_;
  }
  throw LogicError("AgentSet: no policy for mode " + std::to_string(static_cast<int>(mode)));
}

void AgentSet::set_learning_rates(std::optional<double> alpha_nn, std::optional<double> alpha_rl) {
  LearningConfig lc = config_.learning;
  if (alpha_nn) lc.alpha_nn = *alpha_nn;
  if (alpha_rl) lc.alpha_rl = *alpha_rl;
  overridden_ = alpha_nn.has_value() || alpha_rl.has_value();
  // The learners copy their rates at construction: rebuild them in place (the policies hold
  // references to these objects) and carry the weights, momentum, replay buffer and table over.
  learning::QLearner network(lc, seed_);
  network.network() = learners_.network->network();
  network.replay() =
      learners_.network->replay();  // the transitions gathered so far, and their sampler
  *learners_.network = std::move(network);
  learning::TabularQ table(lc);
  const auto& old = learners_.table->table();
  table.set_table(std::vector<double>(old.begin(), old.end()));
  *learners_.table = table;
}

experiment::AgentState AgentSet::state(const std::string& learner, std::mt19937_64& rng) {
  return experiment::AgentState{learner, learners_.network.get(), learners_.table.get(), &rng,
                                learners_.searcher.get()};
}

}  // namespace sar::gui
