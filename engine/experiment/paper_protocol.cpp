#include "engine/experiment/paper_protocol.h"

#include <memory>

#include "engine/core/error.h"
#include "engine/experiment/agent_factory.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/evaluation_episode.h"
#include "engine/experiment/training_run.h"
#include "engine/learning/boltzmann.h"

namespace sar::experiment {

std::vector<Arm> paper_arms() {
  return {{"rl-250", "rl", 250},       {"rl-500", "rl", 500},
          {"rl-1000", "rl", 1000},     {"random", "random", 0},
          {"frontier", "frontier", 0}, {"rl-1000-blind", "rl", 1000, true}};
}

Arm arm_named(const std::string& name) {
  std::string names;
  for (const Arm& a : paper_arms()) {
    if (a.name == name) return a;
    names += (names.empty() ? "" : ", ") + a.name;
  }
  throw InputError("unknown arm '" + name + "' (known: " + names + ")");
}

Config arm_config(const Config& config, const Arm& arm) {
  Config c = config;
  if (arm.blind) {
    c.learning.tag_inputs = "none";
    c.rewards.victim = 0.0;
  }
  return c;
}

RunResult run_arm(const world::World& world, const Config& base, sensors::Sensors& sensors,
                  const Arm& arm, std::uint64_t seed, long max_steps, const RunProgress& progress) {
  const Config config = arm_config(base, arm);  // the runners keep a reference to it
  const long total = arm.train_steps + max_steps;
  if (arm.train_steps > 0 && learner_of(arm.policy) != "rl")
    throw InputError("arm '" + arm.name + "': only the RL agent trains");
  Learners learners;
  learners.add_for(arm.policy, config.learning, seed);

  int training_resets = 0;
  if (arm.train_steps > 0) {
    const std::unique_ptr<agents::Policy> trainee =
        make_policy("rl", learners, world, config, true);
    EpisodeRunner runner(world, config, sensors, *trainee, seed);
    TrainingRun training(runner, learning::TauSchedule(config.learning.tau_max,
                                                       config.learning.tau_min, arm.train_steps));
    training.start();
    while (!training.finished()) {
      training.step();
      const long step = training.steps_done();
      if (progress && (step % 25 == 0 || step == arm.train_steps)) progress(step, total);
    }
    training_resets = runner.physics_resets();
  }

  // The evaluation acts with the trained network; it keeps learning only if the config says so,
  // and with its own seed, so that it does not replay the training's random stream.
  const std::unique_ptr<agents::Policy> policy =
      make_policy(arm.policy, learners, world, config, config.episode.learn_during_eval);
  EpisodeRunner runner(world, config, sensors, *policy, seed ^ 0x5EEDE5A1ULL);
  EvaluationEpisode evaluation(runner, max_steps);
  evaluation.start();
  while (!evaluation.done()) {
    evaluation.step(config.learning.tau_min);
    const long step = evaluation.measures().steps;
    if (progress && (step % 25 == 0 || step == max_steps)) progress(arm.train_steps + step, total);
  }
  const EvaluationMeasures& m = evaluation.measures();
  RunResult r{arm.name,           seed,
              arm.train_steps,    m.steps,
              m.steps_to_explore, m.steps_to_all_pairs,
              runner.coverage(),  world.valid_pair_count(),
              m.victims,          policy->classifies_victims(),
              m.bumped_steps,     training_resets + runner.physics_resets(),
              policy->learns(),   m.coverage_curve,
              m.pairs_curve,      m.trail,
              runner.costmap()};
  if (progress) progress(total, total);
  return r;
}

}  // namespace sar::experiment
