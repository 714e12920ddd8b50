#include "engine/sensors/rendered_sensors.h"

#include <algorithm>
#include <cassert>
#include <utility>
#include <cstdlib>

namespace sar::sensors {

RenderedSensors::RenderedSensors(RgbdSource& source, const world::World& world,
                                 const CameraModel& camera, const Config& config,
                                 std::uint64_t noise_seed)
    : source_(source), world_(world), camera_(camera), scan_(camera, config.scan),
      detector_(config.detector) {
  if (config.kinect.noise) noise_.emplace(noise_seed);
  worker_ = std::thread([this] { work(); });
}

RenderedSensors::~RenderedSensors() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void RenderedSensors::work() {
  worker_clock_.install();
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stop_ || done_ < read_; });
    if (done_ == read_) break;  // stopped, nothing left
    Slot& s = slot(done_);
    lock.unlock();
    std::exception_ptr failure;
    try {
      process(s);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    if (failure && !failure_) failure_ = failure;
    ++done_;
    changed_.notify_all();
  }
  worker_clock_.uninstall();
}

void RenderedSensors::process(Slot& s) {
  SensorFrame& r = s.result;
  r.pose = s.pose;
  {
    const StageScope stage(Stage::Scan);
    scan_.from_depth(s.rgbd, r.scan);
  }
  const StageScope stage(Stage::Detect);
  detector_.detect(s.rgbd, camera_, world_, r.tags);
  std::sort(r.tags.begin(), r.tags.end(),
            [](const TagDetection& a, const TagDetection& b) { return a.id < b.id; });
  pairs_in_view(r.tags, world_, r.pairs);
}

static const bool kSync = std::getenv("SAR_NO_WORKER") != nullptr;  // TEMPORARY A/B

void RenderedSensors::enqueue() const {
  if (kSync) {
    ++read_;
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++read_;
  }
  changed_.notify_all();
}

void RenderedSensors::read_in_flight() const {
  if (read_ == submitted_) return;
  Slot& s = slot(read_);
  source_.finish_depth_rows(s.rgbd, scan_.first_row(), scan_.rows());
  s.partial = true;
  enqueue();
}

void RenderedSensors::submit(const Pose2& pose) {
  assert(submitted_ - collected_ < static_cast<std::uint64_t>(kMaxPending));
  // Drawing and glReadPixels (which waits for llvmpipe to finish the frame) are one stage.
  const StageScope stage(Stage::Render);
  read_in_flight();  // the source draws one frame at a time
  Slot& s = slot(submitted_);
  s.pose = pose;
  ++submitted_;
  if (noise_) {
    source_.capture(pose, s.rgbd);
    noise_->apply(s.rgbd.depth);
    s.partial = false;
    enqueue();
  } else {
    source_.begin(pose);  // read back by the next submit() or collect()
  }
}

void RenderedSensors::collect(SensorFrame& frame) {
  assert(collected_ < submitted_);
  if (read_ == collected_) {
    const StageScope stage(Stage::Render);
    read_in_flight();
  }
  {
    // The caller's thread waits here for what the worker has not finished.
    const StageScope stage(Stage::Detect);
    if (kSync) { process(slot(collected_)); std::lock_guard<std::mutex> l(mutex_); done_ = collected_ + 1; }
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return done_ > collected_; });
    if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
  }
  // Swapping hands the slot the caller's old buffers to fill next time: nothing is allocated.
  std::swap(frame, slot(collected_).result);
  ++collected_;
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
      // The source has drawn another frame since (one in flight, or someone else's): read back
      // the one in flight, then draw this one again (the renderer is deterministic).
      read_in_flight();
      source_.capture(s.pose, s.rgbd);
    }
    s.partial = false;
  }
  return s.rgbd;
}

double RenderedSensors::worker_ms(Stage s) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return worker_clock_.ms(s);
}

}  // namespace sar::sensors
