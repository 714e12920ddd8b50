#pragma once
/// Depth visualisation: metres to a perceptual colour map, and to 16-bit millimetres.

#include <cstdint>
#include <vector>

#include "image/image.h"

namespace sar::render {

/// Google's Turbo colour map at t in [0, 1] (clamped), as 8-bit RGB.
void turbo(double t, std::uint8_t rgb[3]);
/// Colour-maps depth from near (dark blue) to far (dark red); NaN (invalid) is drawn black.
image::Image colorize_depth(const std::vector<float>& depth, int width, int height, double near,
                            double far);
/// The same into `out`, reusing its pixels (the GUI's Kinect panel, every frame).
void colorize_depth(const std::vector<float>& depth, int width, int height, double near, double far,
                    image::Image& out);
/// Depth in metres to 16-bit millimetres, 0 for invalid (NaN) — the Kinect's raw PNG form.
std::vector<std::uint16_t> depth_to_millimetres(const std::vector<float>& depth);

}  // namespace sar::render
