#include "render/kinect_renderer.h"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace sar::render {

KinectRenderer::KinectRenderer(const SceneRenderer& scene, const sensors::CameraModel& camera)
    : scene_(scene), camera_(camera), target_(camera.intrinsics.width, camera.intrinsics.height) {}

void KinectRenderer::draw(const Pose2& base) {
  ++serial_;
  rows_only_ = false;
  target_.begin(kBackground[0], kBackground[1], kBackground[2]);
  // The robot does not see itself: its own body is left out of the Kinect's view. From inside
  // the room no back face is ever visible, so they are culled.
  scene_.draw(kinect_camera(camera_, base), std::nullopt, true, shaded_);
}

void KinectRenderer::read_color(sensors::RgbdFrame& frame) {
  frame.width = target_.width();
  frame.height = target_.height();
  frame.serial = serial_;
  target_.read_rgba_bottom_up(rgba_);
}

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
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* src = rgba_.data() + (h - 1 - y) * w * 4;
    std::uint8_t* dst = frame.grey.data() + y * w;
    for (std::size_t x = 0; x < w; ++x)
      dst[x] = sensors::grey_of(src[4 * x], src[4 * x + 1], src[4 * x + 2]);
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
  draw(base);
  finish(frame);
}

void KinectRenderer::finish(sensors::RgbdFrame& frame) {
  read_color(frame);
  to_rgb(frame);
  to_grey(frame);
  target_.read_depth(frame.depth);
  to_kinect_depth(frame, 0, frame.height);
  rows_only_ = false;
}

void KinectRenderer::capture_depth_rows(const Pose2& base, sensors::RgbdFrame& frame, int first_row,
                                        int rows) {
  draw(base);
  finish_depth_rows(frame, first_row, rows);
}

void KinectRenderer::begin(const Pose2& base) {
  draw(base);
  glFlush();  // hands the frame to llvmpipe's rasteriser threads now, not at the read-back
}

void KinectRenderer::finish_depth_rows(sensors::RgbdFrame& frame, int first_row, int rows) {
  read_color(frame);
  to_grey(frame);
  first_row = std::clamp(first_row, 0, frame.height);
  rows = std::clamp(rows, 0, frame.height - first_row);
  target_.read_depth_rows(frame.depth, first_row, rows);
  to_kinect_depth(frame, first_row, rows);
  rows_only_ = true;
}

bool KinectRenderer::complete(sensors::RgbdFrame& frame) {
  if (!rows_only_ || frame.serial != serial_) return false;
  to_rgb(frame);
  target_.read_depth(frame.depth);
  to_kinect_depth(frame, 0, frame.height);
  rows_only_ = false;
  return true;
}

}  // namespace sar::render
