#pragma once
/// TabularPolicy: the paper's first algorithm — tabular Q-learning for collision avoidance over
/// 3 bump bits and 3 proximity bits (left / front / right thirds of the scan closer than
/// learning.tabular_proximity), with the actions turn left π/2, forward 0.5 m, turn right π/2,
/// learning from the collision-only reward (experiment/reward_model.h).

#include <array>
#include <vector>

#include "engine/agents/policy.h"
#include "engine/config/config.h"
#include "engine/learning/tabular_q.h"

namespace sar::agents {

/// Tabular Q-learning; `table` is shared (not owned) so a trainer can checkpoint it.
class TabularPolicy : public Policy {
 public:
  /// The robot's action of each table column (TabularQ::Action order).
  static constexpr std::array<sim::Action, learning::TabularQ::kActions> kActions = {
      sim::Action::L90, sim::Action::Forward, sim::Action::R90};

  TabularPolicy(learning::TabularQ& table, const Config& config, bool learn);

  const char* name() const override { return "tabular"; }
  Choice choose(const PolicyInput& input, std::mt19937_64& rng) override;
  Choice assess(const PolicyInput& input) override;
  void learn(const Transition& t) override;
  bool learns() const override { return learn_; }
  LearningSignal learning_signal() const override { return LearningSignal::Collision; }

  /// The table state of an observation.
  int state_of(const sensors::Observation& obs) const;

 private:
  /// The table row of the input's state s, probabilities sized (not yet computed).
  Choice values(const PolicyInput& input, int& s) const;

  learning::TabularQ& table_;
  double proximity_;
  bool learn_;
  mutable std::vector<double> thirds_;
};

}  // namespace sar::agents
