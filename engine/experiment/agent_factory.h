#pragma once
/// Building an agent from its name: the one place that knows what "rl", "random", "tabular" and
/// "frontier" stand for — which learner each acts with and which policy acts.

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "engine/agents/policy.h"
#include "engine/config/config.h"
#include "engine/experiment/agent_checkpoint.h"
#include "engine/learning/goal_learner.h"
#include "engine/learning/q_learner.h"
#include "engine/learning/tabular_q.h"
#include "engine/world/world.h"

namespace sar::experiment {

/// The policies an agent can be built as: "rl", "random", "tabular", "frontier",
/// "frontier-search", "searcher", "frontier-features".
const std::vector<std::string>& policy_names();

/// The learner `policy` acts with, which is what a checkpoint of it holds: "rl" (the Q-network,
/// which the random walk acts with too), "tabular", "searcher" (the searcher's goal network and
/// classifier), or "" (frontier, frontier-search, frontier-features: they learn nothing).
/// Throws sar::Error naming the known policies for an unknown name.
std::string learner_of(const std::string& policy);

/// The learners policies act with. Policies refer to them and do not own them, so that several
/// policies can share one (the GUI's train, evaluate and random-walk modes share the network) and
/// a checkpoint can pack them.
struct Learners {
  std::unique_ptr<learning::QLearner> network;
  std::unique_ptr<learning::TabularQ> table;
  std::unique_ptr<learning::GoalLearner> searcher;

  /// Adds the learner `policy` acts with, unless it is there: a network with weights from seed,
  /// or an all-zero table.
  void add_for(const std::string& policy, const Config& config, std::uint64_t seed);
  /// A deep copy (each learner copied).
  Learners copy() const;
};

/// The policy `name` acting with learners' learner (add_for(name) first). `learn` switches online
/// learning for the learners; the random walk is the network at a fixed τ = 1; the frontier agent
/// never learns. Throws sar::Error naming the known policies for an unknown name.
std::unique_ptr<agents::Policy> make_policy(const std::string& name, Learners& learners,
                                            const world::World& world, const Config& config,
                                            bool learn);

/// An agent built by name: its learner and the policy acting with it.
struct Agent {
  std::string name;  ///< one of policy_names()
  Learners learners;
  std::unique_ptr<agents::Policy> policy;

  /// The learner a checkpoint of this agent holds ("" for frontier).
  std::string learner() const { return learner_of(name); }
  /// What a checkpoint packs; rng is the action generator to save with it (nullptr: none).
  AgentState state(std::mt19937_64* rng);
};

/// A fresh agent `name` (learner weights from seed); see make_policy for `learn`.
Agent make_agent(const std::string& name, const world::World& world, const Config& config,
                 std::uint64_t seed, bool learn);

}  // namespace sar::experiment
