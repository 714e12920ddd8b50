#pragma once
/// CameraEffects: what makes the rendered Kinect RGB look like a camera's — motion blur from the
/// base's motion during the exposure, a frame-to-frame exposure gain, shot noise and read noise —
/// applied to a frame after it is read back (the shading from a light is drawn by the renderer,
/// render/scene_renderer.h). Seeded: the same seed and frames give the same images.
///
/// The levels (config kinect.rgb.level; each field can be overridden on its own):
///
/// level  | shading | read noise | shot noise    | exposure (blur) | exposure jitter
/// -------|---------|------------|---------------|-----------------|----------------
/// clean  | off     | 0 DN       | 0             | 0 s             | 0
/// low    | on      | 1.5 DN     | 0.05 DN/e-    | 5 ms            | 0.05
/// medium | on      | 4 DN       | 0.2 DN/e-     | 15 ms           | 0.15
/// high   | on      | 8 DN       | 0.5 DN/e-     | 33 ms           | 0.3
///
/// A pixel of value s (0-255, per channel) becomes s' = g s blurred along the frame's optical flow,
/// plus Gaussian noise of variance shot_noise x s' + read_noise^2, rounded and clipped; g =
/// exp(jitter x N(0, 1)) is drawn once per frame. The noise is one draw per pixel, the same in
/// the three channels (a monochrome sensor's luminance noise), so the grey image the detector
/// reads carries all of it.

#include <cstdint>
#include <string>

#include "engine/config/config.h"
#include "engine/core/counter_rng.h"
#include "engine/sensors/camera_model.h"
#include "engine/sensors/rgbd_source.h"
#include "engine/sensors/sensor_frame.h"

namespace sar::sensors {

/// The effects of one kinect.rgb section, its level's presets filled in.
struct RgbEffects {
  bool shading = false;
  double read_noise = 0.0;       ///< DN
  double shot_noise = 0.0;       ///< DN per electron
  double exposure_time = 0.0;    ///< s
  double exposure_jitter = 0.0;  ///< standard deviation of the log gain

  /// True when a frame is changed after read-back (anything but shading is on).
  bool post_process() const {
    return read_noise > 0 || shot_noise > 0 || exposure_time > 0 || exposure_jitter > 0;
  }
  /// True when nothing differs from the clean camera.
  bool clean() const { return !shading && !post_process(); }
};

/// The level's presets with the section's overrides; throws sar::InputError for an unknown level.
RgbEffects resolve_rgb_effects(const KinectRgbConfig& config);
/// The level names, cleanest first.
inline constexpr const char* kRgbLevels[] = {"clean", "low", "medium", "high"};

/// The post-processing of one camera; a key and a frame counter are all its random state.
class CameraEffects {
 public:
  CameraEffects(const RgbEffects& effects, const CameraModel& camera, std::uint64_t seed);

  /// Applies blur (by motion, using frame.depth), gain and noise to frame.rgb and rebuilds
  /// frame.grey from it; frame must be whole (rgb and every row of depth).
  void apply(RgbdFrame& frame, const Motion& motion);

  /// This frame's exposure gain (drawn from the seed and the frame number).
  double gain(std::uint64_t frame) const;
  /// Frames processed so far.
  std::uint64_t frames() const { return frames_; }
  /// The random state: the stream's key and the frame counter, as text.
  std::string state() const { return counter_state(seed_, frames_); }
  /// Continues from state(); throws sar::InputError when it is not one.
  void restore(const std::string& state);

  const RgbEffects& effects() const { return effects_; }

 private:
  void blur(RgbdFrame& frame, const Motion& motion);

  RgbEffects effects_;
  CameraModel camera_;
  std::uint64_t seed_;
  std::uint64_t frames_ = 0;
  std::vector<std::uint8_t> scratch_;
};

/// cv::COLOR_RGB2GRAY of an 8-bit RGB image (BT.601 integer weights), into grey.
void rgb_to_grey(const std::vector<std::uint8_t>& rgb, std::vector<std::uint8_t>& grey);

}  // namespace sar::sensors
