#pragma once
/// Packing a learning agent (Q-network or table, action RNG, τ schedule, counters) into a
/// Checkpoint and back, with the checks that keep a resume honest.

#include <random>
#include <string>

#include "engine/config/config.h"
#include "engine/learning/boltzmann.h"
#include "engine/learning/checkpoint.h"
#include "engine/learning/goal_learner.h"
#include "engine/learning/q_learner.h"
#include "engine/learning/tabular_q.h"

namespace sar::experiment {

class EpisodeRunner;

/// The learner a run trains: "rl" (the Q-network), "tabular" or "searcher".
struct AgentState {
  std::string policy = "rl";
  learning::QLearner* network = nullptr;      ///< used when policy == "rl"
  learning::TabularQ* table = nullptr;        ///< used when policy == "tabular"
  std::mt19937_64* rng = nullptr;             ///< action-selection generator
  learning::GoalLearner* searcher = nullptr;  ///< used when policy == "searcher"
};

/// A checkpoint of the agent's learner and generator alone (no schedule, counters or episode):
/// a trained agent kept for other runs to evaluate.
learning::Checkpoint agent_checkpoint(const Config& config, const AgentState& agent);
/// A checkpoint of the agent after `step` steps of `episode` episodes under schedule, with the
/// episode the runner is in (its snapshot), so that a resume goes on step for step.
learning::Checkpoint make_checkpoint(const Config& config, const AgentState& agent,
                                     const learning::TauSchedule& schedule, long step, int episode,
                                     const EpisodeRunner& runner);
/// Restores a checkpoint into agent; throws sar::Error naming path when it does not fit: another
/// policy, other layer sizes, or (when require_same_config) a run made with another config.
void restore_checkpoint(const learning::Checkpoint& ckpt, const std::string& path,
                        const Config& config, AgentState& agent, bool require_same_config);

}  // namespace sar::experiment
