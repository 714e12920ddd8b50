#include "app/gui/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/core/error.h"
#include "engine/experiment/training_run.h"
#include "engine/learning/boltzmann.h"
#include "engine/learning/checkpoint.h"

namespace sar::gui {
namespace {

constexpr std::size_t kMaxTrail = 20000;

}  // namespace

namespace {

void check_backend(const std::string& backend) {
  if (backend != "rendered" && backend != "geometric")
    throw InputError("sensors: '" + backend + "' is not rendered or geometric");
}

}  // namespace

Simulation::Simulation(const app::Scene& scene, const SimulationSettings& settings)
    : scene_(scene), settings_(settings), mode_(settings.mode) {
  if (!mode_info(mode_).available)
    throw InputError(std::string("--mode: ") + mode_info(mode_).unavailable);
  check_backend(settings_.sensors);
  agents_ = std::make_unique<AgentSet>(scene_.world, scene_.config, settings_.seed);
  policy_.set(agents_->policy(mode_));
  policy_.set_search_range(agents_->searcher().search_range());
  build_runner();
  new_episode();
}

Simulation::~Simulation() {
  evaluation_.reset();
  runner_.reset();  // before the sensors it holds, and the GL context they own
  stack_.reset();
}

void Simulation::build_runner() {
  app::SimOptions o;
  o.sensors = settings_.sensors;
  o.seed = settings_.seed;
  stack_ = std::make_unique<app::SensorStack>(scene_, o);
  runner_ = std::make_unique<experiment::EpisodeRunner>(scene_.world, scene_.config,
                                                        stack_->sensors(), policy_, settings_.seed);
  runner_->observe_frames([this](const sensors::SensorFrame& f) {
    if (trail_.size() >= kMaxTrail) {
      // Keep every other point: the whole path stays, at half the density.
      std::size_t j = 0;
      for (std::size_t i = 0; i < trail_.size(); i += 2) trail_[j++] = trail_[i];
      trail_.resize(j);
    }
    trail_.emplace_back(static_cast<float>(f.pose.x), static_cast<float>(f.pose.y));
    frame_tags_ = f.tags;
  });
}

void Simulation::new_episode() {
  if (evaluates(mode_)) {
    evaluation_ = std::make_unique<experiment::EvaluationEpisode>(
        *runner_, scene_.config.episode.eval_max_steps);
    evaluation_->start();
  } else {
    evaluation_.reset();
    runner_->reset_episode();
  }
  episode_started();
}

void Simulation::episode_started() {
  episode_step_ = 0;
  trail_.clear();
  trail_.emplace_back(static_cast<float>(pose().x), static_cast<float>(pose().y));
  frame_tags_ = runner_->observation().tags;  // the episode's first observation is one frame
  last_.reset();
  show_choice_ = false;
  if (settings_.sensors == "rendered") ++frames_;
}

void Simulation::reset_episode() { new_episode(); }

void Simulation::restart(std::uint64_t seed) {
  evaluation_.reset();
  runner_.reset();
  stack_.reset();
  settings_.seed = seed;
  agents_ = std::make_unique<AgentSet>(scene_.world, scene_.config, seed);
  policy_.set(agents_->policy(mode_));
  policy_.set_search_range(agents_->searcher().search_range());
  build_runner();
  step_ = training_steps_ = 0;
  episodes_before_ = 0;
  sim_time_ = 0.0;
  history_.clear(1);
  new_episode();
}

void Simulation::set_sensors(const std::string& backend) {
  check_backend(backend);
  if (backend == settings_.sensors) return;
  // Tear the old backend down first: a rendered one owns a GL context, and its GL objects must
  // be deleted while that context (not the new one) is current. The episode count goes on.
  const std::string old = settings_.sensors;
  episodes_before_ += runner_->episode();
  evaluation_.reset();
  runner_.reset();
  stack_.reset();
  settings_.sensors = backend;
  try {
    build_runner();
  } catch (...) {
    settings_.sensors = old;
    build_runner();
    new_episode();
    throw;
  }
  new_episode();
}

void Simulation::set_mode(Mode mode) {
  const ModeInfo& info = mode_info(mode);
  if (!info.available) throw InputError(info.unavailable);
  mode_ = mode;
  policy_.set(agents_->policy(mode));
  show_choice_ = false;  // show what the new mode's policy makes of the state
  if (evaluates(mode))
    new_episode();
  else
    evaluation_.reset();  // the episode goes on, under the new mode's policy
}

void Simulation::set_schedule_steps(long steps) {
  if (steps < 1) throw InputError("tau decay: needs at least 1 step");
  settings_.schedule_steps = steps;
}

double Simulation::tau_for(Mode mode) const {
  const LearningConfig& lc = scene_.config.learning;
  switch (mode) {
    case Mode::RandomWalk:
      return 1.0;
    case Mode::Teleop:
    case Mode::Frontier:
      return std::numeric_limits<double>::quiet_NaN();  // no temperature
    case Mode::Evaluate:
      return tau_override_.value_or(lc.tau_min);
    default:
      break;
  }
  if (tau_override_) return *tau_override_;
  return learning::TauSchedule(lc.tau_max, lc.tau_min, settings_.schedule_steps)
      .at(training_steps_);
}

experiment::StepRecord Simulation::step() {
  const double tau = tau_for(mode_);
  const double runner_tau = std::isnan(tau) ? scene_.config.learning.tau_min : tau;
  const long number = step_ + 1;
  experiment::StepRecord r = evaluation_ ? evaluation_->step(runner_tau, number)
                                         : experiment::training_step(*runner_, number, runner_tau);
  if (std::isnan(tau)) r.tau = std::numeric_limits<double>::quiet_NaN();  // a gap in the plot
  ++step_;
  ++episode_step_;
  frames_ += r.frames;
  sim_time_ += r.sim_seconds;
  if (mode_ == Mode::Train || mode_ == Mode::Tabular || mode_ == Mode::Search) ++training_steps_;
  history_.push(r);
  // The runner has started a new episode already: after a physics reset, or (training) after
  // exploration completed.
  if (r.physics_reset || (!evaluation_ && r.exploration_complete)) {
    episode_started();
  } else {
    last_ = r;
    show_choice_ = true;
  }
  return r;
}

bool Simulation::evaluation_done() const { return evaluation_ && evaluation_->done(); }

std::string Simulation::evaluation_summary() const {
  if (!evaluation_) return std::string(mode_info(mode_).id) + ": not evaluating";
  const experiment::EvaluationMeasures& m = evaluation_->measures();
  auto at = [](long s) { return s > 0 ? std::to_string(s) : std::string("never"); };
  char cov[32];
  std::snprintf(cov, sizeof cov, "%.2f", runner_->coverage());
  return std::string(mode_info(mode_).id) + " done at step " + std::to_string(m.steps) +
         (m.policy_done ? " (no frontier left)" : "") + ": coverage " + cov + ", pairs found " +
         std::to_string(m.victims.pairs_found()) + "/" +
         std::to_string(scene_.world.valid_pair_count()) + "; explored at " +
         at(m.steps_to_explore) + ", all pairs at " + at(m.steps_to_all_pairs);
}

std::string Simulation::save(const std::string& path) {
  if (path.empty()) throw InputError("save: give a checkpoint path");
  const std::string learner = AgentSet::uses_table(mode_) ? "tabular"
                              : mode_ == Mode::Search     ? "searcher"
                                                          : "rl";
  const LearningConfig& lc = scene_.config.learning;
  const learning::TauSchedule schedule(lc.tau_max, lc.tau_min, settings_.schedule_steps);
  app::ensure_writable_file(path, "save");
  learning::save_checkpoint(
      path, experiment::make_checkpoint(scene_.config, agents_->state(learner, runner_->rng()),
                                        schedule, training_steps_, episode(), *runner_));
  return "saved the " + learner + " learner to " + path + " (" + std::to_string(training_steps_) +
         " training steps)";
}

std::string Simulation::load(const std::string& path) {
  const learning::Checkpoint ckpt = learning::load_checkpoint(path);
  if (ckpt.policy != "rl" && ckpt.policy != "tabular" && ckpt.policy != "searcher")
    throw InputError(path + ": a checkpoint of a '" + ckpt.policy +
                     "' learner, which the GUI cannot drive");
  experiment::AgentState st = agents_->state(ckpt.policy, runner_->rng());
  experiment::restore_checkpoint(ckpt, path, scene_.config, st, false);
  training_steps_ = static_cast<long>(ckpt.step);
  if (ckpt.schedule_steps > 0) settings_.schedule_steps = static_cast<long>(ckpt.schedule_steps);
  show_choice_ = false;  // what the policy makes of the current state now, not before the load
  return "loaded the " + ckpt.policy + " learner from " + path + " (" + std::to_string(ckpt.step) +
         " training steps)";
}

void Simulation::fill(Snapshot& s) {
  s.mode = mode_;
  s.sensors = settings_.sensors;
  s.seed = settings_.seed;
  s.schedule_steps = settings_.schedule_steps;
  s.tau_override = tau_override_;
  s.tau_next = tau_for(mode_);
  s.alpha_nn = agents_->alpha_nn();
  s.alpha_rl = agents_->alpha_rl();
  s.alpha_overridden = agents_->rates_overridden();
  s.step = step_;
  s.training_steps = training_steps_;
  s.episode_step = episode_step_;
  s.episode = episode();
  s.sim_time = sim_time();

  s.last = last_;
  s.observation = runner_->observation();
  s.coverage = runner_->coverage();
  s.valid_pairs = scene_.world.valid_pair_count();
  const experiment::VictimTally& victims = runner_->victims();
  s.discovered = victims.found();
  s.classifier = runner_->policy().classifies_victims();
  s.victims_confirmed = victims.victims_confirmed();
  s.classifier_counts = victims.classifier();
  s.frame_tags = frame_tags_;
  s.trail = trail_;

  const mapping::Costmap& map = runner_->costmap();
  s.map_geometry = map.geometry();
  s.map_cells.assign(map.data(), map.data() + map.geometry().cells());
  s.grid = runner_->exploration();
  s.frontier_cells.clear();
  s.plan.clear();
  s.goal.reset();
  if (mode_ == Mode::Frontier) {
    const agents::FrontierPolicy& f = agents_->frontier();
    s.frontier_cells = f.frontiers().cells();
    s.plan = f.path();
    if (f.target()) s.goal = f.target()->goal;
  }
  s.candidates.clear();
  if (mode_ == Mode::Search) {
    const agents::SearcherPolicy& p = agents_->searcher();
    const std::vector<agents::SearcherPolicy::Candidate>& cs = p.candidates();
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const agents::SearcherPolicy::Candidate& c = cs[i];
      if (!map.geometry().contains(c.goal.x(), c.goal.y())) continue;  // the stop choice
      s.candidates.push_back({map.cell_to_world(c.goal.x(), c.goal.y()), c.kind, c.value,
                              static_cast<int>(i) == p.chosen()});
    }
    s.plan = p.path();
    if (p.goal()) s.goal = p.goal()->goal;
  }

  // The policy's last choice, as it computed it; before the first step of an episode, what it
  // makes of the current state.
  s.decision.tabular = AgentSet::uses_table(mode_);
  if (show_choice_ && last_) {
    s.decision.choice = last_->choice;
    s.decision.step = last_->step;
  } else {
    const double tau = tau_for(mode_);
    s.decision.choice = runner_->assess(std::isnan(tau) ? scene_.config.learning.tau_min : tau);
    s.decision.step = step_ + 1;
  }
  s.history = history_.series();

  const sensors::RgbdFrame* f = stack_->last_frame();
  s.has_frame = f != nullptr && !f->rgb.empty();
  s.frame_id = frames_;
  if (s.has_frame) s.frame = *f;
}

}  // namespace sar::gui
