#include "engine/experiment/evaluation_episode.h"

#include "engine/experiment/episode_goal.h"

namespace sar::experiment {

EvaluationEpisode::EvaluationEpisode(EpisodeRunner& runner, long max_steps)
    : runner_(runner), max_steps_(max_steps), m_(runner.victims().world()) {}

void EvaluationEpisode::start() {
  runner_.reset_episode();
  m_ = EvaluationMeasures(runner_.victims().world());
  m_.victims = runner_.victims();  // the first observation's pairs, at step 0
  m_.coverage_curve.reserve(static_cast<std::size_t>(max_steps_));
  m_.pairs_curve.reserve(static_cast<std::size_t>(max_steps_));
  m_.trail.reserve(static_cast<std::size_t>(max_steps_) + 1);
  m_.trail.push_back(runner_.observation().pose);
}

StepRecord EvaluationEpisode::step(double tau) { return step(tau, m_.steps + 1); }

StepRecord EvaluationEpisode::step(double tau, long number) {
  const StepRecord r = runner_.step(number, tau);
  const long step = ++m_.steps;
  // A dropped step (physics reset) saw nothing: its record describes the new episode's start.
  if (!r.physics_reset) {
    m_.victims.observe(step, r.pairs_in_view, r.genuine_pairs, r.judged_pair, r.sighting_output);
    m_.victims.observe_tags(step, runner_.observation().tags);
  }
  m_.coverage_curve.push_back(r.coverage);
  m_.pairs_curve.push_back(m_.victims.pairs_found());
  m_.trail.push_back(r.pose);
  if (r.bumps.any()) ++m_.bumped_steps;
  if (m_.steps_to_explore < 0 && r.exploration_complete) m_.steps_to_explore = step;
  if (m_.steps_to_all_pairs < 0 && m_.victims.all_found()) m_.steps_to_all_pairs = step;
  if (!goal_over() && runner_.policy().done()) m_.policy_done = true;
  return r;
}

bool EvaluationEpisode::goal_over() const {
  return goal_ends_episode(runner_.config()) &&
         episode_goal_met(runner_.world(), m_.steps_to_explore > 0, m_.steps_to_all_pairs > 0);
}

bool EvaluationEpisode::done() const {
  return goal_over() || m_.policy_done || m_.steps >= max_steps_;
}

}  // namespace sar::experiment
