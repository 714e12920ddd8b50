#include "app/gui/sim_worker.h"

#include <cstdio>
#include <exception>

#include "app/gui/overloaded.h"
#include "engine/core/error.h"

namespace sar::gui {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

SimWorker::SimWorker(const app::Scene& scene, const SimulationSettings& settings, bool play,
                     bool verbose, CommandQueue& queue, SnapshotBuffer& out)
    : scene_(scene),
      settings_(settings),
      queue_(queue),
      out_(out),
      running_(play),
      verbose_(verbose) {
  thread_ = std::thread([this] { run(); });
}

SimWorker::~SimWorker() { stop(); }

void SimWorker::stop() {
  if (!thread_.joinable()) return;
  queue_.push(cmd::Quit{});
  thread_.join();
}

WorkerTotals SimWorker::totals() const {
  std::lock_guard lock(totals_mutex_);
  return totals_;
}

void SimWorker::log(const std::string& what) {
  // One line per command on stderr: the record a person (or the Xvfb test) can follow.
  if (!verbose_) return;
  std::fprintf(stderr, "gui: %s -> %s\n", what.c_str(), state_text().c_str());
  std::fflush(stderr);
}

std::string SimWorker::state_text() const {
  if (!sim_) return "not running";
  const Pose2 p = sim_->pose();
  char buf[200];
  std::snprintf(buf, sizeof buf, "mode %s, %s, step %ld, episode %d, pose (%.3f, %.3f, %.3f)",
                mode_info(sim_->mode()).id, running_ ? "running" : "paused", sim_->steps(),
                sim_->episode(), p.x, p.y, p.yaw);
  return buf;
}

bool SimWorker::busy() const {
  if (!teleop_.empty() || single_steps_ > 0 || run_remaining_ > 0) return true;
  return running_ && sim_->mode() != Mode::Teleop;
}

bool SimWorker::apply(const Command& c) {
  const std::string name = describe(c);
  message_.clear();
  bool keep_going = true;
  bool deferred = false;  // logged after the steps it asked for
  try {
    std::visit(Overloaded{
                   [&](const cmd::Play&) {
                     if (sim_->mode() == Mode::Teleop) {
                       message_ = "teleop: drive with the arrow keys or WASD";
                     } else {
                       if (sim_->evaluation_done()) sim_->reset_episode();
                       running_ = true;
                     }
                   },
                   [&](const cmd::Pause&) {
                     running_ = false;
                     single_steps_ = run_remaining_ = 0;
                   },
                   [&](const cmd::TogglePause&) {
                     if (running_) {
                       running_ = false;
                     } else if (sim_->mode() != Mode::Teleop) {
                       if (sim_->evaluation_done()) sim_->reset_episode();
                       running_ = true;
                     }
                   },
                   [&](const cmd::Step&) {
                     running_ = false;
                     if (sim_->mode() == Mode::Teleop) {
                       message_ = "teleop: drive with the arrow keys or WASD";
                       return;
                     }
                     ++single_steps_;
                     deferred = true;
                   },
                   [&](const cmd::RunSteps& r) {
                     running_ = false;
                     run_remaining_ += r.count;
                     deferred = r.count > 0;
                   },
                   [&](const cmd::ResetEpisode&) { sim_->reset_episode(); },
                   [&](const cmd::Restart& r) {
                     running_ = false;
                     sim_->restart(r.seed);
                   },
                   [&](const cmd::SetMode& m) {
                     sim_->set_mode(m.mode);
                     if (m.mode == Mode::Teleop) running_ = false;
                   },
                   [&](const cmd::SetSpeed& s) { steps_per_frame_ = s.steps_per_frame; },
                   [&](const cmd::SetTau& t) { sim_->set_tau_override(t.tau); },
                   [&](const cmd::SetLearningRates& r) {
                     sim_->set_learning_rates(r.alpha_nn, r.alpha_rl);
                   },
                   [&](const cmd::SetSensors& s) { sim_->set_sensors(s.backend); },
                   [&](const cmd::SetScheduleSteps& s) { sim_->set_schedule_steps(s.steps); },
                   [&](const cmd::Save& s) { message_ = sim_->save(s.path); },
                   [&](const cmd::Load& l) { message_ = sim_->load(l.path); },
                   [&](const cmd::Teleop& t) {
                     if (sim_->mode() != Mode::Teleop) {
                       message_ = "teleop keys drive the robot in teleop mode only";
                       return;
                     }
                     teleop_.push_back(t.action);
                     deferred = true;
                   },
                   [&](const cmd::Quit&) { keep_going = false; },
               },
               c);
  } catch (const std::exception& e) {
    message_ = std::string("error: ") + e.what();
    error_ = std::current_exception();
    deferred = false;
  }
  ++applied_;
  dirty_ = true;
  if (deferred) {
    if (!std::holds_alternative<cmd::Teleop>(c)) pending_log_ = name;  // teleop logs every step
  } else if (keep_going) {
    log(name + (message_.empty() ? "" : " (" + message_ + ")"));
  }
  if (!message_.empty()) {
    if (message_.rfind("error: ", 0) != 0) error_ = nullptr;  // a notice replaces the error
    notice_ = message_;
  }
  return keep_going;
}

void SimWorker::step_once() {
  bool log_after = false;
  std::string teleop_log;
  if (!teleop_.empty()) {
    sim_->set_teleop(teleop_.front());
    teleop_log = std::string("teleop ") + sim::action_name(teleop_.front());
    teleop_.pop_front();
  } else if (single_steps_ > 0) {
    --single_steps_;
    log_after = single_steps_ == 0;
  } else if (run_remaining_ > 0) {
    --run_remaining_;
    log_after = run_remaining_ == 0;
  } else if (steps_per_frame_ > 0) {
    --credit_;
  }
  const double sim_before = sim_->sim_time();
  try {
    const experiment::StepRecord r = sim_->step();
    // A diverged step is a warning and an episode reset; the run goes on (docs/architecture.md §4).
    if (r.physics_reset) {
      notice_ = "warning: " + experiment::physics_reset_message(r, sim_->physics_resets());
      error_ = nullptr;
      log(notice_);
    }
  } catch (const std::exception& e) {
    running_ = false;
    single_steps_ = run_remaining_ = 0;
    teleop_.clear();
    notice_ = std::string("error: ") + e.what();
    error_ = std::current_exception();
    log(notice_);
    dirty_ = true;
    return;
  }
  // Episode resets drop the robot's clock to 0; count only forward time.
  const double dsim = std::max(0.0, sim_->sim_time() - sim_before);
  ++window_steps_;
  window_sim_ += dsim;
  {
    std::lock_guard lock(totals_mutex_);
    ++totals_.steps;
    totals_.sim_seconds += dsim;
  }
  dirty_ = true;
  if (sim_->evaluation_done() && (running_ || run_remaining_ > 0)) {
    running_ = false;
    if (run_remaining_ > 0) {
      run_remaining_ = 0;
      log_after = true;
    }
    notice_ = sim_->evaluation_summary();
    error_ = nullptr;
    log(notice_);
  }
  if (!teleop_log.empty()) log(teleop_log);
  if (log_after && !pending_log_.empty()) {
    log(pending_log_);
    pending_log_.clear();
  }
}

void SimWorker::publish() {
  const auto now = Clock::now();
  sim_->fill(back_);
  back_.version = ++version_;
  back_.running = running_;
  back_.busy = busy();
  back_.applied_commands = applied_;
  back_.steps_per_frame = steps_per_frame_;
  back_.message = notice_;
  back_.error = error_;
  back_.fatal = nullptr;
  back_.steps_per_second = steps_per_second_;
  back_.realtime_factor = realtime_factor_;
  out_.publish(back_);
  last_publish_ = now;
  dirty_ = false;
}

void SimWorker::run() {
  try {
    sim_ = std::make_unique<Simulation>(scene_, settings_);
  } catch (const std::exception& e) {
    // Nothing to simulate: report it and wait for the UI to quit.
    Snapshot s;
    s.fatal = std::current_exception();
    s.fatal_message = e.what();
    if (verbose_) std::fprintf(stderr, "gui: error: %s\n", e.what());
    s.version = ++version_;
    out_.publish(s);
    Command c;
    for (;;) {
      while (queue_.pop(c))
        if (std::holds_alternative<cmd::Quit>(c)) return;
      queue_.wait(std::chrono::milliseconds(100), queue_.frames());
    }
  }
  if (verbose_) {
    std::fprintf(stderr, "gui: worker ready (%s sensors, seed %llu) -> %s\n",
                 sim_->sensors().c_str(), static_cast<unsigned long long>(sim_->seed()),
                 state_text().c_str());
    std::fflush(stderr);
  }
  publish();
  long seen_frames = queue_.frames();
  window_start_ = Clock::now();
  Command c;
  for (;;) {
    while (queue_.pop(c))
      if (!apply(c)) return;
    const long frames = queue_.frames();
    if (frames != seen_frames) {
      credit_ = std::min<long>(credit_ + (frames - seen_frames) * steps_per_frame_,
                               2L * steps_per_frame_);
      seen_frames = frames;
    }
    const bool paced = teleop_.empty() && single_steps_ == 0 && run_remaining_ == 0;
    const bool can_step = busy() && (!paced || steps_per_frame_ == 0 || credit_ > 0);
    if (can_step) {
      const auto t0 = Clock::now();
      step_once();
      const auto now = Clock::now();
      const double w = seconds(now - window_start_);
      if (w >= 0.5) {
        steps_per_second_ = window_steps_ / w;
        realtime_factor_ = window_sim_ / w;
        window_start_ = now;
        window_steps_ = 0;
        window_sim_ = 0.0;
      }
      // Publish when the UI has taken the last snapshot, so copies follow its frame rate.
      if (!out_.pending() || now - last_publish_ > std::chrono::milliseconds(250) || !busy())
        publish();
      {
        // Wall time of stepping and publishing: the worker's real throughput.
        std::lock_guard lock(totals_mutex_);
        totals_.busy_seconds += seconds(Clock::now() - t0);
      }
      continue;
    }
    if (!busy()) {
      steps_per_second_ = realtime_factor_ = 0.0;
      window_start_ = Clock::now();
      window_steps_ = 0;
      window_sim_ = 0.0;
    }
    if (dirty_) publish();
    queue_.wait(std::chrono::milliseconds(50), seen_frames);
  }
}

}  // namespace sar::gui
