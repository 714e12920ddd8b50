#include "engine/agents/rl_policy.h"

#include <cassert>

#include "engine/learning/boltzmann.h"

namespace sar::agents {

std::optional<double> victim_target(const experiment::Observation& obs, const world::World& world) {
  if (obs.pairs.empty()) return std::nullopt;
  for (int p : obs.pairs)
    if (world.pairs[static_cast<std::size_t>(p)].valid) return 1.0;
  return 0.0;
}

RlPolicy::RlPolicy(learning::QLearner& learner, const world::World& world,
                   const LearningConfig& config, std::optional<double> fixed_tau, bool learn,
                   const char* name)
    : learner_(learner), world_(world), fixed_tau_(fixed_tau), learn_(learn), name_(name) {
  assert(learner.motion_actions() == 7);
  weights_[0] = config.forward_weight;  // output 0 is forward (DESIGN.md §6)
  for (int i = 1; i < 7; ++i) weights_[i] = 1.0;
}

Choice RlPolicy::choose(const PolicyInput& input, std::mt19937_64& rng) {
  const Eigen::VectorXd& q = learner_.q(input.state);
  const double tau = fixed_tau_.value_or(input.tau);
  Choice c;
  c.output = learning::boltzmann_select(q.data(), weights_, 7, tau, rng);
  c.action = sim::network_action(c.output);
  c.q = q[c.output];
  c.victim_output = q[learner_.victim_index()];
  return c;
}

void RlPolicy::learn(const Transition& t) {
  if (!learn_) return;
  learner_.update(t.state, t.choice.output, t.reward, t.next_state, victim_target(t.obs, world_));
}

bool RlPolicy::confirms_victim(const Eigen::VectorXd& state) {
  if (fixed_tau_) return true;
  return learner_.victim_here(learner_.q(state));
}

}  // namespace sar::agents
