#include "engine/experiment/training_run.h"

#include <utility>

#include "engine/core/error.h"
#include "engine/experiment/episode_goal.h"

namespace sar::experiment {

bool training_episode_over(const EpisodeRunner& runner, const StepRecord& r) {
  const long cap = runner.config().episode.train_max_steps;
  if (runner.policy().done() || (cap > 0 && runner.episode_steps() >= cap)) return true;
  // A search world's episode is over once every victim is found (when their number is known);
  // the paper's training episode, once exploration completes.
  if (runner.world().has_victim_tags())
    return goal_ends_episode(runner.config()) && runner.all_pairs_found();
  return r.exploration_complete;
}

StepRecord training_step(EpisodeRunner& runner, long step, double tau) {
  StepRecord r = runner.step(step, tau);
  if (training_episode_over(runner, r)) runner.reset_episode();
  return r;
}

TrainingRun::TrainingRun(EpisodeRunner& runner, const learning::TauSchedule& schedule,
                         long checkpoint_every)
    : TrainingRun(std::vector<EpisodeRunner*>{&runner}, schedule, checkpoint_every) {}

TrainingRun::TrainingRun(std::vector<EpisodeRunner*> runners, const learning::TauSchedule& schedule,
                         long checkpoint_every)
    : runners_(std::move(runners)), schedule_(schedule), every_(checkpoint_every) {
  if (runners_.empty()) throw LogicError("TrainingRun: no runner to train in");
  for (const EpisodeRunner* r : runners_)
    if (!r) throw LogicError("TrainingRun: a null runner");
}

void TrainingRun::start() {
  current_ = 0;
  runners_[current_]->reset_episode();
  done_ = 0;
  completed_ = ended_ = 0;
}

void TrainingRun::resume(long done) {
  current_ = 0;
  done_ = done;
  completed_ = ended_ = 0;
}

StepRecord TrainingRun::step() {
  const long step = done_ + 1;
  EpisodeRunner& runner = *runners_[current_];
  StepRecord r = runner.step(step, schedule_.at(step - 1));
  done_ = step;
  if (r.exploration_complete) ++completed_;
  if (training_episode_over(runner, r)) {
    ++ended_;
    current_ = (current_ + 1) % runners_.size();
    runners_[current_]->reset_episode();
  }
  return r;
}

}  // namespace sar::experiment
