#include "engine/sensors/rendered_sensors.h"

#include <algorithm>
#include <cassert>

#include "engine/core/error.h"
#include "engine/core/stage_clock.h"

namespace sar::sensors {

RenderedSensors::RenderedSensors(RgbdSource& source, const world::World& world,
                                 const CameraModel& camera, const Config& config,
                                 std::uint64_t noise_seed)
    : source_(source),
      world_(world),
      camera_(camera),
      scan_(camera, config.scan),
      detector_(config.detector),
      regions_(config.detector.regions),
      faults_(config.detection, world, camera, noise_seed) {
  if (config.kinect.noise) noise_.emplace(noise_seed);
  const RgbEffects effects = resolve_rgb_effects(config.kinect_rgb);
  if (effects.post_process()) effects_.emplace(effects, camera, noise_seed);
}

std::string RenderedSensors::random_state() const {
  return SensorStreams{noise_state(noise_), effects_ ? effects_->state() : "",
                       faults_.active() ? faults_.state() : ""}
      .join();
}

void RenderedSensors::restore_random_state(const std::string& state) {
  const SensorStreams s = SensorStreams::split(state);
  if (s.camera.empty() == effects_.has_value())
    throw InputError("sensors: the saved state's camera effects do not fit kinect.rgb here");
  if (s.faults.empty() == faults_.active())
    throw InputError("sensors: the saved state's detection faults do not fit the config here");
  std::optional<CameraEffects> effects = effects_;
  if (effects) effects->restore(s.camera);
  DetectionFaults faults = faults_;
  if (faults_.active()) faults.restore(s.faults);
  restore_noise_state(noise_, s.noise);
  effects_ = effects;
  faults_ = faults;
}

void RenderedSensors::read_in_flight() const {
  if (read_ == submitted_) return;
  Slot& s = slot(read_);
  source_.finish_parts(s.rgbd);
  s.partial = true;
  ++read_;
}

void RenderedSensors::submit(const Pose2& pose) {
  assert(submitted_ - collected_ < static_cast<std::uint64_t>(kMaxPending));
  // Drawing and glReadPixels (which waits for llvmpipe to finish the frame) are one stage.
  const StageScope stage(Stage::Render);
  read_in_flight();  // the source draws one frame at a time
  Slot& s = slot(submitted_);
  s.pose = pose;
  s.motion = motion();
  ++submitted_;
  if (regions_) detector_.regions(camera_, pose, world_, s.regions);
  if (noise_ || effects_) {
    source_.capture(pose, s.rgbd);
    if (noise_) noise_->apply(s.rgbd.depth);
    if (effects_) effects_->apply(s.rgbd, s.motion);
    s.partial = false;
    read_ = submitted_;
  } else {
    parts_.first_row = scan_.first_row();
    parts_.rows = scan_.rows();
    parts_.whole_grey = !regions_ || s.regions.full_frame;
    parts_.grey.assign(s.regions.regions.begin(), s.regions.regions.end());
    source_.begin(pose, parts_);  // read back by the next submit() or collect()
  }
}

void RenderedSensors::collect(SensorFrame& frame) {
  assert(collected_ < submitted_);
  if (read_ == collected_) {
    const StageScope stage(Stage::Render);
    read_in_flight();
  }
  const Slot& s = slot(collected_++);
  frame.pose = s.pose;
  {
    const StageScope stage(Stage::Scan);
    scan_.from_depth(s.rgbd, frame.scan);
  }
  const StageScope stage(Stage::Detect);
  if (regions_)
    detector_.detect(s.rgbd, camera_, world_, s.regions, frame.tags);
  else
    detector_.detect(s.rgbd, camera_, world_, frame.tags);
  std::sort(frame.tags.begin(), frame.tags.end(),
            [](const TagDetection& a, const TagDetection& b) { return a.id < b.id; });
  faults_.finish(frame);
}

void RenderedSensors::capture(const Pose2& pose, SensorFrame& frame) {
  assert(submitted_ == collected_);
  submit(pose);
  collect(frame);
}

const RgbdFrame& RenderedSensors::last_frame() const {
  static const RgbdFrame kNone;
  if (collected_ == 0) return kNone;
  // With kMaxPending frames pending the slot has been taken by a newer frame.
  assert(submitted_ - collected_ < static_cast<std::uint64_t>(kMaxPending));
  Slot& s = slot(collected_ - 1);
  if (s.partial) {
    if (!source_.complete(s.rgbd)) {
      // The source has drawn another frame since (the one in flight, or someone else's): read
      // back the one in flight, then draw this one again (the renderer is deterministic).
      read_in_flight();
      source_.capture(s.pose, s.rgbd);
    }
    s.partial = false;
  }
  return s.rgbd;
}

}  // namespace sar::sensors
