#include "engine/experiment/training_run.h"

namespace sar::experiment {

StepRecord training_step(EpisodeRunner& runner, long step, double tau) {
  StepRecord r = runner.step(step, tau);
  if (r.exploration_complete) runner.reset_episode();
  return r;
}

TrainingRun::TrainingRun(EpisodeRunner& runner, const learning::TauSchedule& schedule,
                         long checkpoint_every)
    : runner_(runner), schedule_(schedule), every_(checkpoint_every) {}

void TrainingRun::start() {
  runner_.reset_episode();
  done_ = 0;
  completed_ = 0;
}

void TrainingRun::resume(long done) {
  done_ = done;
  completed_ = 0;
}

StepRecord TrainingRun::step() {
  const long step = done_ + 1;
  StepRecord r = training_step(runner_, step, schedule_.at(step - 1));
  done_ = step;
  if (r.exploration_complete) ++completed_;
  return r;
}

}  // namespace sar::experiment
