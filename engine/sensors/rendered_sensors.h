#pragma once
/// RenderedSensors: the default backend — Kinect frames from an RgbdSource (OpenGL in render/),
/// depth -> scan as depthimage_to_laserscan, apriltag on the RGB image.

#include <array>
#include <cstdint>
#include <optional>

#include "engine/config/config.h"
#include "engine/sensors/camera_effects.h"
#include "engine/sensors/detection_faults.h"
#include "engine/sensors/kinect_noise.h"
#include "engine/sensors/rgbd_source.h"
#include "engine/sensors/sensor_frame.h"
#include "engine/world/world.h"

namespace sar::sensors {

/// Sensing from rendered frames; the RgbdSource (not owned) must outlive it.
///
/// Frames go through a two-stage pipeline: submit() reads back the frame the source is drawing,
/// if any, and starts drawing the new one; collect() scans and searches the oldest frame, so that
/// llvmpipe's threads draw frame k + 1 while the detector reads frame k (and while Simbody runs).
/// Only what sensing needs is drawn and read back: the scan band of depth, and the grey image in
/// the regions where a tag can be (TagDetector::regions(), computed at submit(); the whole grey
/// image when detector.regions is false or the regions cover most of the frame). last_frame()
/// completes the frame for display, drawing it again whole when it was drawn in parts. With
/// Kinect noise or camera effects on, every frame is drawn and read back whole, at once (the
/// noise runs over the whole image, in frame order).
class RenderedSensors : public Sensors {
 public:
  /// noise_seed seeds the Kinect noise, the camera effects (kinect.rgb) and the detection
  /// faults. The source draws the shading itself (KinectRenderer::set_shaded); the rest of the
  /// camera effects are applied here, to every frame read back whole.
  RenderedSensors(RgbdSource& source, const world::World& world, const CameraModel& camera,
                  const Config& config, std::uint64_t noise_seed);

  void capture(const Pose2& pose, SensorFrame& frame) override;
  void submit(const Pose2& pose) override;
  void collect(SensorFrame& frame) override;
  const char* name() const override { return "rendered"; }
  std::string random_state() const override;
  void restore_random_state(const std::string& state) override;

  /// The frame last collected (after noise), whole, for display and PNG output. Completes it from
  /// the source on first use (drawing it again when the source has drawn another frame since),
  /// so call it on the thread that captures; not while kMaxPending frames are pending.
  const RgbdFrame& last_frame() const;

 private:
  /// One frame on its way through the pipeline.
  struct Slot {
    Pose2 pose;
    Motion motion;
    TagRegions regions;  ///< where the detector searches this frame (detector.regions)
    RgbdFrame rgbd;
    bool partial = false;  ///< rgbd holds only what sensing needs
  };

  /// Frame n's slot (frames are numbered in submission order).
  Slot& slot(std::uint64_t n) const { return slots_[static_cast<std::size_t>(n % kMaxPending)]; }
  /// Reads back the frame the source is drawing, if any.
  void read_in_flight() const;

  RgbdSource& source_;
  const world::World& world_;
  CameraModel camera_;
  ScanGeometry scan_;
  TagDetector detector_;
  bool regions_ = true;  ///< detector.regions
  FrameParts parts_;     ///< what the next frame must have, reused
  std::optional<KinectNoise> noise_;
  std::optional<CameraEffects> effects_;  ///< when kinect.rgb post-processes frames
  DetectionFaults faults_;

  // Frame counters: collected_ <= read_ <= submitted_ <= collected_ + kMaxPending; at most one
  // frame (read_, when read_ < submitted_) is being drawn. Mutable because last_frame(), which
  // is logically const, completes frames.
  mutable std::array<Slot, kMaxPending> slots_;
  std::uint64_t submitted_ = 0;
  mutable std::uint64_t read_ = 0;  ///< frames read back from the source
  std::uint64_t collected_ = 0;
};

}  // namespace sar::sensors
