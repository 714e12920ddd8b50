#pragma once
/// RenderedSensors: the default backend — Kinect frames from an RgbdSource (OpenGL in render/),
/// depth -> scan as depthimage_to_laserscan, apriltag on the RGB image.

#include <array>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "engine/config/config.h"
#include "engine/core/stage_clock.h"
#include "engine/sensors/kinect_noise.h"
#include "engine/sensors/rgbd_source.h"
#include "engine/sensors/sensor_frame.h"
#include "engine/world/world.h"

namespace sar::sensors {

/// Sensing from rendered frames; the RgbdSource (not owned) must outlive it.
///
/// A frame goes through a pipeline: submit() reads back the frame the source is drawing, if any,
/// hands it to a worker thread (scan and tag detection) and starts drawing the new one; collect()
/// waits for the oldest frame's results. So llvmpipe draws one frame while the worker searches
/// another and the caller's thread runs Simbody. Only what sensing needs is read back (the grey
/// image and the scan band of depth); last_frame() completes the frame for display. With Kinect
/// noise on, every frame is read back whole, at once (the noise runs over the whole image, in
/// frame order). All calls come from one thread, the one the source's GL context is current on.
class RenderedSensors : public Sensors {
 public:
  /// noise_seed is used when config.kinect.noise is on. Starts the worker thread.
  RenderedSensors(RgbdSource& source, const world::World& world, const CameraModel& camera,
                  const Config& config, std::uint64_t noise_seed);
  /// Stops the worker thread.
  ~RenderedSensors() override;
  RenderedSensors(const RenderedSensors&) = delete;
  RenderedSensors& operator=(const RenderedSensors&) = delete;

  void capture(const Pose2& pose, SensorFrame& frame) override;
  void submit(const Pose2& pose) override;
  void collect(SensorFrame& frame) override;
  const char* name() const override { return "rendered"; }

  /// The frame last collected (after noise), whole, for display and PNG output. Completes it from
  /// the source on first use (drawing it again when the source has drawn another frame since).
  /// Not while kMaxPending frames are pending (between such a submit() and its collect()).
  const RgbdFrame& last_frame() const;

  /// Milliseconds the worker thread has spent in stage s (Stage::Scan, Stage::Detect) so far.
  double worker_ms(Stage s) const;

 private:
  /// One frame on its way through the pipeline.
  struct Slot {
    Pose2 pose;
    RgbdFrame rgbd;
    SensorFrame result;    ///< the worker's scan and detections
    bool partial = false;  ///< rgbd holds only what sensing needs
  };

  /// Frame n's slot (frames are numbered in submission order).
  Slot& slot(std::uint64_t n) const { return slots_[static_cast<std::size_t>(n % kMaxPending)]; }
  /// Reads back the frame the source is drawing, if any, and queues it for the worker.
  void read_in_flight() const;
  /// Queues frame read_ for the worker.
  void enqueue() const;
  /// The worker thread: scans and detects queued frames in order.
  void work();
  /// Scan, tags and pairs of one frame (on the worker).
  void process(Slot& s);

  RgbdSource& source_;
  const world::World& world_;
  CameraModel camera_;
  ScanGeometry scan_;
  TagDetector detector_;  ///< used by the worker only
  std::optional<KinectNoise> noise_;

  // Frame counters: collected_ <= done_ <= read_ <= submitted_ <= collected_ + kMaxPending.
  // The worker owns the slots of frames [done_, read_); the caller's thread all others. The
  // pipeline's state is mutable because last_frame(), logically const, completes frames.
  mutable std::array<Slot, kMaxPending> slots_;
  std::uint64_t submitted_ = 0;
  mutable std::uint64_t read_ = 0;  ///< frames read back (and queued)
  std::uint64_t done_ = 0;          ///< frames the worker has finished (guarded by mutex_)
  std::uint64_t collected_ = 0;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  bool stop_ = false;               ///< guarded by mutex_
  std::exception_ptr failure_;      ///< a worker exception, rethrown by collect()
  StageClock worker_clock_;         ///< the worker's time per stage (guarded by mutex_ for reads)
  std::thread worker_;              ///< last: starts once everything above exists
};

}  // namespace sar::sensors
