#include "engine/core/stage_clock.h"

namespace sar {

thread_local StageClock* StageClock::current_ = nullptr;

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::Other:
      return "other";
    case Stage::Physics:
      return "physics";
    case Stage::Render:
      return "render";
    case Stage::Detect:
      return "detect";
    case Stage::Scan:
      return "scan";
    case Stage::Costmap:
      return "costmap";
    case Stage::Learn:
      return "learn";
    case Stage::Count:
      break;
  }
  return "?";
}

void StageClock::install() {
  if (current_ != nullptr && current_ != this) current_->uninstall();
  current_ = this;
  running_ = Stage::Other;
  last_ = Clock::now();
}

void StageClock::uninstall() {
  if (current_ != this) return;
  switch_to(Stage::Other);
  current_ = nullptr;
}

double StageClock::total_ms() const {
  std::int64_t sum = 0;
  for (const std::int64_t v : ns_) sum += v;
  return static_cast<double>(sum) * 1e-6;
}

}  // namespace sar
