#include "image/png_io.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace sar::image {
namespace {

std::string temp_path(const std::string& name) {
  const std::string dir = std::string(SAR_TEST_OUTPUT_DIR) + "/png_io";
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

TEST(PngIo, RgbRoundTripsExactly) {
  Image img{5, 3, 3, {}};
  for (int i = 0; i < 5 * 3 * 3; ++i) img.pixels.push_back(static_cast<std::uint8_t>(i * 17));
  const std::string path = temp_path("rgb.png");
  write_png(path, img);
  const Image back = read_png_rgba(path);
  ASSERT_EQ(back.width, 5);
  ASSERT_EQ(back.height, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(back.at(x, y, c), img.at(x, y, c));
      EXPECT_EQ(back.at(x, y, 3), 255);
    }
}

TEST(PngIo, SixteenBitGreyRoundTripsExactly) {
  const std::vector<std::uint16_t> px = {0, 1, 450, 5000, 65535, 258};
  const std::string path = temp_path("grey16.png");
  write_png16(path, 3, 2, px);
  int w = 0, h = 0;
  EXPECT_EQ(read_png16(path, w, h), px);
  EXPECT_EQ(w, 3);
  EXPECT_EQ(h, 2);
}

TEST(PngIo, WriteLeavesNoTemporaryFileBehind) {
  // A directory of its own: CTest runs the other PngIo tests at the same time, and their
  // writes in progress have temporary files of their own.
  const std::string dir = std::string(SAR_TEST_OUTPUT_DIR) + "/png_io_clean";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/clean.png";
  write_png(path, Image{2, 2, 1, {0, 64, 128, 255}});
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(PngIo, ReadingGarbageIsAnErrorNotACrash) {
  const std::string path = temp_path("garbage.png");
  std::ofstream(path) << "this is not a png";
  EXPECT_THROW(read_png_rgba(path), Error);
  int w = 0, h = 0;
  EXPECT_THROW(read_png16(path, w, h), Error);
  EXPECT_THROW(read_png_rgba(temp_path("missing.png")), Error);
}

TEST(PngIo, MismatchedBufferIsRejected) {
  EXPECT_THROW(write_png(temp_path("bad.png"), Image{4, 4, 3, std::vector<std::uint8_t>(10)}),
               LogicError);
}

}  // namespace
}  // namespace sar::image
