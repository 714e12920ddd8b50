#include "engine/agents/tabular_policy.h"

#include <cmath>
#include <limits>

namespace sar::agents {
namespace {

constexpr sim::Action kTableActions[3] = {sim::Action::L90, sim::Action::Forward, sim::Action::R90};

}  // namespace

TabularPolicy::TabularPolicy(learning::TabularQ& table, const Config& config, bool learn)
    : table_(table), rewards_(config.rewards), proximity_(config.learning.tabular_proximity), learn_(learn) {}

int TabularPolicy::state_of(const experiment::Observation& obs) const {
  // Three equal sectors of the scan, right to left (paper §III.III).
  sensors::sector_means(obs.scan, 3, thirds_);
  return learning::TabularQ::state_index(obs.bumps.left, obs.bumps.front, obs.bumps.right,
                                         thirds_[2] < proximity_, thirds_[1] < proximity_,
                                         thirds_[0] < proximity_);
}

Choice TabularPolicy::choose(const PolicyInput& input, std::mt19937_64& rng) {
  const int s = state_of(input.obs);
  Choice c;
  c.output = table_.select(s, input.tau, rng);
  c.action = kTableActions[c.output];
  c.q = table_.q(s, c.output);
  c.victim_output = std::numeric_limits<double>::quiet_NaN();
  return c;
}

double TabularPolicy::learning_reward(const Transition& t) const {
  const auto& b = t.next_obs.bumps;
  if (b.any()) return rewards_.bump;
  if (t.choice.action != sim::Action::Forward) return 0.0;
  sensors::sector_means(t.obs.scan, 3, thirds_);
  const bool near = thirds_[0] < proximity_ || thirds_[1] < proximity_ || thirds_[2] < proximity_;
  return near ? rewards_.proximity_penalty : rewards_.forward;
}

void TabularPolicy::learn(const Transition& t) {
  if (!learn_) return;
  table_.update(state_of(t.obs), t.choice.output, t.reward, state_of(t.next_obs));
}

}  // namespace sar::agents
