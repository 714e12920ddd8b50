#pragma once
/// SnapshotBuffer: the hand-over of Snapshots from the worker to the UI. The worker fills its own
/// back buffer and swaps it in; the UI swaps the latest out into its front buffer. Swaps move
/// vectors, never copy them, and neither side waits for the other beyond the swap itself.

#include <atomic>
#include <mutex>
#include <utility>

#include "app/gui/snapshot.h"

namespace sar::gui {

/// Double-buffered snapshot exchange (one slot between the worker's back and the UI's front).
class SnapshotBuffer {
 public:
  /// Worker: makes `back` the latest snapshot; back receives an older buffer to refill.
  void publish(Snapshot& back) {
    std::lock_guard lock(mutex_);
    std::swap(slot_, back);
    fresh_.store(true);
  }
  /// UI: swaps the latest snapshot into front when there is a newer one; true when it did.
  bool acquire(Snapshot& front) {
    if (!fresh_.load()) return false;
    std::lock_guard lock(mutex_);
    std::swap(slot_, front);
    fresh_.store(false);
    return true;
  }
  /// True while the latest published snapshot has not been taken by the UI.
  bool pending() const { return fresh_.load(); }

 private:
  std::mutex mutex_;
  Snapshot slot_;
  std::atomic<bool> fresh_{false};
};

}  // namespace sar::gui
