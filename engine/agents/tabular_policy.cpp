#include "engine/agents/tabular_policy.h"

namespace sar::agents {

TabularPolicy::TabularPolicy(learning::TabularQ& table, const Config& config, bool learn)
    : table_(table), proximity_(config.learning.tabular_proximity), learn_(learn) {}

int TabularPolicy::state_of(const sensors::Observation& obs) const {
  // Three equal sectors of the scan, right to left (paper §III.III).
  sensors::sector_means(obs.scan, 3, thirds_);
  return learning::TabularQ::state_index(obs.bumps.left, obs.bumps.front, obs.bumps.right,
                                         thirds_[2] < proximity_, thirds_[1] < proximity_,
                                         thirds_[0] < proximity_);
}

Choice TabularPolicy::values(const PolicyInput& input, int& s) const {
  s = state_of(input.obs);
  Choice c;
  c.tau = input.tau;
  for (int a = 0; a < learning::TabularQ::kActions; ++a) c.values.push_back(table_.q(s, a));
  c.probabilities.resize(learning::TabularQ::kActions);
  return c;
}

Choice TabularPolicy::assess(const PolicyInput& input) {
  int s = 0;
  Choice c = values(input, s);
  learning::TabularQ::probabilities(c.values.data(), c.tau, c.probabilities.data());
  return c;
}

Choice TabularPolicy::choose(const PolicyInput& input, std::mt19937_64& rng) {
  int s = 0;
  Choice c = values(input, s);
  c.output = table_.select(s, c.tau, rng, c.probabilities.data());
  c.action = kActions[static_cast<std::size_t>(c.output)];
  c.q = c.values[static_cast<std::size_t>(c.output)];
  return c;
}

void TabularPolicy::learn(const Transition& t) {
  if (!learn_) return;
  table_.update(state_of(t.obs), t.choice.output, t.reward, state_of(t.next_obs));
}

}  // namespace sar::agents
