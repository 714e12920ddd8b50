#include "engine/agents/rl_policy.h"

#include "engine/core/error.h"
#include "engine/learning/boltzmann.h"

namespace sar::agents {

static_assert(learning::QLearner::kDefaultOutputs == sim::kMotions + 1,
              "the network's outputs are the motions and the victim output");

std::optional<double> victim_target(const sensors::Observation& obs, const world::World& world) {
  const int p = sensors::nearest_pair(obs);
  if (p < 0) return std::nullopt;
  return world.pairs[static_cast<std::size_t>(p)].valid ? 1.0 : 0.0;
}

RlPolicy::RlPolicy(learning::QLearner& learner, const world::World& world,
                   const LearningConfig& config, std::optional<double> fixed_tau, bool learn,
                   const char* name)
    : learner_(learner), world_(world), fixed_tau_(fixed_tau), learn_(learn), name_(name) {
  if (learner.motion_actions() != sim::kMotions)
    throw LogicError("RlPolicy: the network has " + std::to_string(learner.motion_actions()) +
                     " motion outputs, the action set " + std::to_string(sim::kMotions));
  weights_.fill(1.0);
  weights_[0] = config.forward_weight;  // output 0 is forward
}

Choice RlPolicy::values(const PolicyInput& input) {
  const Eigen::VectorXd& q = learner_.q(input.state);
  Choice c;
  c.tau = fixed_tau_.value_or(input.tau);
  c.values.assign(q.data(), q.data() + q.size());
  c.victim_output = q[learner_.victim_index()];
  c.probabilities.resize(sim::kMotions);
  return c;
}

Choice RlPolicy::assess(const PolicyInput& input) {
  Choice c = values(input);
  learning::boltzmann_probabilities(c.values.data(), weights_.data(), sim::kMotions, c.tau,
                                    c.probabilities.data());
  return c;
}

Choice RlPolicy::choose(const PolicyInput& input, std::mt19937_64& rng) {
  Choice c = values(input);
  c.output = learning::boltzmann_select(c.values.data(), weights_.data(), sim::kMotions, c.tau, rng,
                                        c.probabilities.data());
  c.action = sim::network_action(c.output);
  c.q = c.values[static_cast<std::size_t>(c.output)];
  return c;
}

void RlPolicy::learn(const Transition& t) {
  if (!learn_) return;
  learner_.update(t.state, t.choice.output, t.reward, t.next_state, victim_target(t.obs, world_));
}

std::optional<double> RlPolicy::victim_output(const Eigen::VectorXd& state) {
  if (!classifies_victims()) return std::nullopt;
  return learner_.q(state)[learner_.victim_index()];
}

}  // namespace sar::agents
