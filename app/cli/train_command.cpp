// sar train: Q-learning in the world for N steps, with a per-step CSV, checkpoints and resume.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/cli/interrupt.h"
#include "app/cli/json_output.h"
#include "app/cli/progress.h"
#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/core/unfinished_outputs.h"
#include "engine/experiment/agent_factory.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/step_csv.h"
#include "engine/experiment/training_run.h"
#include "image/png_io.h"
#include "render/depth_colormap.h"

namespace sar::cli {
namespace {

struct TrainOptions {
  SceneOptions scene;
  SimOptions sim;
  long steps = 1000;
  std::string save;
  std::string log;
  long checkpoint_every = 0;
  std::string resume;
  std::string policy = "rl";
  std::string frames;
  long every = 100;
};

/// Saves the step's last Kinect frame as step_NNNNNN_rgb.png and _depth.png (staged: they reach
/// the --frames directory when the run succeeds).
void save_frames(StagedDirectory& dir, long step, const SensorStack& stack) {
  const sensors::RgbdFrame* f = stack.last_frame();
  const sensors::CameraModel* cam = stack.camera();
  char stem[64];
  std::snprintf(stem, sizeof stem, "step_%06ld", step);
  image::write_png(dir.path(std::string(stem) + "_rgb.png"),
                   image::Image{f->width, f->height, 3, f->rgb});
  image::write_png(
      dir.path(std::string(stem) + "_depth.png"),
      render::colorize_depth(f->depth, f->width, f->height, cam->depth_min, cam->depth_max));
}

/// The --save checkpoint: the periodic ones go to "<save>.partial", and only a run that
/// succeeds writes <save> itself (and removes the .partial it wrote, or resumed from). However
/// the run ends early, <save> is left as it was and the last periodic checkpoint is noted.
class CheckpointOutput {
 public:
  /// resumed_from_partial: the run goes on from "<path>.partial", which it then owns.
  CheckpointOutput(std::string path, bool resumed_from_partial)
      : path_(std::move(path)), wrote_partial_(resumed_from_partial) {}
  ~CheckpointOutput() {
    if (!finished_ && wrote_partial_) note_unfinished(path_, partial_path(path_));
  }
  CheckpointOutput(const CheckpointOutput&) = delete;
  CheckpointOutput& operator=(const CheckpointOutput&) = delete;

  /// A periodic checkpoint, or the last one of an interrupted run.
  void partial(const learning::Checkpoint& c) {
    learning::save_checkpoint(partial_path(path_), c);
    wrote_partial_ = true;
  }
  /// The checkpoint of a run that succeeded.
  void finish(const learning::Checkpoint& c) {
    learning::save_checkpoint(path_, c);
    finished_ = true;
    std::error_code ec;
    if (wrote_partial_) std::filesystem::remove(partial_path(path_), ec);
  }

 private:
  std::string path_;
  bool wrote_partial_ = false;
  bool finished_ = false;
};

/// The agent, the schedule and the episode in progress: what a resume needs to go on step for step.
learning::Checkpoint checkpoint(const Scene& scene, experiment::Agent& agent,
                                experiment::EpisodeRunner& runner,
                                const experiment::TrainingRun& run) {
  return experiment::make_checkpoint(scene.config, agent.state(&runner.rng()), run.schedule(),
                                     run.steps_done(), runner.episode(), runner);
}

/// Stops the run before a non-finite number reaches the network's checkpoint (docs/guarantees.md).
void check_finite(const experiment::StepRecord& r, const experiment::Agent& agent) {
  const learning::QLearner* network = agent.learners.network.get();
  const learning::GoalLearner* searcher = agent.learners.searcher.get();
  const char* what = !std::isfinite(r.reward.total())          ? "the reward"
                     : (network && !std::isfinite(r.choice.q)) ? "the chosen Q-value"
                     : (network && !network->network().parameters().allFinite()) ||
                             (searcher && !searcher->network().parameters().allFinite())
                         ? "a network weight"
                         : nullptr;
  if (what != nullptr)
    throw RuntimeFailure(
        "step " + std::to_string(r.step) + ": " + what +
        " is not a finite number; training stopped before it reached a checkpoint");
  // A weight past the checkpoints' bound is a network on its way to infinity.
  if (network &&
      network->network().parameters().cwiseAbs().maxCoeff() > learning::kMaxCheckpointMagnitude)
    throw RuntimeFailure("step " + std::to_string(r.step) +
                         ": a network weight is beyond 1e12 (the network diverged); training "
                         "stopped before it reached a checkpoint");
}

/// Restores the checkpoint o.resume names into agent and runner and continues the run after its
/// steps. Says on stderr where it resumes, and why the run will differ from an unbroken one if it
/// will (another --steps, other sensors, a checkpoint without its episode).
void resume(const TrainOptions& o, const Scene& scene, experiment::Agent& agent,
            experiment::EpisodeRunner& runner, experiment::TrainingRun& run,
            const std::string& sensors) {
  const learning::Checkpoint ckpt = learning::load_checkpoint(o.resume);
  if (static_cast<long>(ckpt.step) >= o.steps)
    throw InputError("--resume: " + o.resume + " already has " + std::to_string(ckpt.step) +
                     " steps; ask for more with --steps");
  experiment::AgentState st = agent.state(&runner.rng());
  experiment::restore_checkpoint(ckpt, o.resume, scene.config, st, true);
  const long first = static_cast<long>(ckpt.step) + 1;
  std::vector<std::string> notes;
  if (ckpt.episode_state.empty()) {
    runner.reset_episode();  // a version-2 checkpoint holds the agent only
    notes.push_back("the checkpoint holds no episode (format version 2), so a new episode starts");
  } else {
    const experiment::EpisodeSnapshot episode =
        experiment::decode_episode(ckpt.episode_state, o.resume);
    runner.restore(episode, o.resume);
    if (o.policy == "searcher" && episode.policy.empty())
      notes.push_back(
          "the checkpoint holds no memory of the searcher's episode (the features it saw, its "
          "goal, the searched area: format version 4 or older), so the searcher starts it afresh");
    if (episode.sensors != sensors)
      notes.push_back("the checkpoint's run sensed with " + episode.sensors +
                      " sensors, this one with " + sensors);
  }
  if (ckpt.schedule_steps != o.steps)
    notes.push_back("the tau schedule now decays over --steps " + std::to_string(o.steps) +
                    ", not the " + std::to_string(ckpt.schedule_steps) +
                    " steps the checkpoint's run planned");
  run.resume(first - 1);
  std::fprintf(stderr, "resuming %s at step %ld, episode %d\n", one_line(o.resume).c_str(), first,
               runner.episode());
  for (const std::string& n : notes)
    std::fprintf(stderr, "note: %s, so the run differs from an unbroken one from here on\n",
                 one_line(n).c_str());
}

int run_train(const TrainOptions& o) {
  const Scene scene = load_scene(o.scene);
  check_distinct_outputs(
      {{"--save", o.save}, {"--log", o.log}, {"--frames", o.frames}},
      {{"--world", o.scene.world_path}, {"--config", o.scene.config_path}, {"--resume", o.resume}},
      {{"--save", "--resume"}});
  if (!o.save.empty()) ensure_writable_file(o.save, "--save");
  if (!o.log.empty()) ensure_writable_file(o.log, "--log");
  if (!o.frames.empty()) ensure_writable_dir(o.frames, "--frames");
  experiment::Agent agent =
      experiment::make_agent(o.policy, scene.world, scene.config, o.sim.seed, true);
  agent.policy->set_training(true);
  SensorStack stack(scene, o.sim);
  experiment::EpisodeRunner runner(scene.world, scene.config, stack.sensors(), *agent.policy,
                                   o.sim.seed);
  experiment::TrainingRun run(
      runner,
      learning::TauSchedule(scene.config.learning.tau_max, scene.config.learning.tau_min, o.steps),
      o.save.empty() ? 0 : o.checkpoint_every);
  if (!o.resume.empty())
    resume(o, scene, agent, runner, run, stack.sensors().name());
  else
    run.start();
  const long first = run.steps_done() + 1;

  // Outputs replace the user's files only when the run succeeds (docs/guarantees.md).
  std::optional<CheckpointOutput> save;
  if (!o.save.empty())
    save.emplace(o.save, !o.resume.empty() && same_file(o.resume, partial_path(o.save)));
  std::unique_ptr<experiment::StepCsv> csv;
  if (!o.log.empty()) csv = std::make_unique<experiment::StepCsv>(o.log);
  std::optional<StagedDirectory> frames;
  if (!o.frames.empty()) frames.emplace(o.frames);
  Progress progress("train", o.steps);
  const InterruptGuard interrupt;  // SIGINT / SIGTERM: finish this step, keep what it has, exit
  while (!run.finished() && !InterruptGuard::requested()) {
    const experiment::StepRecord r = run.step();
    if (r.physics_reset)
      progress.warn(experiment::physics_reset_message(r, runner.physics_resets()));
    check_finite(r, agent);
    if (csv) csv->write(r);
    if (frames && r.step % o.every == 0) save_frames(*frames, r.step, stack);
    if (save && run.checkpoint_due()) save->partial(checkpoint(scene, agent, runner, run));
    char extra[96];
    std::snprintf(extra, sizeof extra, "episode %d  coverage %.2f  pairs %d", runner.episode(),
                  runner.coverage(), runner.pairs_found());
    progress.update(r.step, extra);
  }
  const long last = run.steps_done();
  const int completed = run.completed_episodes();
  progress.finish();
  if (InterruptGuard::requested()) {
    // The checkpoint of the step it stopped after, beside the user's files, for --resume.
    if (save) save->partial(checkpoint(scene, agent, runner, run));
    const std::string resume_from = save ? partial_path(o.save) : "";
    csv.reset();
    frames.reset();
    save.reset();
    std::fprintf(stderr, "%s\n",
                 one_line("interrupted (" + std::string(InterruptGuard::name()) + ") after step " +
                          std::to_string(last) + unfinished_outputs_note() +
                          (resume_from.empty() ? "" : "; continue with --resume " + resume_from))
                     .c_str());
    return InterruptGuard::exit_status();
  }
  // The checkpoint first: it is the write most likely to fail (the largest), and until it has
  // succeeded the log and the frames are still kept apart.
  if (save) save->finish(checkpoint(scene, agent, runner, run));
  if (csv) csv->close();
  if (frames) frames->commit();
  std::fprintf(
      stderr, "%s\n",
      one_line("trained " + std::to_string(o.steps - first + 1) + " steps (" +
               stack.sensors().name() + " sensors, " + fixed(progress.rate(), 1) + " steps/s), " +
               std::to_string(completed) + " episodes completed exploration" +
               (runner.physics_resets() > 0
                    ? ", " + std::to_string(runner.physics_resets()) + " physics resets"
                    : "") +
               (o.save.empty() ? "" : "; saved " + o.save))
          .c_str());
  return 0;
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* cmd =
      app.add_subcommand("train", "Train the Q-learning agent (or the tabular learner)");
  add_scene_options(*cmd, o->scene);
  add_sim_options(*cmd, o->sim);
  cmd->add_option("--steps", o->steps, "Training steps")
      ->check(CLI::Range(1L, 100000000L))
      ->capture_default_str();
  cmd->add_option("--save", o->save,
                  "Checkpoint to write at the end (and every --checkpoint-every steps)");
  cmd->add_option("--log", o->log, "Per-step CSV log");
  cmd->add_option("--checkpoint-every", o->checkpoint_every, "Write the checkpoint every K steps")
      ->check(CLI::Range(1L, 100000000L));
  cmd->add_option("--resume", o->resume, "Continue a run from its checkpoint");
  cmd->add_option("--policy", o->policy, "Learner")
      ->check(CLI::IsMember({"rl", "tabular", "searcher"}))
      ->capture_default_str();
  cmd->add_option("--frames", o->frames,
                  "Save the Kinect RGB and depth of every --every-th step here");
  cmd->add_option("--every", o->every, "Step interval for --frames")
      ->check(CLI::Range(1L, 100000000L))
      ->capture_default_str();
  cmd->callback([o] {
    if (o->checkpoint_every > 0 && o->save.empty())
      throw InputError("--checkpoint-every: needs --save CKPT");
    if (!o->frames.empty() && o->sim.sensors != "rendered")
      throw InputError(
          "--frames: needs --sensors rendered (the geometric backend draws no images)");
    if (const int status = run_train(*o); status != 0) throw ExitStatus{status};
  });
}

}  // namespace sar::cli
