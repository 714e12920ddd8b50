#pragma once
/// EvaluationEpisode: the evaluation protocol — one episode from the world's start pose with a
/// fresh map, stepped until its goal is met (experiment/episode_goal.h: every victim found in a
/// search world, exploration complete and every valid pair found in a pair world; with
/// episode.victims "known" only), the policy has nothing left to do (the frontier agent: no
/// frontier; the searcher's stop), or the step limit; with the measures
/// every result reports (steps to explore, steps to all pairs, the pairs and the victim
/// classifier by VictimTally's one rule, bumped steps, curves).

#include <vector>

#include "engine/core/pose2.h"
#include "engine/experiment/episode_runner.h"

namespace sar::experiment {

/// What an evaluation episode measured.
struct EvaluationMeasures {
  long steps = 0;                ///< steps taken
  long steps_to_explore = -1;    ///< first step with exploration complete, -1 never
  long steps_to_all_pairs = -1;  ///< first step with every valid pair found, -1 never
  int bumped_steps = 0;          ///< steps during which a bumper was pressed
  bool policy_done = false;  ///< it ended because the policy had nothing left to do (or stopped)
  std::vector<double> coverage_curve;  ///< coverage after each step
  std::vector<int> pairs_curve;        ///< valid pairs found after each step
  std::vector<Pose2> trail;            ///< the start pose, then the pose after each step
  /// The episode's pairs and classifier; the first observation is step 0. A physics reset sends
  /// the robot back to the start but keeps what the evaluation had found.
  VictimTally victims;

  explicit EvaluationMeasures(const world::World& world) : victims(world) {}
};

/// One evaluation episode of at most max_steps steps. The runner must outlive it.
class EvaluationEpisode {
 public:
  EvaluationEpisode(EpisodeRunner& runner, long max_steps);

  /// A new episode at the start pose; the measures start from nothing.
  void start();
  /// The next step at temperature tau; its record is numbered `number` (by default the
  /// episode's step count). A physics reset restarts the runner's episode, not the measures.
  StepRecord step(double tau);
  StepRecord step(double tau, long number);
  /// True once the goal ends the episode, the policy is done, or max_steps steps are taken.
  bool done() const;

  const EvaluationMeasures& measures() const { return m_; }

 private:
  /// The goal is met and ends the episode.
  bool goal_over() const;
  EpisodeRunner& runner_;
  long max_steps_;
  EvaluationMeasures m_;
};

}  // namespace sar::experiment
