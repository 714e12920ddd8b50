#pragma once
/// The pieces `sar train` and `sar eval` share: the agent (network or table) and its policy.

#include <memory>
#include <optional>
#include <string>

#include "app/cli/common.h"
#include "engine/agents/policy.h"
#include "engine/experiment/agent_checkpoint.h"
#include "engine/learning/q_learner.h"
#include "engine/learning/tabular_q.h"

namespace sar::cli {

/// A learner and the policy that acts with it.
struct Agent {
  std::unique_ptr<learning::QLearner> network;
  std::unique_ptr<learning::TabularQ> table;
  std::unique_ptr<agents::Policy> policy;
  std::string learner;  ///< "rl" or "tabular": what a checkpoint holds ("frontier": none)

  /// The state a checkpoint packs; rng is the episode runner's.
  experiment::AgentState state(std::mt19937_64& rng);
};

/// The agent for policy "rl", "random", "tabular" or "frontier" (no learner); `learn` switches
/// online learning; the random walk fixes tau = 1.
Agent make_agent(const Scene& scene, const std::string& policy, std::uint64_t seed, bool learn);

}  // namespace sar::cli
