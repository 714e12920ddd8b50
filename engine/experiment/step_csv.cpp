#include "engine/experiment/step_csv.h"

#include <cmath>
#include <cstdio>

#include "engine/core/error.h"

namespace sar::experiment {
namespace {

/// Fixed-format number; NaN (a policy with no Q-value) is an empty field.
void field(std::FILE* f, double v, const char* fmt) {
  std::fputc(',', f);
  if (!std::isnan(v)) std::fprintf(f, fmt, v);
}

}  // namespace

const char* StepCsv::header() {
  return "step,episode,action,tau,r_collision,r_exploration,r_victim,reward,q,victim_output,"
         "coverage,pairs_found,pairs_in_view,x,y,yaw,bump_left,bump_front,bump_right,frames";
}

StepCsv::StepCsv(std::string path) {
  file_.emplace(std::move(path), IfUnfinished::keep);
  std::fprintf(file_->stream(), "%s\n", header());
}

StepCsv::~StepCsv() = default;  // an uncommitted AtomicFile::keep: the rows go to .partial

void StepCsv::write(const StepRecord& r) {
  std::FILE* f = file_->stream();
  std::fprintf(f, "%ld,%d,%s", r.step, r.episode, sim::action_name(r.choice.action));
  field(f, r.tau, "%.6f");
  field(f, r.reward.collision, "%.6f");
  field(f, r.reward.exploration, "%.6f");
  field(f, r.reward.victim, "%.6f");
  field(f, r.reward.total(), "%.6f");
  field(f, r.choice.q, "%.6f");
  field(f, r.choice.victim_output, "%.6f");
  field(f, r.coverage, "%.6f");
  std::fprintf(f, ",%d,", r.pairs_found);
  for (std::size_t i = 0; i < r.pairs_in_view.size(); ++i)
    std::fprintf(f, "%s%d", i ? ";" : "", r.pairs_in_view[i]);
  field(f, r.pose.x, "%.4f");
  field(f, r.pose.y, "%.4f");
  field(f, r.pose.yaw, "%.4f");
  std::fprintf(f, ",%d,%d,%d,%d\n", r.bumps.left, r.bumps.front, r.bumps.right, r.frames);
}

std::string StepCsv::keep_partial() {
  if (!file_) return "";
  std::string kept = file_->keep_partial();
  file_.reset();
  return kept;
}

void StepCsv::close() {
  if (!file_) return;
  try {
    file_->commit();
  } catch (...) {
    file_.reset();
    throw;
  }
  file_.reset();
}

}  // namespace sar::experiment
