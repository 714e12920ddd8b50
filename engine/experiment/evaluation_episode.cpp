#include "engine/experiment/evaluation_episode.h"

namespace sar::experiment {

EvaluationEpisode::EvaluationEpisode(EpisodeRunner& runner, long max_steps)
    : runner_(runner), max_steps_(max_steps) {}

void EvaluationEpisode::start() {
  runner_.reset_episode();
  m_ = EvaluationMeasures{};
  m_.coverage_curve.reserve(static_cast<std::size_t>(max_steps_));
  m_.victims_curve.reserve(static_cast<std::size_t>(max_steps_));
  m_.trail.reserve(static_cast<std::size_t>(max_steps_) + 1);
  m_.trail.push_back(runner_.observation().pose);
}

StepRecord EvaluationEpisode::step(double tau) { return step(tau, m_.steps + 1); }

StepRecord EvaluationEpisode::step(double tau, long number) {
  const StepRecord r = runner_.step(number, tau);
  const long step = ++m_.steps;
  m_.coverage_curve.push_back(r.coverage);
  m_.victims_curve.push_back(r.victims);
  m_.trail.push_back(r.pose);
  if (r.bumps.any()) ++m_.bumped_steps;
  if (m_.steps_to_explore < 0 && r.exploration_complete) m_.steps_to_explore = step;
  if (m_.steps_to_victims < 0 && runner_.all_victims_found()) m_.steps_to_victims = step;
  // Both goals met ends the episode first; only otherwise does it end for the policy.
  const bool goals = m_.steps_to_explore > 0 && m_.steps_to_victims > 0;
  if (!goals && runner_.policy().done()) m_.policy_done = true;
  return r;
}

bool EvaluationEpisode::done() const {
  return (m_.steps_to_explore > 0 && m_.steps_to_victims > 0) || m_.policy_done ||
         m_.steps >= max_steps_;
}

}  // namespace sar::experiment
