#pragma once
/// Canvas: a supersampled RGB raster for the report figures, resolved to an antialiased Image.

#include <cstdint>
#include <span>
#include <vector>

#include "app/report/rgb.h"
#include "image/image.h"

namespace sar::report {

/// A point in output pixels (x right, y down; pixel (i, j) covers [i, i+1) x [j, j+1)).
struct Point {
  double x = 0, y = 0;
};

/// Everything is drawn at `supersample` x `supersample` samples per output pixel with binary
/// coverage; resolve() box-filters the samples, which antialiases every edge the same way.
/// Drawing is clipped to a rectangle (the whole canvas unless set_clip() says otherwise).
class Canvas {
 public:
  /// A width x height canvas (output pixels) filled with background.
  Canvas(int width, int height, int supersample, Rgb background);

  int width() const { return width_; }              ///< output width in pixels
  int height() const { return height_; }            ///< output height in pixels
  int supersample() const { return supersample_; }  ///< samples per output pixel, per axis

  /// Restricts drawing to [x0, x1) x [y0, y1) in output pixels.
  void set_clip(double x0, double y0, double x1, double y1);
  /// Lets drawing reach the whole canvas again.
  void reset_clip();

  /// Fills a polygon (nonzero winding; each covered sample is blended exactly once).
  void fill_polygon(std::span<const Point> polygon, Rgb color, double alpha = 1.0);
  /// Fills the rectangle [x0, x1) x [y0, y1).
  void fill_rect(double x0, double y0, double x1, double y1, Rgb color, double alpha = 1.0);
  /// Strokes an opaque polyline of the given width with round joins and caps (one point: a dot).
  void stroke_polyline(std::span<const Point> points, double width, Rgb color);
  /// Blends one sample (sample coordinates, i.e. output pixels x supersample); clipped.
  void blend_sample(int sx, int sy, Rgb color, double alpha);

  /// The output image (3 channels): each pixel the mean of its samples.
  image::Image resolve() const;

 private:
  void fill_disc(Point centre, double radius, Rgb color);

  int width_, height_, supersample_;
  int clip_x0_ = 0, clip_y0_ = 0, clip_x1_ = 0, clip_y1_ = 0;  // in samples, half-open
  std::vector<std::uint8_t> samples_;                          // RGB, row-major
};

}  // namespace sar::report
