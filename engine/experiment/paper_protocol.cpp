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

std::vector<Arm> generalisation_arms(long train_steps) {
  return {{"rl-paper", "rl", train_steps},
          {"rl-mix", "rl", train_steps},
          {"random", "random", 0},
          {"frontier", "frontier", 0}};
}

Arm arm_named(const std::string& name) {
  std::string names;
  std::vector<Arm> arms = paper_arms();
  for (const Arm& a : generalisation_arms(3000))
    if (a.policy == "rl") arms.push_back(a);
  for (const Arm& a : arms) {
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

std::vector<RunResult> run_arm_across(std::span<const WorldSensors> train,
                                      std::span<const WorldSensors> eval, const Config& base,
                                      const Arm& arm, std::uint64_t seed, long max_steps,
                                      const RunProgress& progress) {
  return run_arm_across(train, eval, base, base, arm, seed, max_steps, progress);
}

std::vector<RunResult> run_arm_across(std::span<const WorldSensors> train,
                                      std::span<const WorldSensors> eval, const Config& train_base,
                                      const Config& eval_base, const Arm& arm, std::uint64_t seed,
                                      long max_steps, const RunProgress& progress,
                                      const AgentStore* store) {
  // The runners keep references to these.
  const Config training_config = arm_config(train_base, arm);
  const Config config = arm_config(eval_base, arm);
  const long total = arm.train_steps + max_steps * static_cast<long>(eval.size());
  const std::string learner = learner_of(arm.policy);
  if (arm.train_steps > 0 && learner != "rl" && learner != "searcher")
    throw InputError("arm '" + arm.name + "': only the RL agent and the searcher train");
  if (arm.train_steps > 0 && train.empty())
    throw LogicError("run_arm_across: arm '" + arm.name + "' trains, but no world to train in");
  for (const std::span<const WorldSensors> list : {train, eval})
    for (const WorldSensors& w : list)
      if (!w.world || !w.sensors) throw LogicError("run_arm_across: a world without sensors");
  Learners learners;
  learners.add_for(arm.policy, training_config, seed);

  int training_resets = 0;
  const bool stored = arm.train_steps > 0 && store && store->load(learners, training_resets);
  if (arm.train_steps > 0 && !stored) {
    // One policy and runner per world (a policy knows its world's valid pairs), one learner.
    std::vector<std::unique_ptr<agents::Policy>> trainees;
    std::vector<std::unique_ptr<EpisodeRunner>> runners;
    std::vector<EpisodeRunner*> order;
    for (const WorldSensors& w : train) {
      trainees.push_back(make_policy(learner == "searcher" ? "searcher" : "rl", learners, *w.world,
                                     training_config, true));
      trainees.back()->set_training(true);
      runners.push_back(std::make_unique<EpisodeRunner>(*w.world, training_config, *w.sensors,
                                                        *trainees.back(), seed));
      order.push_back(runners.back().get());
    }
    TrainingRun training(order,
                         learning::TauSchedule(training_config.learning.tau_max,
                                               training_config.learning.tau_min, arm.train_steps));
    training.start();
    while (!training.finished()) {
      training.step();
      const long step = training.steps_done();
      if (progress && (step % 25 == 0 || step == arm.train_steps)) progress(step, total);
    }
    for (const auto& r : runners) training_resets += r->physics_resets();
    if (store) store->save(learners, training_resets);
  }
  if (stored && progress) progress(arm.train_steps, total);

  std::vector<RunResult> results;
  long done = arm.train_steps;
  for (const WorldSensors& w : eval) {
    const world::World& world = *w.world;
    // The evaluation acts with (a copy of) the trained network; it keeps learning only if the
    // config says so, and with its own seed, so that it does not replay the training's stream.
    Learners copy = learners.copy();
    const std::unique_ptr<agents::Policy> policy =
        make_policy(arm.policy, copy, world, config, config.episode.learn_during_eval);
    EpisodeRunner runner(world, config, *w.sensors, *policy, seed ^ 0x5EEDE5A1ULL);
    EvaluationEpisode evaluation(runner, max_steps);
    evaluation.start();
    while (!evaluation.done()) {
      evaluation.step(config.learning.tau_min);
      const long step = evaluation.measures().steps;
      if (progress && (step % 25 == 0 || step == max_steps)) progress(done + step, total);
    }
    done += max_steps;
    const EvaluationMeasures& m = evaluation.measures();
    results.push_back(RunResult{arm.name,
                                world.name,
                                seed,
                                arm.train_steps,
                                m.steps,
                                m.steps_to_explore,
                                m.steps_to_all_pairs,
                                runner.coverage(),
                                world.valid_pair_count(),
                                m.victims,
                                policy->classifies_victims(),
                                m.bumped_steps,
                                training_resets + runner.physics_resets(),
                                policy->learns(),
                                m.coverage_curve,
                                m.pairs_curve,
                                m.trail,
                                runner.costmap(),
                                m.policy_done && m.steps < max_steps,
                                policy->feature_judgements()});
  }
  if (progress) progress(total, total);
  return results;
}

long RunResult::steps_after_last_victim() const {
  const int found = pairs_curve.empty() ? 0 : pairs_curve.back();
  if (found == 0) return steps;
  long last = 0;  // the first step at which the final count was reached
  for (std::size_t i = pairs_curve.size(); i-- > 0 && pairs_curve[i] == found;)
    last = static_cast<long>(i) + 1;
  return steps - last;
}

int RunResult::victims_missed_by_stopping() const {
  return stopped ? valid_pairs - victims.pairs_found() : 0;
}

RunResult run_arm(const world::World& world, const Config& config, sensors::Sensors& sensors,
                  const Arm& arm, std::uint64_t seed, long max_steps, const RunProgress& progress) {
  const WorldSensors w{&world, &sensors};
  return std::move(run_arm_across({&w, 1}, {&w, 1}, config, arm, seed, max_steps, progress)[0]);
}

}  // namespace sar::experiment
