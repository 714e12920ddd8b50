#pragma once
/// StepHistory: the per-step series the plots show, kept for the most recent steps only.

#include <cstddef>

#include "app/gui/snapshot.h"
#include "engine/experiment/episode_runner.h"

namespace sar::gui {

/// Appends one entry per step; beyond capacity the oldest entries are dropped in blocks.
class StepHistory {
 public:
  /// Keeps at least the last `capacity` steps.
  explicit StepHistory(std::size_t capacity = 2000) : capacity_(capacity) {}

  /// Records a step.
  void push(const experiment::StepRecord& r);
  /// Forgets everything; the next step pushed is first_step.
  void clear(long first_step);
  /// The series, oldest first.
  const History& series() const { return h_; }

 private:
  std::size_t capacity_;
  History h_;
};

}  // namespace sar::gui
