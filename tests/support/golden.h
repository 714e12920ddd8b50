#pragma once
/// Screenshot-diff support: tolerance compare against tests/golden/*.png, diff images on failure.

#include <string>

#include <gtest/gtest.h>

#include "image/image.h"

namespace sar::test {

/// How two images differ.
struct ImageDiff {
  bool same_size = false;
  long differing = 0;     ///< pixels where some channel differs by more than the tolerance
  double fraction = 1.0;  ///< differing / pixel count
  int max_delta = 255;    ///< largest channel difference anywhere
};

/// Compares RGB(A) images channel by channel (alpha ignored); a pixel differs when any channel
/// differs by more than `tolerance`.
ImageDiff compare_images(const image::Image& a, const image::Image& b, int tolerance);

/// A red-on-grey image marking the differing pixels of a against b.
image::Image diff_image(const image::Image& a, const image::Image& b, int tolerance);

/// Golden thresholds (docs/architecture.md §13): fail when more than 0.5 % of pixels differ by
/// more than 16.
struct GoldenTolerance {
  int channel = 16;
  double max_fraction = 0.005;
};

/// Checks `actual` against tests/golden/<name>.png. On failure writes <name>.actual.png and
/// <name>.diff.png under the build's test-output/ directory. With SAR_UPDATE_GOLDEN=1 it rewrites
/// the golden instead and passes.
::testing::AssertionResult matches_golden(const image::Image& actual, const std::string& name,
                                          GoldenTolerance tolerance = {});

/// Where failing tests leave their images (created on demand).
std::string test_output_dir();

}  // namespace sar::test
