#pragma once
/// RgbdSource: where Kinect frames come from; render/ implements it with OpenGL.

#include <cstdint>
#include <vector>

#include "engine/core/pose2.h"

namespace sar::sensors {

/// cv::COLOR_RGB2GRAY for 8-bit pixels: BT.601 weights in 14-bit fixed point, rounded (OpenCV's
/// R2Y, G2Y, B2Y and yuv_shift; its SIMD paths compute the same integers). The one definition of
/// the grey image every source and the camera effects make.
inline std::uint8_t grey_of(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  constexpr int kR2Y = 4899, kG2Y = 9617, kB2Y = 1868, kShift = 14;
  return static_cast<std::uint8_t>((r * kR2Y + g * kG2Y + b * kB2Y + (1 << (kShift - 1))) >>
                                   kShift);
}

/// One Kinect frame, rows top-down (row 0 is the top of the image, as the camera sees it).
struct RgbdFrame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3, sRGB
  std::vector<float> depth;       ///< width * height, metres along the optical axis, NaN = invalid,
                                  ///< -inf = a surface nearer than depth_min (blind zone)
  /// width * height luminance of rgb with cv::COLOR_RGB2GRAY's integer BT.601 weights, when the
  /// source makes it (the tag detector then uses it as is); empty when it does not.
  std::vector<std::uint8_t> grey;
  std::uint64_t serial = 0;  ///< which draw of its source this frame holds (0: not set)

  /// Depth at pixel (u, v).
  float depth_at(int u, int v) const { return depth[static_cast<std::size_t>(v) * width + u]; }
};

/// A rectangle of pixels [x0, x1) x [y0, y1), rows top-down.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  long area() const { return static_cast<long>(width()) * height(); }
  bool overlaps(const PixelRect& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
};

/// The parts of a frame the rendered sensors read: depth rows [first_row, first_row + rows) (the
/// scan band), and the grey image inside `grey` (where a tag can be) or all of it (whole_grey).
struct FrameParts {
  int first_row = 0;
  int rows = 0;
  bool whole_grey = true;
  std::vector<PixelRect> grey;  ///< disjoint, within the frame; read when !whole_grey
};

/// A producer of RGB-D frames for a robot at a pose. Implementations reuse the frame's buffers.
class RgbdSource {
 public:
  virtual ~RgbdSource() = default;
  /// Fills frame with what the Kinect of a base at `base` sees.
  virtual void capture(const Pose2& base, RgbdFrame& frame) = 0;
  /// As capture(), except that only `parts` must be filled: depth in the scan band and grey (or
  /// rgb) where parts asks. The rest may keep an older frame's values until complete(); grey is
  /// sized width * height all the same. A source that cannot save anything this way fills the
  /// whole frame (the default).
  virtual void capture_parts(const Pose2& base, RgbdFrame& frame, const FrameParts& parts) {
    (void)parts;
    capture(base, frame);
  }
  /// Fills in what capture_parts() (or finish_parts()) left out of frame, when the source still
  /// holds all of that frame (nothing was drawn since, and it was drawn whole); false when it
  /// does not, and the frame has to be captured again. The default source leaves nothing out.
  virtual bool complete(RgbdFrame& frame) {
    (void)frame;
    return true;
  }

  /// capture_parts() in two halves: begin() starts drawing the frame and returns while it
  /// renders (on llvmpipe's threads), finish_parts() waits for it and reads back `parts`. Nothing
  /// else may be captured in between. By default begin() remembers the pose and the parts and
  /// finish_parts() does all the work.
  virtual void begin(const Pose2& base, const FrameParts& parts) {
    begun_ = base;
    parts_ = parts;
  }
  /// The second half of capture_parts() for the frame begun last.
  virtual void finish_parts(RgbdFrame& frame) { capture_parts(begun_, frame, parts_); }

 private:
  Pose2 begun_;
  FrameParts parts_;
};

}  // namespace sar::sensors
