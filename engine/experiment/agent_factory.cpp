#include "engine/experiment/agent_factory.h"

#include <optional>

#include "engine/agents/frontier_policy.h"
#include "engine/agents/rl_policy.h"
#include "engine/agents/searcher_policy.h"
#include "engine/agents/tabular_policy.h"
#include "engine/core/error.h"

namespace sar::experiment {

const std::vector<std::string>& policy_names() {
  static const std::vector<std::string> names = {
      "rl", "random", "tabular", "frontier", "frontier-search", "searcher", "frontier-features"};
  return names;
}

std::string learner_of(const std::string& policy) {
  if (policy == "rl" || policy == "random") return "rl";
  if (policy == "tabular") return "tabular";
  if (policy == "searcher") return "searcher";
  if (policy == "frontier" || policy == "frontier-search" || policy == "frontier-features")
    return "";
  std::string known;
  for (const std::string& n : policy_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown policy '" + policy + "' (known: " + known + ")");
}

void Learners::add_for(const std::string& policy, const Config& config, std::uint64_t seed) {
  const std::string learner = learner_of(policy);
  if (learner == "rl" && !network)
    network = std::make_unique<learning::QLearner>(config.learning, seed);
  if (learner == "tabular" && !table) table = std::make_unique<learning::TabularQ>(config.learning);
  if (learner == "searcher" && !searcher)
    searcher = std::make_unique<learning::GoalLearner>(config.searcher,
                                                       agents::SearcherPolicy::kInputs, seed);
}

Learners Learners::copy() const {
  Learners c;
  if (network) c.network = std::make_unique<learning::QLearner>(*network);
  if (table) c.table = std::make_unique<learning::TabularQ>(*table);
  if (searcher) c.searcher = std::make_unique<learning::GoalLearner>(*searcher);
  return c;
}

std::unique_ptr<agents::Policy> make_policy(const std::string& name, Learners& learners,
                                            const world::World& world, const Config& config,
                                            bool learn) {
  const std::string learner = learner_of(name);
  if (learner == "rl" && !learners.network)
    throw LogicError("make_policy: '" + name + "' needs a network (Learners::add_for)");
  if (learner == "tabular" && !learners.table)
    throw LogicError("make_policy: 'tabular' needs a table (Learners::add_for)");
  if (learner == "searcher" && !learners.searcher)
    throw LogicError("make_policy: 'searcher' needs its network (Learners::add_for)");
  if (name == "searcher")
    return std::make_unique<agents::SearcherPolicy>(learners.searcher.get(), world, config,
                                                    agents::SearcherPolicy::Mode::Learned, learn);
  if (name == "frontier-features")
    return std::make_unique<agents::SearcherPolicy>(nullptr, world, config,
                                                    agents::SearcherPolicy::Mode::Oracle, false);
  if (name == "frontier" || name == "frontier-search")
    return std::make_unique<agents::FrontierPolicy>(config, name == "frontier-search");
  if (name == "tabular")
    return std::make_unique<agents::TabularPolicy>(*learners.table, config, learn);
  // The paper's random walk is the RL agent acting at τ = 1 (§IV.III).
  const bool random = name == "random";
  return std::make_unique<agents::RlPolicy>(*learners.network, world, config.learning,
                                            random ? std::optional<double>(1.0) : std::nullopt,
                                            learn, random ? "random" : "rl");
}

AgentState Agent::state(std::mt19937_64* rng) {
  return AgentState{learner(), learners.network.get(), learners.table.get(), rng,
                    learners.searcher.get()};
}

Agent make_agent(const std::string& name, const world::World& world, const Config& config,
                 std::uint64_t seed, bool learn) {
  Agent a;
  a.name = name;
  a.learners.add_for(name, config, seed);
  a.policy = make_policy(name, a.learners, world, config, learn);
  return a;
}

}  // namespace sar::experiment
