#include "app/gui/sim_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/core/error.h"
#include "engine/learning/boltzmann.h"
#include "engine/learning/checkpoint.h"

namespace sar::gui {
namespace {

constexpr std::size_t kMaxTrail = 20000;

/// Column of a table action in TabularQ order (turn left, forward, turn right), -1 otherwise.
int table_column(sim::Action a) {
  switch (a) {
    case sim::Action::L90: return 0;
    case sim::Action::Forward: return 1;
    case sim::Action::R90: return 2;
    default: return -1;
  }
}

}  // namespace

SimRun::SimRun(const cli::Scene& scene, const RunSettings& settings)
    : scene_(scene), settings_(settings), mode_(settings.mode) {
  if (!mode_info(mode_).available) throw Error(std::string("--mode: ") + mode_info(mode_).unavailable);
  agents_ = std::make_unique<AgentSet>(scene_, settings_.seed);
  policy_.set(*agents_->policy(mode_));
  build_runner();
  new_episode();
}

SimRun::~SimRun() {
  runner_.reset();  // before the sensors it holds, and the GL context they own
  stack_.reset();
}

void SimRun::build_runner() {
  cli::SimOptions o;
  o.sensors = settings_.sensors;
  o.seed = settings_.seed;
  stack_ = std::make_unique<cli::SensorStack>(scene_, o);
  runner_ = std::make_unique<experiment::EpisodeRunner>(scene_.world, scene_.config, stack_->sensors(),
                                                        policy_, settings_.seed);
}

void SimRun::new_episode() {
  if (runner_->episode() > 0) sim_time_before_ += runner_->robot().time();
  runner_->reset_episode();
  episode_started();
}

void SimRun::episode_started() {
  episode_step_ = 0;
  explored_at_ = victims_at_ = -1;
  trail_.clear();
  trail_.emplace_back(static_cast<float>(pose().x), static_cast<float>(pose().y));
  frame_tags_ = runner_->observation().tags;  // the episode's first observation is one frame
  decision_ = Decision{};
  has_last_ = false;
  if (settings_.sensors == "rendered") ++frames_;
}

void SimRun::reset_episode() { new_episode(); }

void SimRun::restart(std::uint64_t seed) {
  runner_.reset();
  stack_.reset();
  settings_.seed = seed;
  agents_ = std::make_unique<AgentSet>(scene_, seed);
  policy_.set(*agents_->policy(mode_));
  build_runner();
  step_ = training_steps_ = 0;
  episodes_before_ = 0;
  sim_time_before_ = 0.0;
  history_.clear(1);
  new_episode();
}

void SimRun::set_sensors(const std::string& backend) {
  if (backend != "rendered" && backend != "geometric")
    throw Error("sensors: '" + backend + "' is not rendered or geometric");
  if (backend == settings_.sensors) return;
  // Tear the old backend down first: a rendered one owns a GL context, and its GL objects must
  // be deleted while that context (not the new one) is current. The episode count goes on.
  const std::string old = settings_.sensors;
  episodes_before_ += runner_->episode();
  sim_time_before_ += runner_->robot().time();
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

void SimRun::set_mode(Mode mode) {
  const ModeInfo& info = mode_info(mode);
  if (!info.available) throw Error(info.unavailable);
  agents::Policy* p = agents_->policy(mode);
  if (p == nullptr) throw Error(std::string(info.id) + ": not built");
  mode_ = mode;
  policy_.set(*p);
  decision_ = Decision{};
  if (evaluates(mode)) new_episode();
}

void SimRun::set_schedule_steps(long steps) {
  if (steps < 1) throw Error("tau decay: needs at least 1 step");
  settings_.schedule_steps = steps;
}

double SimRun::tau_for(Mode mode) const {
  const LearningConfig& lc = scene_.config.learning;
  switch (mode) {
    case Mode::RandomWalk: return 1.0;
    case Mode::Teleop:
    case Mode::Frontier: return std::numeric_limits<double>::quiet_NaN();  // no temperature
    case Mode::Evaluate: return tau_override_.value_or(lc.tau_min);
    default: break;
  }
  if (tau_override_) return *tau_override_;
  return learning::TauSchedule(lc.tau_max, lc.tau_min, settings_.schedule_steps).at(training_steps_);
}

Decision SimRun::decide(double tau) {
  Decision d;
  d.valid = true;
  d.step = step_ + 1;
  d.tau = tau;
  if (AgentSet::uses_table(mode_)) {
    d.tabular = true;
    const int s = agents_->tabular().state_of(runner_->observation());
    for (int a = 0; a < learning::TabularQ::kActions; ++a) d.q.push_back(agents_->table().q(s, a));
    const double ones[3] = {1.0, 1.0, 1.0};
    d.probs.resize(3);
    learning::boltzmann_probabilities(d.q.data(), ones, 3, tau, d.probs.data());
    return d;
  }
  const Eigen::VectorXd& q = agents_->network().q(runner_->state());
  d.q.assign(q.data(), q.data() + q.size());
  d.probs.resize(7);
  // Teleop and frontier have no temperature: show what the training schedule would pick from.
  const double t = std::isnan(tau) ? tau_for(Mode::Train) : tau;
  learning::boltzmann_probabilities(d.q.data(), agents_->motion_weights(), 7, t, d.probs.data());
  d.tau = t;
  return d;
}

experiment::StepRecord SimRun::step() {
  const double tau = tau_for(mode_);
  decision_ = decide(tau);
  const double runner_tau = std::isnan(tau) ? scene_.config.learning.tau_min : tau;
  last_ = runner_->step(step_ + 1, runner_tau, [this](const sensors::SensorFrame& f) {
    if (trail_.size() >= kMaxTrail) {
      // Keep every other point: the whole path stays, at half the density.
      std::size_t j = 0;
      for (std::size_t i = 0; i < trail_.size(); i += 2) trail_[j++] = trail_[i];
      trail_.resize(j);
    }
    trail_.emplace_back(static_cast<float>(f.pose.x), static_cast<float>(f.pose.y));
    frame_tags_ = f.tags;
  });
  if (std::isnan(tau)) last_.tau = std::numeric_limits<double>::quiet_NaN();
  has_last_ = true;
  decision_.chosen = decision_.tabular ? table_column(last_.action)
                                       : (static_cast<int>(last_.action) < 7 ? static_cast<int>(last_.action) : -1);
  ++step_;
  ++episode_step_;
  frames_ += last_.frames;
  if (mode_ == Mode::Train || mode_ == Mode::Tabular) ++training_steps_;
  history_.push(last_);
  if (last_.physics_reset) {  // the runner has started the new episode already
    episode_started();
    return last_;
  }
  if (evaluates(mode_)) {
    if (explored_at_ < 0 && last_.exploration_complete) explored_at_ = episode_step_;
    if (victims_at_ < 0 && runner_->all_victims_found()) victims_at_ = episode_step_;
  } else if (last_.exploration_complete) {
    new_episode();  // map and pose reset, training goes on (DESIGN.md §7)
  }
  return last_;
}

bool SimRun::evaluation_done() const {
  if (!evaluates(mode_)) return false;
  return (explored_at_ > 0 && victims_at_ > 0) || episode_step_ >= scene_.config.episode.eval_max_steps ||
         (has_last_ && policy_.done());
}

std::string SimRun::evaluation_summary() const {
  auto at = [](long s) { return s > 0 ? std::to_string(s) : std::string("never"); };
  char cov[32];
  std::snprintf(cov, sizeof cov, "%.2f", runner_->coverage());
  return std::string(mode_info(mode_).id) + " done at step " + std::to_string(episode_step_) +
         (policy_.done() ? " (no frontier left)" : "") + ": coverage " + cov + ", victims " +
         std::to_string(runner_->victims()) + "/" + std::to_string(scene_.world.valid_pair_count()) +
         "; explored at " + at(explored_at_) + ", all victims at " + at(victims_at_);
}

double SimRun::sim_time() const { return sim_time_before_ + runner_->robot().time(); }

std::string SimRun::save(const std::string& path) {
  if (path.empty()) throw Error("save: give a checkpoint path");
  const std::string learner = AgentSet::uses_table(mode_) ? "tabular" : "rl";
  const LearningConfig& lc = scene_.config.learning;
  const learning::TauSchedule schedule(lc.tau_max, lc.tau_min, settings_.schedule_steps);
  cli::ensure_parent_dir(path);
  learning::save_checkpoint(path, experiment::make_checkpoint(scene_.config, agents_->state(learner, runner_->rng()),
                                                              schedule, training_steps_, episode(), *runner_));
  return "saved the " + learner + " learner to " + path + " (" + std::to_string(training_steps_) +
         " training steps)";
}

std::string SimRun::load(const std::string& path) {
  const learning::Checkpoint ckpt = learning::load_checkpoint(path);
  if (ckpt.policy != "rl" && ckpt.policy != "tabular")
    throw Error(path + ": a checkpoint of a '" + ckpt.policy + "' learner, which the GUI cannot drive");
  experiment::AgentState st = agents_->state(ckpt.policy, runner_->rng());
  experiment::restore_checkpoint(ckpt, path, scene_.config, st, false);
  training_steps_ = static_cast<long>(ckpt.step);
  if (ckpt.schedule_steps > 0) settings_.schedule_steps = static_cast<long>(ckpt.schedule_steps);
  decision_ = Decision{};
  return "loaded the " + ckpt.policy + " learner from " + path + " (" + std::to_string(ckpt.step) +
         " training steps)";
}

void SimRun::fill(Snapshot& s) {
  const experiment::Observation& obs = runner_->observation();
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

  s.pose = obs.pose;
  s.bumps = obs.bumps;
  s.has_action = has_last_;
  s.action = last_.action;
  s.reward = has_last_ ? last_.reward : experiment::Reward{};
  s.coverage = runner_->coverage();
  s.victims = runner_->victims();
  s.valid_pairs = scene_.world.valid_pair_count();
  s.discovered = runner_->discovered();
  s.scan = obs.scan;
  s.sectors = obs.sectors;
  s.tags = obs.tags;
  s.frame_tags = frame_tags_;
  s.pairs = obs.pairs;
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

  // Before the first decision of an episode, show what the learner makes of the current state.
  if (decision_.valid) {
    s.decision = decision_;
  } else {
    s.decision = decide(tau_for(mode_));
    s.decision.chosen = -1;
  }
  s.history = history_.series();

  const sensors::RgbdFrame* f = stack_->last_frame();
  s.has_frame = f != nullptr && !f->rgb.empty();
  s.frame_id = frames_;
  if (s.has_frame) s.frame = *f;
}

}  // namespace sar::gui
