#include "engine/experiment/step_sensing.h"

#include <algorithm>

#include "engine/core/stage_clock.h"

namespace sar::experiment {

StepSensing::StepSensing(sim::Robot& robot, sensors::Sensors& sensors, const Config& config)
    : robot_(robot), sensors_(sensors), sectors_(config.scan.sectors) {}

void StepSensing::begin(Observation& out) {
  out.tags.clear();
  out.pairs.clear();
  out.frames = 0;
  out.bumps = {};
}

void StepSensing::take_frame(const Pose2& pose, Observation& out, const FrameCallback& on_frame) {
  const StageScope not_physics(Stage::Other);  // a frame taken inside Robot::execute
  sensors_.submit(pose);
  ++pending_;
  if (pending_ == sensors::Sensors::kMaxPending) collect(out, on_frame);
}

void StepSensing::collect(Observation& out, const FrameCallback& on_frame) {
  sensors_.collect(frame_);
  --pending_;
  ++out.frames;
  for (const auto& t : frame_.tags) {
    auto it = std::find_if(out.tags.begin(), out.tags.end(), [&](const auto& s) { return s.id == t.id; });
    if (it == out.tags.end()) out.tags.push_back(t);
    else *it = t;
  }
  for (int p : frame_.pairs)
    if (std::find(out.pairs.begin(), out.pairs.end(), p) == out.pairs.end()) out.pairs.push_back(p);
  if (on_frame) on_frame(frame_);
}

void StepSensing::finish(Observation& out, const FrameCallback& on_frame) {
  {
    const StageScope not_physics(Stage::Other);
    while (pending_ > 0) collect(out, on_frame);
  }
  out.pose = robot_.pose();
  out.scan = frame_.scan;
  sensors::sector_means(out.scan, sectors_, out.sectors);
  std::sort(out.tags.begin(), out.tags.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  std::sort(out.pairs.begin(), out.pairs.end());
}

sim::ActionResult StepSensing::step(sim::Action action, Observation& out, const FrameCallback& on_frame) {
  begin(out);
  sim::ActionResult r;
  try {
    const StageScope physics(Stage::Physics);
    r = robot_.execute(action, [&](const Pose2& pose, double) { take_frame(pose, out, on_frame); });
  } catch (const sim::PhysicsDiverged&) {
    // The frames already submitted are collected (and dropped), so the backend is idle again.
    const StageScope not_physics(Stage::Other);
    for (; pending_ > 0; --pending_) sensors_.collect(frame_);
    throw;
  }
  out.bumps = r.bumped;
  finish(out, on_frame);
  return r;
}

void StepSensing::observe(Observation& out, const FrameCallback& on_frame) {
  begin(out);
  take_frame(robot_.pose(), out, on_frame);
  out.bumps = robot_.bumps();
  finish(out, on_frame);
}

}  // namespace sar::experiment
