#include "engine/experiment/step_sensing.h"

#include <algorithm>
#include <cmath>

#include "engine/core/stage_clock.h"

namespace sar::experiment {

StepSensing::StepSensing(sim::Robot& robot, sensors::Sensors& sensors, const Config& config)
    : robot_(robot),
      sensors_(sensors),
      sectors_(config.scan.sectors),
      mount_(config.kinect.mount_x, config.kinect.mount_y) {}

void StepSensing::begin(sensors::Observation& out) {
  out.tags.clear();
  out.pairs.clear();
  out.genuine_pairs.clear();
  out.frames = 0;
  out.bumps = {};
  taken_ = 0;
}

void StepSensing::take_frame(const Pose2& pose, sensors::Observation& out, const FrameSink& sink) {
  const StageScope not_physics(Stage::Other);   // a frame taken inside Robot::execute
  const Eigen::Vector3d v = robot_.velocity();  // forward, lateral, yaw rate
  sensors_.set_motion({v.x(), v.z()});
  sensors_.submit(pose);
  ++pending_;
  if (pending_ == sensors::Sensors::kMaxPending) collect(out, sink);
}

void StepSensing::collect(sensors::Observation& out, const FrameSink& sink) {
  if (taken_ == static_cast<int>(frames_.size())) frames_.emplace_back();
  sensors::SensorFrame& frame = frames_[static_cast<std::size_t>(taken_++)];
  sensors_.collect(frame);
  --pending_;
  ++out.frames;
  const double c = std::cos(frame.pose.yaw), s = std::sin(frame.pose.yaw);
  for (auto t : frame.tags) {
    // Optical z is forward, optical x to the right: the tag in the base frame, then the world.
    const Eigen::Vector2d base(mount_.x() + t.position_optical.z(),
                               mount_.y() - t.position_optical.x());
    t.floor_position = frame.pose.position() +
                       Eigen::Vector2d(c * base.x() - s * base.y(), s * base.x() + c * base.y());
    auto it =
        std::find_if(out.tags.begin(), out.tags.end(), [&](const auto& d) { return d.id == t.id; });
    if (it == out.tags.end())
      out.tags.push_back(t);
    else
      *it = t;
  }
  for (int p : frame.pairs)
    if (std::find(out.pairs.begin(), out.pairs.end(), p) == out.pairs.end()) out.pairs.push_back(p);
  for (int p : frame.genuine_pairs)
    if (std::find(out.genuine_pairs.begin(), out.genuine_pairs.end(), p) == out.genuine_pairs.end())
      out.genuine_pairs.push_back(p);
  if (sink) sink(frame);
}

void StepSensing::finish(sensors::Observation& out, const FrameSink& sink) {
  {
    const StageScope not_physics(Stage::Other);
    while (pending_ > 0) collect(out, sink);
  }
  out.pose = robot_.pose();
  out.scan = frames_[static_cast<std::size_t>(taken_ - 1)].scan;
  sensors::sector_means(out.scan, sectors_, out.sectors);
  std::sort(out.tags.begin(), out.tags.end(),
            [](const auto& a, const auto& b) { return a.id < b.id; });
  std::sort(out.pairs.begin(), out.pairs.end());
  std::sort(out.genuine_pairs.begin(), out.genuine_pairs.end());
}

sim::ActionResult StepSensing::step(sim::Action action, sensors::Observation& out,
                                    const FrameSink& sink) {
  begin(out);
  sim::ActionResult r;
  try {
    const StageScope physics(Stage::Physics);
    r = robot_.execute(action, [&](const Pose2& pose, double) { take_frame(pose, out, sink); });
  } catch (const sim::PhysicsDiverged&) {
    // The frames already submitted are collected (and dropped), so the backend is idle again.
    const StageScope not_physics(Stage::Other);
    for (; pending_ > 0; --pending_) sensors_.collect(dropped_);
    throw;
  }
  out.bumps = r.bumped;
  finish(out, sink);
  return r;
}

void StepSensing::observe(sensors::Observation& out, const FrameSink& sink) {
  begin(out);
  take_frame(robot_.pose(), out, sink);
  out.bumps = robot_.bumps();
  finish(out, sink);
}

}  // namespace sar::experiment
