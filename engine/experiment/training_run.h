#pragma once
/// TrainingRun: the training protocol — steps of one episode runner at the τ schedule's
/// temperature, numbered from 1; whenever a step completes exploration the map and pose reset
/// (a new episode) and training goes on; a checkpoint is due every `checkpoint_every` steps.

#include "engine/experiment/episode_runner.h"
#include "engine/learning/boltzmann.h"

namespace sar::experiment {

/// One training step numbered `step` at temperature tau, then a new episode when it completed
/// exploration. The one home of that rule: TrainingRun uses it, and so does the GUI in the modes
/// that do not evaluate.
StepRecord training_step(EpisodeRunner& runner, long step, double tau);

/// A training run of schedule.total_steps() steps. The runner must outlive it.
class TrainingRun {
 public:
  /// checkpoint_every: checkpoint_due() every that many steps (0: never).
  TrainingRun(EpisodeRunner& runner, const learning::TauSchedule& schedule,
              long checkpoint_every = 0);

  /// Starts at step 1 in a new episode.
  void start();
  /// Goes on after `done` steps, in the episode the runner holds (restored from a checkpoint, or
  /// started by the caller).
  void resume(long done);

  /// True once every planned step is taken.
  bool finished() const { return done_ >= schedule_.total_steps(); }
  /// Takes the next step at the schedule's temperature.
  StepRecord step();

  /// Steps taken, counting those before a resume.
  long steps_done() const { return done_; }
  /// Episodes that completed exploration since start() or resume().
  int completed_episodes() const { return completed_; }
  /// True when the step just taken is one a checkpoint is due after.
  bool checkpoint_due() const { return every_ > 0 && done_ > 0 && done_ % every_ == 0; }
  /// The τ schedule.
  const learning::TauSchedule& schedule() const { return schedule_; }

 private:
  EpisodeRunner& runner_;
  learning::TauSchedule schedule_;
  long every_;
  long done_ = 0;
  int completed_ = 0;
};

}  // namespace sar::experiment
