#pragma once
/// When an episode has done its job (episode.victims, docs/architecture.md §9): one rule for
/// evaluation and training.
///
/// The goal of an episode is every victim found in a search world (victim tags), and exploration
/// complete with every valid pair found in the paper's pair worlds. With episode.victims "known"
/// an evaluation ends once the goal is met; with "unknown" the agent is not told the number of
/// victims, so no count can end it: it ends when the policy stops (the searcher's stop choice,
/// the baselines' "nothing left to search") or at the step limit.

#include "engine/config/config.h"
#include "engine/world/world.h"

namespace sar::experiment {

/// True when the episode's goal is met.
inline bool episode_goal_met(const world::World& world, bool explored, bool all_found) {
  return world.has_victim_tags() ? all_found : explored && all_found;
}

/// True when meeting the goal ends the episode (episode.victims "known").
inline bool goal_ends_episode(const Config& config) { return config.episode.victims == "known"; }

}  // namespace sar::experiment
