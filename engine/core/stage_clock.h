#pragma once
/// StageClock: wall time spent per stage of a step (physics, rendering, detection, ...), for
/// `sar bench` and the benchmarks; off (a thread-local pointer test per hook) unless installed.
///
/// Accounting is exclusive: a StageScope switches the thread's current stage and charges the time
/// since the last switch to the stage that was running, so a stage nested in another (a Kinect
/// frame taken inside Robot::execute) is not also counted in the outer one. Time outside every
/// scope goes to Stage::Other. One clock per thread; hooks on a thread with none cost a branch.

#include <array>
#include <chrono>
#include <cstdint>

namespace sar {

/// The stages of one step that `sar bench` breaks down (docs/architecture.md §4).
enum class Stage : int {
  Other = 0,  ///< everything not below: encoding, rewards, exploration grid, bookkeeping
  Physics,    ///< Simbody: Robot::execute minus the frames taken inside it
  Render,     ///< drawing Kinect frames, waiting for llvmpipe and reading them back (rendered);
              ///< what llvmpipe draws while the caller goes on is not counted here
  Detect,     ///< AprilTag detection (rendered) or the tag visibility model (geometric)
  Scan,       ///< depth -> scan (rendered) or ray casting (geometric)
  Costmap,    ///< cost-map ray tracing, footprint clearing, coverage
  Learn,      ///< the policy: action choice, victim check and the Q-network update
  Count
};

/// Short lower-case name of a stage ("physics", "render", ...).
const char* stage_name(Stage s);

/// Accumulated nanoseconds per stage on one thread while installed.
class StageClock {
 public:
  using Clock = std::chrono::steady_clock;

  /// Makes this the calling thread's clock (replacing any other) and starts it in Stage::Other.
  void install();
  /// Stops it: charges the running stage and detaches it from the thread.
  void uninstall();
  /// Zeroes every total (installed or not).
  void clear() { ns_.fill(0); }

  /// Nanoseconds charged to stage s.
  std::int64_t ns(Stage s) const { return ns_[static_cast<std::size_t>(s)]; }
  /// Milliseconds charged to stage s.
  double ms(Stage s) const { return static_cast<double>(ns(s)) * 1e-6; }
  /// Milliseconds over every stage.
  double total_ms() const;

  /// The calling thread's clock, or nullptr.
  static StageClock* current() { return current_; }

  /// Charges the time since the last switch to the running stage and makes `next` run;
  /// returns the stage that was running.
  Stage switch_to(Stage next) {
    const Clock::time_point now = Clock::now();
    ns_[static_cast<std::size_t>(running_)] += (now - last_).count();
    last_ = now;
    const Stage previous = running_;
    running_ = next;
    return previous;
  }

 private:
  static thread_local StageClock* current_;
  std::array<std::int64_t, static_cast<std::size_t>(Stage::Count)> ns_{};
  Stage running_ = Stage::Other;
  Clock::time_point last_{};
};

/// Runs `stage` on the thread's clock for the scope's lifetime (nothing when none is installed).
class StageScope {
 public:
  explicit StageScope(Stage stage) : clock_(StageClock::current()) {
    if (clock_ != nullptr) previous_ = clock_->switch_to(stage);
  }
  ~StageScope() {
    if (clock_ != nullptr) clock_->switch_to(previous_);
  }
  StageScope(const StageScope&) = delete;
  StageScope& operator=(const StageScope&) = delete;

 private:
  StageClock* clock_;
  Stage previous_ = Stage::Other;
};

}  // namespace sar
