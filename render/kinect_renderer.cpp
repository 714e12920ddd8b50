#include "render/kinect_renderer.h"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace sar::render {

KinectRenderer::KinectRenderer(const SceneRenderer& scene, const sensors::CameraModel& camera)
    : scene_(scene), camera_(camera), target_(camera.intrinsics.width, camera.intrinsics.height) {}

void KinectRenderer::draw(const Pose2& base, const sensors::FrameParts* parts) {
  ++serial_;
  read_in_part_ = false;
  drawn_whole_ = parts == nullptr || parts->whole_grey;
  parts_.first_row = parts != nullptr ? parts->first_row : 0;
  parts_.rows = parts != nullptr ? parts->rows : target_.height();
  parts_.whole_grey = drawn_whole_;
  parts_.grey.clear();
  // The robot does not see itself: its own body is left out of the Kinect's view. From inside
  // the room no back face is ever visible, so they are culled.
  const ViewCamera view = kinect_camera(camera_, base);
  if (drawn_whole_) {
    target_.begin(kBackground[0], kBackground[1], kBackground[2]);
    scene_.draw(view, std::nullopt, true, shaded_);
    return;
  }
  // In parts: the scan band across the frame, then each grey rect less the rows of the band.
  // Each box is cleared and drawn under its scissor, so a pixel inside one is what a whole
  // frame's draw makes of it (boxes that overlapped would only be drawn twice).
  const int w = target_.width(), h = target_.height();
  for (const sensors::PixelRect& g : parts->grey) {
    const sensors::PixelRect r{std::max(g.x0, 0), std::max(g.y0, 0), std::min(g.x1, w),
                               std::min(g.y1, h)};
    if (r.width() > 0 && r.height() > 0) parts_.grey.push_back(r);
  }
  const int band0 = std::clamp(parts_.first_row, 0, h);
  const int band1 = std::clamp(parts_.first_row + parts_.rows, band0, h);
  scissors_.clear();
  if (band1 > band0) scissors_.push_back({0, band0, w, band1});
  for (const sensors::PixelRect& g : parts_.grey) {
    const sensors::PixelRect above{g.x0, g.y0, g.x1, std::min(g.y1, band0)};
    const sensors::PixelRect below{g.x0, std::max(g.y0, band1), g.x1, g.y1};
    for (const sensors::PixelRect& r : {above, below})
      if (r.width() > 0 && r.height() > 0) scissors_.push_back(r);
  }
  target_.bind();
  glEnable(GL_SCISSOR_TEST);
  for (const sensors::PixelRect& r : scissors_) {
    glScissor(r.x0, h - r.y1, r.width(), r.height());  // GL counts rows from the bottom
    target_.clear(kBackground[0], kBackground[1], kBackground[2]);
    scene_.draw(view, std::nullopt, true, shaded_);
  }
  glDisable(GL_SCISSOR_TEST);
}

void KinectRenderer::size(sensors::RgbdFrame& frame) const {
  frame.width = target_.width();
  frame.height = target_.height();
  frame.serial = serial_;
}

namespace {

/// grey_of() over a row of n RGBA pixels: the same integers, written so that the compiler
/// vectorises it (one 32-bit load per pixel).
void grey_row(const std::uint8_t* rgba, std::uint8_t* grey, std::size_t n) {
  static_assert(std::endian::native == std::endian::little, "RGBA bytes read as one word");
  for (std::size_t x = 0; x < n; ++x) {
    std::uint32_t p;
    std::memcpy(&p, rgba + 4 * x, sizeof p);
    grey[x] = sensors::grey_of(static_cast<std::uint8_t>(p), static_cast<std::uint8_t>(p >> 8),
                               static_cast<std::uint8_t>(p >> 16));
  }
}

}  // namespace

void KinectRenderer::to_rgb(sensors::RgbdFrame& frame) const {
  const std::size_t w = static_cast<std::size_t>(frame.width),
                    h = static_cast<std::size_t>(frame.height);
  frame.rgb.resize(w * h * 3);
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* src = rgba_.data() + (h - 1 - y) * w * 4;  // GL rows run bottom-up
    std::uint8_t* dst = frame.rgb.data() + y * w * 3;
    for (std::size_t x = 0; x < w; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
}

void KinectRenderer::to_grey(sensors::RgbdFrame& frame) const {
  const std::size_t w = static_cast<std::size_t>(frame.width),
                    h = static_cast<std::size_t>(frame.height);
  frame.grey.resize(w * h);
  for (std::size_t y = 0; y < h; ++y)
    grey_row(rgba_.data() + (h - 1 - y) * w * 4, frame.grey.data() + y * w, w);
}

void KinectRenderer::read_grey_rects(sensors::RgbdFrame& frame,
                                     const std::vector<sensors::PixelRect>& rects) {
  const std::size_t w = static_cast<std::size_t>(frame.width);
  frame.grey.resize(w * static_cast<std::size_t>(frame.height));
  for (const sensors::PixelRect& r : rects) {
    target_.read_rgba_rect_bottom_up(r, rect_rgba_);
    const std::size_t rw = static_cast<std::size_t>(r.width());
    for (int y = r.y0; y < r.y1; ++y)  // image row y is the rect's read-back row y1 - 1 - y
      grey_row(rect_rgba_.data() + static_cast<std::size_t>(r.y1 - 1 - y) * rw * 4,
               frame.grey.data() + static_cast<std::size_t>(y) * w + static_cast<std::size_t>(r.x0),
               rw);
  }
}

void KinectRenderer::to_kinect_depth(sensors::RgbdFrame& frame, int first_row, int rows) const {
  const float lo = static_cast<float>(camera_.depth_min),
              hi = static_cast<float>(camera_.depth_max);
  constexpr float kNear = -std::numeric_limits<float>::infinity();
  constexpr float kInvalid = std::numeric_limits<float>::quiet_NaN();
  // The background reads 0 (no surface): invalid. A surface nearer than depth_min is -inf (too
  // near to measure, but it blocks the view), one beyond depth_max is invalid (NaN).
  float* d = frame.depth.data() + static_cast<std::size_t>(first_row) * frame.width;
  float* const end = d + static_cast<std::size_t>(rows) * frame.width;
  for (; d != end; ++d) {
    const float v = *d;
    *d = v > 0.0f && v < lo ? kNear : (v >= lo && v <= hi ? v : kInvalid);
  }
}

void KinectRenderer::capture(const Pose2& base, sensors::RgbdFrame& frame) {
  draw(base, nullptr);
  finish(frame);
}

void KinectRenderer::finish(sensors::RgbdFrame& frame) {
  size(frame);
  target_.read_rgba_bottom_up(rgba_);
  to_rgb(frame);
  to_grey(frame);
  target_.read_depth(frame.depth);
  to_kinect_depth(frame, 0, frame.height);
  read_in_part_ = false;
}

void KinectRenderer::capture_parts(const Pose2& base, sensors::RgbdFrame& frame,
                                   const sensors::FrameParts& parts) {
  draw(base, &parts);
  finish_parts(frame);
}

void KinectRenderer::begin(const Pose2& base, const sensors::FrameParts& parts) {
  draw(base, &parts);
  glFlush();  // hands the frame to llvmpipe's rasteriser threads now, not at the read-back
}

void KinectRenderer::begin(const Pose2& base) {
  draw(base, nullptr);
  glFlush();
}

void KinectRenderer::finish_parts(sensors::RgbdFrame& frame) {
  size(frame);
  if (drawn_whole_) {
    target_.read_rgba_bottom_up(rgba_);
    to_grey(frame);
  } else {
    read_grey_rects(frame, parts_.grey);
  }
  const int first_row = std::clamp(parts_.first_row, 0, frame.height);
  const int rows = std::clamp(parts_.rows, 0, frame.height - first_row);
  target_.read_depth_rows(frame.depth, first_row, rows);
  to_kinect_depth(frame, first_row, rows);
  read_in_part_ = true;
}

bool KinectRenderer::complete(sensors::RgbdFrame& frame) {
  if (!read_in_part_ || !drawn_whole_ || frame.serial != serial_) return false;
  to_rgb(frame);
  target_.read_depth(frame.depth);
  to_kinect_depth(frame, 0, frame.height);
  read_in_part_ = false;
  return true;
}

}  // namespace sar::render
