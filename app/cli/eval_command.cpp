// sar eval: one evaluation episode of a policy from the start pose (docs/architecture.md §9, §10).
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/cli/interrupt.h"
#include "app/cli/json_output.h"
#include "app/cli/progress.h"
#include "engine/core/error.h"
#include "engine/core/unfinished_outputs.h"
#include "engine/experiment/agent_factory.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/evaluation_episode.h"
#include "engine/experiment/step_csv.h"

namespace sar::cli {
namespace {

struct EvalOptions {
  SceneOptions scene;
  SimOptions sim;
  std::string policy = "rl";
  std::string load;
  long max_steps = 0;
  std::string out;
  bool json = false;
};

void run_eval(const EvalOptions& o) {
  const Scene scene = load_scene(o.scene);
  check_distinct_outputs(
      {{"--out", o.out}},
      {{"--world", o.scene.world_path}, {"--config", o.scene.config_path}, {"--load", o.load}});
  if (!o.out.empty()) ensure_writable_file(o.out, "--out");
  const bool trained = !experiment::learner_of(o.policy).empty() && o.policy != "random";
  if (!o.load.empty() && !trained)
    throw InputError(o.policy == "random" ? "--load: the random walk takes no checkpoint"
                                          : "--load: the frontier agent takes no checkpoint");
  experiment::Agent agent = experiment::make_agent(o.policy, scene.world, scene.config, o.sim.seed,
                                                   scene.config.episode.learn_during_eval);
  SensorStack stack(scene, o.sim);
  experiment::EpisodeRunner runner(scene.world, scene.config, stack.sensors(), *agent.policy,
                                   o.sim.seed);
  if (!o.load.empty()) {
    const learning::Checkpoint ckpt = learning::load_checkpoint(o.load);
    // The evaluation's own seed drives action selection: the checkpoint's generator is not
    // restored.
    experiment::AgentState st = agent.state(nullptr);
    experiment::restore_checkpoint(ckpt, o.load, scene.config, st, false);
  } else if (trained) {
    std::fprintf(stderr, "warning: no --load: evaluating an untrained %s agent\n",
                 o.policy.c_str());
  }

  const long max_steps = o.max_steps > 0 ? o.max_steps : scene.config.episode.eval_max_steps;
  const double tau = scene.config.learning.tau_min;  // the random walk fixes its own tau = 1
  std::unique_ptr<experiment::StepCsv> csv;
  if (!o.out.empty()) csv = std::make_unique<experiment::StepCsv>(o.out);
  experiment::EvaluationEpisode evaluation(runner, max_steps);
  evaluation.start();
  Progress progress("eval " + o.policy, max_steps);
  const InterruptGuard interrupt;  // SIGINT / SIGTERM: finish this step, keep the rows, exit
  while (!evaluation.done()) {
    if (InterruptGuard::requested()) {
      progress.finish();
      csv.reset();  // the rows so far go to <out>.partial
      std::fprintf(
          stderr, "%s\n",
          one_line("interrupted (" + std::string(InterruptGuard::name()) + ") after step " +
                   std::to_string(evaluation.measures().steps) + unfinished_outputs_note())
              .c_str());
      throw ExitStatus{InterruptGuard::exit_status()};
    }
    const experiment::StepRecord r = evaluation.step(tau);
    if (r.physics_reset)
      progress.warn(experiment::physics_reset_message(r, runner.physics_resets()));
    if (csv) csv->write(r);
    char extra[80];
    std::snprintf(extra, sizeof extra, "coverage %.2f  pairs %d/%d", r.coverage,
                  evaluation.measures().victims.pairs_found(), scene.world.valid_pair_count());
    progress.update(r.step, extra);
  }
  progress.finish();
  if (csv) csv->close();
  const experiment::EvaluationMeasures& m = evaluation.measures();
  const long steps = m.steps, explored_at = m.steps_to_explore, pairs_at = m.steps_to_all_pairs;
  const bool policy_done = m.policy_done, learn = agent.policy->learns();
  const bool classifier = agent.policy->classifies_victims();
  nlohmann::json summary = {
      {"policy", o.policy},
      {"sensors", stack.sensors().name()},
      {"seed", o.sim.seed},
      {"learning_during_eval", learn},
      {"steps", steps},
      {"steps_to_explore", explored_at > 0 ? nlohmann::json(explored_at) : nlohmann::json(nullptr)},
      {"steps_to_all_pairs", pairs_at > 0 ? nlohmann::json(pairs_at) : nlohmann::json(nullptr)},
      {"coverage", runner.coverage()},
      {"valid_pairs", scene.world.valid_pair_count()},
      {"bumped_steps", m.bumped_steps},
      {"physics_resets", runner.physics_resets()},
      {"policy_done", policy_done}};
  add_victims_json(summary, m.victims, classifier);
  if (o.json) {
    std::cout << summary.dump(2) << "\n";
  } else {
    std::string classified;
    if (classifier) {
      const experiment::ClassifierCounts& c = m.victims.classifier();
      auto shown = [](const std::optional<double>& v) {
        return v ? std::to_string(*v).substr(0, 5) : std::string("n/a");
      };
      classified = ", victims confirmed " + std::to_string(m.victims.victims_confirmed()) +
                   " (precision " + shown(c.precision()) + ", recall " + shown(c.recall()) +
                   " over " + std::to_string(c.sightings()) + " judged sightings)";
    }
    std::printf(
        "%s (%s sensors, learning %s): %ld steps%s, coverage %.3f, pairs found %d/%d%s, explored "
        "at %s, all pairs at %s\n",
        o.policy.c_str(), stack.sensors().name(), learn ? "on" : "off", steps,
        policy_done ? " (policy done)" : "", runner.coverage(), m.victims.pairs_found(),
        scene.world.valid_pair_count(), classified.c_str(),
        explored_at > 0 ? std::to_string(explored_at).c_str() : "never",
        pairs_at > 0 ? std::to_string(pairs_at).c_str() : "never");
  }
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd =
      app.add_subcommand("eval", "Evaluate a policy for one episode from the start pose");
  add_scene_options(*cmd, o->scene);
  add_sim_options(*cmd, o->sim);
  cmd->add_option("--policy", o->policy, "Policy")
      ->check(CLI::IsMember(experiment::policy_names()))
      ->capture_default_str();
  cmd->add_option("--load", o->load, "Checkpoint of a trained agent");
  cmd->add_option("--max-steps", o->max_steps, "Step limit (default: episode.eval_max_steps)")
      ->check(CLI::Range(1L, 100000000L));
  cmd->add_option("--out", o->out, "Per-step CSV log");
  cmd->add_flag("--json", o->json, "Print the summary as JSON on stdout");
  cmd->callback([o] { run_eval(*o); });
}

}  // namespace sar::cli
