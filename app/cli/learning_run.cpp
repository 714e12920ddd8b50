#include "app/cli/learning_run.h"

#include "engine/agents/frontier_policy.h"
#include "engine/agents/rl_policy.h"
#include "engine/agents/tabular_policy.h"
#include "engine/core/error.h"

namespace sar::cli {

experiment::AgentState Agent::state(std::mt19937_64& rng) {
  return experiment::AgentState{learner, network.get(), table.get(), &rng};
}

Agent make_agent(const Scene& scene, const std::string& policy, std::uint64_t seed, bool learn) {
  Agent a;
  if (policy == "tabular") {
    a.learner = "tabular";
    a.table = std::make_unique<learning::TabularQ>(scene.config.learning);
    a.policy = std::make_unique<agents::TabularPolicy>(*a.table, scene.config, learn);
    return a;
  }
  if (policy == "frontier") {
    // A fixed planner, nothing to learn or checkpoint.
    a.learner = "frontier";
    a.policy = std::make_unique<agents::FrontierPolicy>(scene.config);
    return a;
  }
  if (policy != "rl" && policy != "random")
    throw Error("--policy: '" + policy + "' is not rl, random, tabular or frontier");
  a.learner = "rl";
  a.network = std::make_unique<learning::QLearner>(scene.config.learning, seed);
  // The paper's random walk is the RL agent run with tau = 1 (§IV.III).
  const std::optional<double> tau = policy == "random" ? std::optional<double>(1.0) : std::nullopt;
  a.policy = std::make_unique<agents::RlPolicy>(*a.network, scene.world, scene.config.learning, tau, learn,
                                                policy == "random" ? "random" : "rl");
  return a;
}

}  // namespace sar::cli
