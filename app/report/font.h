#pragma once
/// Font: a TrueType font (stb_truetype) that measures and draws UTF-8 text onto a Canvas.

#include <memory>
#include <string>
#include <string_view>

#include "app/report/canvas.h"

namespace sar::report {

/// DejaVu Sans, from Debian's fonts-dejavu-core package.
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Sizes are em sizes in output pixels (matplotlib's 10 pt at 100 dpi is about 14 px).
class Font {
 public:
  /// Loads the font file; throws RuntimeFailure naming the path (and the package to install).
  explicit Font(const std::string& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// The advance width of text at size px, kerning included.
  double text_width(std::string_view utf8, double px) const;
  /// The height of a capital letter above the baseline at size px.
  double cap_height(double px) const;
  /// How far the font reaches below the baseline at size px (positive).
  double descent(double px) const;

  /// Draws text with its baseline starting at origin. Vertical text is turned 90° counter-
  /// clockwise (read bottom to top, as a y axis label), starting at origin and going up.
  void draw(Canvas& canvas, std::string_view utf8, Point origin, double px, Rgb color,
            bool vertical = false) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sar::report
