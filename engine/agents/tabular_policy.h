#pragma once
/// TabularPolicy: the paper's first algorithm — tabular Q-learning for collision avoidance over
/// 3 bump bits and 3 proximity bits (left / front / right thirds of the scan closer than 2.5 m),
/// with the actions turn left π/2, forward 0.5 m, turn right π/2, and a collision-only reward.

#include "engine/agents/policy.h"
#include "engine/config/config.h"
#include "engine/learning/tabular_q.h"

namespace sar::agents {

/// Tabular Q-learning; `table` is shared (not owned) so a trainer can checkpoint it.
class TabularPolicy : public Policy {
 public:
  TabularPolicy(learning::TabularQ& table, const Config& config, bool learn);

  const char* name() const override { return "tabular"; }
  Choice choose(const PolicyInput& input, std::mt19937_64& rng) override;
  void learn(const Transition& t) override;
  /// The paper's reward: bump negative, forward into proximity negative, forward otherwise positive.
  double learning_reward(const Transition& t) const override;

  /// The table state of an observation.
  int state_of(const experiment::Observation& obs) const;

 private:
  learning::TabularQ& table_;
  RewardConfig rewards_;
  double proximity_;
  bool learn_;
  mutable std::vector<double> thirds_;
};

}  // namespace sar::agents
