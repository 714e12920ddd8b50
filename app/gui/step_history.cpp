#include "app/gui/step_history.h"

namespace sar::gui {
namespace {

void drop_front(std::vector<float>& v, std::size_t n) {
  v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
}

}  // namespace

void StepHistory::push(const experiment::StepRecord& r) {
  if (h_.size() == 0) h_.first_step = r.step;
  h_.total.push_back(static_cast<float>(r.reward.total()));
  h_.collision.push_back(static_cast<float>(r.reward.collision));
  h_.exploration.push_back(static_cast<float>(r.reward.exploration));
  h_.victim.push_back(static_cast<float>(r.reward.victim));
  h_.coverage.push_back(static_cast<float>(r.coverage));
  h_.victims.push_back(static_cast<float>(r.pairs_found));
  h_.tau.push_back(static_cast<float>(r.tau));  // NaN in teleop: a gap in the plot
  // Drop a block at a time so that the cost of erasing stays small per step.
  const std::size_t block = capacity_ / 5 + 1;
  if (h_.size() >= capacity_ + block) {
    for (auto* v : {&h_.total, &h_.collision, &h_.exploration, &h_.victim, &h_.coverage,
                    &h_.victims, &h_.tau})
      drop_front(*v, block);
    h_.first_step += static_cast<long>(block);
  }
}

void StepHistory::clear(long first_step) {
  h_ = History{};
  h_.first_step = first_step;
}

}  // namespace sar::gui
