#pragma once
/// TrainingRun: the training protocol — steps at the τ schedule's temperature, numbered from 1;
/// whenever a step ends its episode (exploration completed, or episode.train_max_steps reached)
/// the map and pose reset (a new episode) and training goes on; a checkpoint is due every
/// `checkpoint_every` steps. Given several runners (a world mix, one runner per world sharing
/// one learner), the episodes cycle through them in order.

#include <vector>

#include "engine/experiment/episode_runner.h"
#include "engine/learning/boltzmann.h"

namespace sar::experiment {

/// True when the step just taken (its record r) ended the training episode: the policy is done,
/// the episode has run episode.train_max_steps steps (when that is above 0), or — in a search
/// world with episode.victims "known" — every victim is found, or — in a pair world — it
/// completed exploration.
bool training_episode_over(const EpisodeRunner& runner, const StepRecord& r);

/// One training step numbered `step` at temperature tau, then a new episode when it ended the
/// episode (training_episode_over). The one home of that rule for one world: TrainingRun uses
/// it, and so does the GUI in the modes that do not evaluate.
StepRecord training_step(EpisodeRunner& runner, long step, double tau);

/// A training run of schedule.total_steps() steps. The runners must outlive it.
class TrainingRun {
 public:
  /// checkpoint_every: checkpoint_due() every that many steps (0: never).
  TrainingRun(EpisodeRunner& runner, const learning::TauSchedule& schedule,
              long checkpoint_every = 0);
  /// Episodes cycle through runners (at least one) in order, the first episode in the first.
  TrainingRun(std::vector<EpisodeRunner*> runners, const learning::TauSchedule& schedule,
              long checkpoint_every = 0);

  /// Starts at step 1 in a new episode of the first runner.
  void start();
  /// Goes on after `done` steps, in the episode the first runner holds (restored from a
  /// checkpoint, or started by the caller).
  void resume(long done);

  /// True once every planned step is taken.
  bool finished() const { return done_ >= schedule_.total_steps(); }
  /// Takes the next step at the schedule's temperature.
  StepRecord step();

  /// Steps taken, counting those before a resume.
  long steps_done() const { return done_; }
  /// Episodes that completed exploration since start() or resume().
  int completed_episodes() const { return completed_; }
  /// Episodes that ended (completed, or cut at episode.train_max_steps) since start() or resume().
  int ended_episodes() const { return ended_; }
  /// The runner the next step is taken in.
  EpisodeRunner& runner() const { return *runners_[current_]; }
  /// True when the step just taken is one a checkpoint is due after.
  bool checkpoint_due() const { return every_ > 0 && done_ > 0 && done_ % every_ == 0; }
  /// The τ schedule.
  const learning::TauSchedule& schedule() const { return schedule_; }

 private:
  std::vector<EpisodeRunner*> runners_;
  std::size_t current_ = 0;
  learning::TauSchedule schedule_;
  long every_;
  long done_ = 0;
  int completed_ = 0;
  int ended_ = 0;
};

}  // namespace sar::experiment
