#include "app/report/canvas.h"

#include <gtest/gtest.h>

namespace sar::report {
namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kBlack{0, 0, 0};

TEST(Canvas, APixelAlignedRectangleIsExact) {
  Canvas canvas(10, 10, 3, kWhite);
  canvas.fill_rect(2, 3, 5, 4, kBlack);
  const image::Image image = canvas.resolve();
  EXPECT_EQ(image.at(2, 3, 0), 0);
  EXPECT_EQ(image.at(4, 3, 1), 0);
  EXPECT_EQ(image.at(5, 3, 2), 255);
  EXPECT_EQ(image.at(2, 4, 0), 255);
  EXPECT_EQ(image.at(1, 3, 0), 255);
}

TEST(Canvas, EdgesThroughAPixelAreAntialiased) {
  Canvas canvas(4, 4, 3, kWhite);
  canvas.fill_rect(0, 0, 1 + 1.0 / 3, 4, kBlack);  // a third of column 1
  const image::Image image = canvas.resolve();
  EXPECT_EQ(image.at(0, 0, 0), 0);
  EXPECT_EQ(image.at(1, 0, 0), 170);
  EXPECT_EQ(image.at(2, 0, 0), 255);
}

TEST(Canvas, OverlappingPiecesOfOnePolygonBlendOnce) {
  Canvas canvas(4, 4, 2, kWhite);
  // A bow tie drawn twice over the same square: nonzero winding fills each sample once.
  const Point twice[] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}, {4, 0}, {4, 4}, {0, 4}};
  canvas.fill_polygon(twice, kBlack, 0.5);
  EXPECT_EQ(canvas.resolve().at(2, 2, 0), 128);
}

TEST(Canvas, DrawingStaysInsideTheClip) {
  Canvas canvas(10, 10, 2, kWhite);
  canvas.set_clip(2, 2, 8, 8);
  canvas.fill_rect(0, 0, 10, 10, kBlack);
  const image::Image image = canvas.resolve();
  EXPECT_EQ(image.at(1, 5, 0), 255);
  EXPECT_EQ(image.at(2, 5, 0), 0);
  EXPECT_EQ(image.at(8, 5, 0), 255);
}

}  // namespace
}  // namespace sar::report
