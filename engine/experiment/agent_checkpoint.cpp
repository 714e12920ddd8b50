#include "engine/experiment/agent_checkpoint.h"

#include "engine/config/config_hash.h"
#include "engine/core/error.h"
#include "engine/experiment/episode_runner.h"

namespace sar::experiment {

learning::Checkpoint agent_checkpoint(const Config& config, const AgentState& agent) {
  learning::Checkpoint c;
  c.config_hash = config_hash(config);
  c.policy = agent.policy;
  if (agent.policy == "tabular") {
    learning::pack_tabular(*agent.table, c);
  } else if (agent.policy == "searcher") {
    learning::pack_mlp(agent.searcher->network(), c);
    c.learner_state = agent.searcher->save();
  } else {
    learning::pack_mlp(agent.network->network(), c);
    c.replay = agent.network->replay().save();
  }
  if (agent.rng != nullptr) c.rng_state = learning::rng_state(*agent.rng);
  return c;
}

learning::Checkpoint make_checkpoint(const Config& config, const AgentState& agent,
                                     const learning::TauSchedule& schedule, long step, int episode,
                                     const EpisodeRunner& runner) {
  learning::Checkpoint c = agent_checkpoint(config, agent);
  c.step = static_cast<std::uint64_t>(step);
  c.episode = static_cast<std::uint64_t>(episode);
  c.tau_max = schedule.tau_max();
  c.tau_min = schedule.tau_min();
  c.schedule_steps = schedule.total_steps();
  c.episode_state = encode_episode(runner.snapshot());
  return c;
}

void restore_checkpoint(const learning::Checkpoint& ckpt, const std::string& path,
                        const Config& config, AgentState& agent, bool require_same_config) {
  if (ckpt.policy != agent.policy)
    throw InputError(path + ": a checkpoint of a '" + ckpt.policy + "' learner, not '" +
                     agent.policy + "'");
  if (require_same_config && ckpt.config_hash != config_hash(config))
    throw InputError(
        path + ": written with a different config; resume with the config it was trained with");
  if (agent.policy == "tabular") {
    try {
      learning::unpack_tabular(ckpt, *agent.table);
    } catch (const Error& e) {
      throw InputError(path + ": " + e.what());
    }
  } else if (agent.policy == "searcher") {
    learning::check_compatible(ckpt, agent.searcher->network().layers(), path);
    learning::unpack_mlp(ckpt, agent.searcher->network());
    agent.searcher->restore(ckpt.learner_state, path);
  } else {
    learning::check_compatible(ckpt, agent.network->network().layers(), path);
    learning::unpack_mlp(ckpt, agent.network->network());
    try {
      agent.network->replay().restore(ckpt.replay);
    } catch (const Error& e) {
      throw InputError(path + ": " + e.what());
    }
  }
  if (agent.rng != nullptr && !ckpt.rng_state.empty())
    learning::restore_rng(ckpt.rng_state, *agent.rng, path);
}

}  // namespace sar::experiment
