#pragma once
/// RgbdSource: where Kinect frames come from; render/ implements it with OpenGL.

#include <cstdint>
#include <vector>

#include "engine/core/pose2.h"

namespace sar::sensors {

/// One Kinect frame, rows top-down (row 0 is the top of the image, as the camera sees it).
struct RgbdFrame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3, sRGB
  std::vector<float> depth;       ///< width * height, metres along the optical axis, NaN = invalid,
                                  ///< -inf = a surface nearer than depth_min (blind zone)

  /// Depth at pixel (u, v).
  float depth_at(int u, int v) const { return depth[static_cast<std::size_t>(v) * width + u]; }
};

/// A producer of RGB-D frames for a robot at a pose. Implementations reuse the frame's buffers.
class RgbdSource {
 public:
  virtual ~RgbdSource() = default;
  /// Fills frame with what the Kinect of a base at `base` sees.
  virtual void capture(const Pose2& base, RgbdFrame& frame) = 0;
};

}  // namespace sar::sensors
