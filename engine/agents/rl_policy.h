#pragma once
/// RlPolicy: the paper's agent — a Q-network (QLearner) with Boltzmann selection over the seven
/// motion outputs (forward weighted), trained online; with a fixed τ = 1 it is the random walk.

#include <array>
#include <optional>

#include "engine/agents/policy.h"
#include "engine/config/config.h"
#include "engine/learning/q_learner.h"
#include "engine/world/world.h"

namespace sar::agents {

/// The Q-network agent. `learner` is shared (not owned) so a trainer can checkpoint it.
class RlPolicy : public Policy {
 public:
  /// fixed_tau set: that temperature always (the random walk uses 1); learning on or off.
  RlPolicy(learning::QLearner& learner, const world::World& world, const LearningConfig& config,
           std::optional<double> fixed_tau, bool learn, const char* name = "rl");

  const char* name() const override { return name_; }
  Choice choose(const PolicyInput& input, std::mt19937_64& rng) override;
  Choice assess(const PolicyInput& input) override;
  void learn(const Transition& t) override;
  bool learns() const override { return learn_; }
  /// The network's victim output. The random walk (a fixed τ) is a baseline without one: its
  /// untrained output is no classifier.
  std::optional<double> victim_output(const Eigen::VectorXd& state) override;
  bool classifies_victims() const override { return !fixed_tau_; }

 private:
  /// The network's outputs for the input's state and their probabilities (not yet drawn).
  Choice values(const PolicyInput& input);

  learning::QLearner& learner_;
  const world::World& world_;
  std::optional<double> fixed_tau_;
  bool learn_;
  const char* name_;
  std::array<double, sim::kMotions> weights_;  ///< Boltzmann weights of the motion outputs
};

/// Victim output target for a state whose observation saw these pairs: the ground truth of the
/// pair the classifier judges (sensors::nearest_pair), 1 valid, 0 not; none when no pair is in
/// view.
std::optional<double> victim_target(const sensors::Observation& obs, const world::World& world);

}  // namespace sar::agents
