#pragma once
/// CommandQueue: the small mutex-guarded queue from the UI thread to the worker, plus the UI's
/// frame counter the worker paces "N steps per frame" against.

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>

#include "app/gui/command.h"

namespace sar::gui {

/// Many producers (the UI), one consumer (the worker). Never blocks the producer for long.
class CommandQueue {
 public:
  /// Queues a command and wakes the worker; returns its sequence number (1, 2, ...).
  long push(Command command) {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(command));
    ++pushed_;
    wake_.notify_one();
    return pushed_;
  }
  /// Takes the oldest command, if any.
  bool pop(Command& out) {
    std::lock_guard lock(mutex_);
    if (queue_.empty()) return false;
    out = std::move(queue_.front());
    queue_.pop_front();
    return true;
  }
  /// Counts one drawn UI frame and wakes the worker.
  void tick_frame() {
    std::lock_guard lock(mutex_);
    ++frames_;
    wake_.notify_one();
  }
  /// UI frames counted so far.
  long frames() const {
    std::lock_guard lock(mutex_);
    return frames_;
  }
  /// Commands pushed so far.
  long pushed() const {
    std::lock_guard lock(mutex_);
    return pushed_;
  }
  /// Waits up to timeout for a command or a frame newer than seen_frames.
  void wait(std::chrono::milliseconds timeout, long seen_frames) {
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, timeout, [&] { return !queue_.empty() || frames_ != seen_frames; });
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Command> queue_;
  long frames_ = 0;
  long pushed_ = 0;
};

}  // namespace sar::gui
