#include "engine/learning/q_learner.h"

#include <cassert>
#include <string>
#include <vector>

#include "engine/core/error.h"

namespace sar::learning {

namespace {

std::vector<int> network_layers(const LearningConfig& config, int inputs, int outputs) {
  if (outputs < 2)
    throw LogicError("Q-network: need at least one motion output and the victim output, got " +
                     std::to_string(outputs) + " outputs");
  std::vector<int> layers{inputs};
  layers.insert(layers.end(), config.hidden.begin(), config.hidden.end());
  layers.push_back(outputs);
  return layers;
}

int inputs_or_state(const LearningConfig& config, int inputs) {
  return inputs < 0 ? state_inputs(config) : inputs;
}

}  // namespace

QLearner::QLearner(const LearningConfig& config, std::uint64_t seed, int inputs, int outputs)
    : config_(config),
      network_(network_layers(config, inputs_or_state(config, inputs), outputs), seed),
      replay_(inputs_or_state(config, inputs), config.replay > 0 ? config.replay_capacity : 0,
              seed ^ 0x9E3779B97F4A7C15ULL),
      target_(Eigen::VectorXd::Zero(outputs)) {}

const Eigen::VectorXd& QLearner::q(const Eigen::VectorXd& s) { return network_.forward(s); }

double QLearner::q_target(double q_sa, double reward, double max_next) const {
  return (1.0 - config_.alpha_rl) * q_sa + config_.alpha_rl * (reward + config_.gamma * max_next);
}

QUpdate QLearner::update(const Eigen::VectorXd& s, int action, double reward,
                         const Eigen::VectorXd& s_next, std::optional<double> victim_target) {
  const QUpdate out = train_on(s, action, reward, s_next, victim_target);
  if (config_.replay <= 0) return out;
  replay_.add(s, action, reward, s_next, victim_target);
  for (int k = 0; k < config_.replay; ++k) {
    const int i = replay_.sample();
    s_ = replay_.state(i);
    s_next_ = replay_.next_state(i);
    train_on(s_, replay_.action(i), replay_.reward(i), s_next_, replay_.victim_target(i));
  }
  return out;
}

QUpdate QLearner::train_on(const Eigen::VectorXd& s, int action, double reward,
                           const Eigen::VectorXd& s_next, std::optional<double> victim_target) {
  assert(action >= 0 && action < motion_actions());
  QUpdate out;
  out.max_next = network_.forward(s_next).head(motion_actions()).maxCoeff();

  // Every output not being taught keeps its current value as target, so it adds no error.
  target_ = network_.forward(s);
  out.q_before = target_[action];
  out.target = q_target(out.q_before, reward, out.max_next);
  target_[action] = out.target;
  if (victim_target) target_[victim_index()] = *victim_target;

  network_.train(s, target_, config_.alpha_nn, config_.beta_nn);
  out.q_after = network_.forward(s)[action];
  return out;
}

}  // namespace sar::learning
