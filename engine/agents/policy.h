#pragma once
/// Policy: what chooses the robot's next action — the RL agent, the random walk, the tabular
/// learner, frontier exploration, and (later) teleoperation.

#include <random>

#include <Eigen/Core>

#include "engine/experiment/step_sensing.h"
#include "engine/mapping/costmap.h"
#include "engine/sim/action.h"

namespace sar::agents {

/// What a policy sees when it chooses.
struct PolicyInput {
  const Eigen::VectorXd& state;            ///< the 44 inputs of the current state
  const experiment::Observation& obs;      ///< the observation they were encoded from
  double tau;                              ///< Boltzmann temperature for this step
  const mapping::Costmap* costmap = nullptr;  ///< the episode's map after that observation (map-based policies)
};

/// A policy's choice, with what the logs show about it.
struct Choice {
  sim::Action action = sim::Action::Forward;
  int output = 0;              ///< index of the chosen output (network or table column)
  double q = 0.0;              ///< the chosen action's value (NaN when the policy has none)
  double victim_output = 0.0;  ///< the network's victim output (NaN when the policy has none)
};

/// One transition to learn from.
struct Transition {
  const Eigen::VectorXd& state;
  const experiment::Observation& obs;       ///< observation of `state`
  const Choice& choice;
  double reward;
  const Eigen::VectorXd& next_state;
  const experiment::Observation& next_obs;  ///< observation of `next_state`
};

/// The interface every agent implements.
class Policy {
 public:
  virtual ~Policy() = default;
  /// "rl", "random", "tabular", ...
  virtual const char* name() const = 0;
  /// Chooses the next action.
  virtual Choice choose(const PolicyInput& input, std::mt19937_64& rng) = 0;
  /// Learns from a transition (fixed policies ignore it).
  virtual void learn(const Transition& /*t*/) {}
  /// A policy that judges victims itself (the RL agent's victim output) says whether a valid
  /// pair in view counts as discovered in `state`; baselines count the detection itself.
  virtual bool confirms_victim(const Eigen::VectorXd& /*state*/) { return true; }
  /// Called at the start of every episode.
  virtual void reset_episode() {}
  /// True once the policy has nothing left to do this episode (the frontier agent: no frontier
  /// left); the episode loop then ends the episode. Decided in choose(), so the step on which it
  /// turns true has already been taken.
  virtual bool done() const { return false; }
  /// The reward the policy learns from; t.reward is the shared reward model's total. The tabular
  /// learner replaces it with the paper's collision-only reward.
  virtual double learning_reward(const Transition& t) const { return t.reward; }
};

}  // namespace sar::agents
