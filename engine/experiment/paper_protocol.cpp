#include "engine/experiment/paper_protocol.h"

#include <memory>

#include "engine/agents/frontier_policy.h"
#include "engine/agents/rl_policy.h"
#include "engine/core/error.h"
#include "engine/experiment/episode_runner.h"
#include "engine/learning/boltzmann.h"
#include "engine/learning/q_learner.h"

namespace sar::experiment {

std::vector<Arm> paper_arms() {
  return {{"rl-250", "rl", 250}, {"rl-500", "rl", 500}, {"rl-1000", "rl", 1000},
          {"random", "random", 0}, {"frontier", "frontier", 0}};
}

Arm arm_named(const std::string& name) {
  std::string names;
  for (const Arm& a : paper_arms()) {
    if (a.name == name) return a;
    names += (names.empty() ? "" : ", ") + a.name;
  }
  throw Error("unknown arm '" + name + "' (known: " + names + ")");
}

RunResult run_arm(const world::World& world, const Config& config, sensors::Sensors& sensors,
                  const Arm& arm, std::uint64_t seed, long max_steps, const RunProgress& progress) {
  const long total = arm.train_steps + max_steps;
  const bool learn = config.episode.learn_during_eval && arm.policy != "frontier";
  std::unique_ptr<learning::QLearner> network;
  std::unique_ptr<agents::Policy> policy;
  if (arm.policy == "frontier") {
    policy = std::make_unique<agents::FrontierPolicy>(config);
  } else if (arm.policy == "rl" || arm.policy == "random") {
    network = std::make_unique<learning::QLearner>(config.learning, seed);
  } else {
    throw Error("arm '" + arm.name + "': unknown policy '" + arm.policy + "'");
  }

  int training_resets = 0;
  if (arm.train_steps > 0) {
    if (!network) throw Error("arm '" + arm.name + "': only the RL agent trains");
    agents::RlPolicy trainee(*network, world, config.learning, std::nullopt, true);
    EpisodeRunner runner(world, config, sensors, trainee, seed);
    const learning::TauSchedule tau(config.learning.tau_max, config.learning.tau_min, arm.train_steps);
    runner.reset_episode();
    for (long step = 1; step <= arm.train_steps; ++step) {
      if (runner.step(step, tau.at(step - 1)).exploration_complete) runner.reset_episode();
      if (progress && (step % 25 == 0 || step == arm.train_steps)) progress(step, total);
    }
    training_resets = runner.physics_resets();
  }
  if (network) {
    // The evaluation acts with the trained network; it keeps learning only if the config says so.
    const std::optional<double> fixed_tau = arm.policy == "random" ? std::optional<double>(1.0) : std::nullopt;
    policy = std::make_unique<agents::RlPolicy>(*network, world, config.learning, fixed_tau, learn,
                                                arm.policy == "random" ? "random" : "rl");
  }

  // The evaluation's own seed, so that it does not replay the training's random stream.
  EpisodeRunner runner(world, config, sensors, *policy, seed ^ 0x5EEDE5A1ULL);
  RunResult r{arm.name, seed, arm.train_steps, 0, -1, -1, 0.0, 0, world.valid_pair_count(), 0, 0, learn,
              {}, {}, {}, mapping::Costmap(world, config.mapping)};
  r.coverage_curve.reserve(static_cast<std::size_t>(max_steps));
  r.victims_curve.reserve(static_cast<std::size_t>(max_steps));
  runner.reset_episode();
  r.trail.push_back(runner.observation().pose);
  const double tau = config.learning.tau_min;
  for (long step = 1; step <= max_steps; ++step) {
    const StepRecord s = runner.step(step, tau);
    r.steps = step;
    r.coverage_curve.push_back(s.coverage);
    r.victims_curve.push_back(s.victims);
    r.trail.push_back(s.pose);
    if (s.bumps.any()) ++r.bumped_steps;
    if (r.steps_to_explore < 0 && s.exploration_complete) r.steps_to_explore = step;
    if (r.steps_to_victims < 0 && runner.all_victims_found()) r.steps_to_victims = step;
    if (progress && (step % 25 == 0 || step == max_steps)) progress(arm.train_steps + step, total);
    if (r.steps_to_explore > 0 && r.steps_to_victims > 0) break;
    if (policy->done()) break;
  }
  r.coverage = runner.coverage();
  r.victims = runner.victims();
  r.physics_resets = training_resets + runner.physics_resets();
  r.costmap = runner.costmap();
  if (progress) progress(total, total);
  return r;
}

}  // namespace sar::experiment
