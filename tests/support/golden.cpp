#include "tests/support/golden.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "image/png_io.h"

namespace sar::test {
namespace {

bool update_requested() {
  const char* v = std::getenv("SAR_UPDATE_GOLDEN");
  return v != nullptr && std::string(v) == "1";
}

image::Image to_rgba(const image::Image& img) {
  if (img.channels == 4) return img;
  image::Image out{
      img.width, img.height, 4,
      std::vector<std::uint8_t>(static_cast<std::size_t>(img.width) * img.height * 4, 255)};
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 3; ++c)
        out.pixels[(static_cast<std::size_t>(y) * img.width + x) * 4 + c] =
            img.at(x, y, img.channels == 1 ? 0 : c);
  return out;
}

int pixel_delta(const image::Image& a, const image::Image& b, int x, int y) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int{a.at(x, y, c)} - int{b.at(x, y, c)}));
  return d;
}

}  // namespace

std::string test_output_dir() {
  const std::string dir = SAR_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  return dir;
}

ImageDiff compare_images(const image::Image& a0, const image::Image& b0, int tolerance) {
  ImageDiff d;
  if (a0.width != b0.width || a0.height != b0.height) return d;
  const image::Image a = to_rgba(a0), b = to_rgba(b0);
  d.same_size = true;
  d.max_delta = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const int delta = pixel_delta(a, b, x, y);
      d.max_delta = std::max(d.max_delta, delta);
      if (delta > tolerance) ++d.differing;
    }
  d.fraction = static_cast<double>(d.differing) / (static_cast<double>(a.width) * a.height);
  return d;
}

image::Image diff_image(const image::Image& a0, const image::Image& b0, int tolerance) {
  const image::Image a = to_rgba(a0), b = to_rgba(b0);
  image::Image out{a.width, a.height, 3,
                   std::vector<std::uint8_t>(static_cast<std::size_t>(a.width) * a.height * 3)};
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      std::uint8_t* p = &out.pixels[(static_cast<std::size_t>(y) * a.width + x) * 3];
      if (pixel_delta(a, b, x, y) > tolerance) {
        p[0] = 255, p[1] = 0, p[2] = 0;
      } else {  // faded copy of the expected image, so the red stands out in context
        const auto grey = static_cast<std::uint8_t>(
            96 + (int{b.at(x, y, 0)} + int{b.at(x, y, 1)} + int{b.at(x, y, 2)}) / 12);
        p[0] = p[1] = p[2] = grey;
      }
    }
  return out;
}

::testing::AssertionResult matches_golden(const image::Image& actual, const std::string& name,
                                          GoldenTolerance tol) {
  const std::string golden = std::string(SAR_GOLDEN_DIR) + "/" + name + ".png";
  if (update_requested()) {
    image::write_png(golden, actual);
    return ::testing::AssertionSuccess() << "rewrote " << golden;
  }
  if (!std::filesystem::exists(golden))
    return ::testing::AssertionFailure()
           << golden << " is missing; run the test with SAR_UPDATE_GOLDEN=1 to create it";
  const image::Image expected = image::read_png_rgba(golden);
  const ImageDiff d = compare_images(actual, expected, tol.channel);
  if (d.same_size && d.fraction <= tol.max_fraction)
    return ::testing::AssertionSuccess() << d.differing << " pixels differ";
  const std::string dir = test_output_dir();
  const std::string actual_path = dir + "/" + name + ".actual.png";
  const std::string diff_path = dir + "/" + name + ".diff.png";
  image::write_png(actual_path, actual);
  std::ostringstream msg;
  if (!d.same_size) {
    msg << name << ": size " << actual.width << "x" << actual.height << " != golden "
        << expected.width << "x" << expected.height;
  } else {
    image::write_png(diff_path, diff_image(actual, expected, tol.channel));
    msg << name << ": " << d.differing << " pixels (" << 100.0 * d.fraction
        << " %) differ by more than " << tol.channel << " (max " << d.max_delta << "); allowed "
        << 100.0 * tol.max_fraction << " %; see " << diff_path;
  }
  msg << "; actual image: " << actual_path;
  return ::testing::AssertionFailure() << msg.str();
}

}  // namespace sar::test
