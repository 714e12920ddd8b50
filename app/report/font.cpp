#include "app/report/font.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <vector>

#include "engine/core/error.h"

// stb_truetype is compiled here, with internal linkage (STBTT_STATIC) so that it cannot clash with
// another copy (Dear ImGui carries one). Its code is not held to our warning flags.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wcast-align"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wnull-dereference"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#define STBTT_STATIC
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb/stb_truetype.h>
#pragma GCC diagnostic pop

namespace sar::report {
namespace {

/// Decodes UTF-8; a malformed byte becomes U+FFFD.
std::vector<int> decode_utf8(std::string_view s) {
  std::vector<int> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || i + len > s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    int cp = len == 1 ? c : c & (0x7F >> len);
    bool ok = true;
    for (int k = 1; k < len; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      ok = ok && (cc >> 6) == 0x2;
      cp = (cp << 6) | (cc & 0x3F);
    }
    out.push_back(ok ? cp : 0xFFFD);
    i += ok ? len : 1;
  }
  return out;
}

}  // namespace

struct Font::Impl {
  std::vector<unsigned char> data;
  stbtt_fontinfo info{};

  float scale(double px) const {
    return stbtt_ScaleForMappingEmToPixels(&info, static_cast<float>(px));
  }
};

Font::Font(const std::string& path) : impl_(std::make_unique<Impl>()) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in)
    throw RuntimeFailure("cannot open the font " + path +
                         " (install Debian's fonts-dejavu-core package)");
  const std::streamsize size = in.tellg();
  impl_->data.resize(size > 0 ? static_cast<std::size_t>(size) : 0);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(impl_->data.data()), size);
  if (!in) throw RuntimeFailure("cannot read the font " + path);
  const int offset = stbtt_GetFontOffsetForIndex(impl_->data.data(), 0);
  if (impl_->data.empty() || offset < 0 ||
      stbtt_InitFont(&impl_->info, impl_->data.data(), offset) == 0)
    throw RuntimeFailure("cannot read the font " + path + ": not a TrueType font");
}

Font::~Font() = default;

double Font::text_width(std::string_view utf8, double px) const {
  const std::vector<int> cps = decode_utf8(utf8);
  int units = 0;
  for (std::size_t i = 0; i < cps.size(); ++i) {
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(&impl_->info, cps[i], &advance, &bearing);
    units += advance;
    if (i + 1 < cps.size())
      units += stbtt_GetCodepointKernAdvance(&impl_->info, cps[i], cps[i + 1]);
  }
  return units * static_cast<double>(impl_->scale(px));
}

double Font::cap_height(double px) const {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  stbtt_GetCodepointBox(&impl_->info, 'H', &x0, &y0, &x1, &y1);
  return y1 * static_cast<double>(impl_->scale(px));
}

double Font::descent(double px) const {
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&impl_->info, &ascent, &descent, &gap);
  return -descent * static_cast<double>(impl_->scale(px));
}

void Font::draw(Canvas& canvas, std::string_view utf8, Point origin, double px, Rgb color,
                bool vertical) const {
  const int s = canvas.supersample();
  const float scale = impl_->scale(px * s);
  // The baseline sits on an output-pixel edge, which keeps the text as crisp as it can be.
  const int baseline = static_cast<int>(std::lround(vertical ? origin.x : origin.y)) * s;
  const double start = (vertical ? origin.y : origin.x) * s;
  double pen = 0;  // along the text, in samples
  const std::vector<int> cps = decode_utf8(utf8);
  std::vector<unsigned char> bitmap;
  for (std::size_t i = 0; i < cps.size(); ++i) {
    const double along = vertical ? start - pen : start + pen;
    const double whole = vertical ? std::floor(-along) : std::floor(along);
    const auto shift = static_cast<float>((vertical ? -along : along) - whole);
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointBitmapBoxSubpixel(&impl_->info, cps[i], scale, scale, shift, 0, &x0, &y0, &x1,
                                        &y1);
    const int w = x1 - x0, h = y1 - y0;
    if (w > 0 && h > 0) {
      bitmap.assign(static_cast<std::size_t>(w) * h, 0);
      stbtt_MakeCodepointBitmapSubpixel(&impl_->info, bitmap.data(), w, h, w, scale, scale, shift,
                                        0, cps[i]);
      for (int gy = 0; gy < h; ++gy) {
        for (int gx = 0; gx < w; ++gx) {
          const unsigned char cover = bitmap[static_cast<std::size_t>(gy) * w + gx];
          if (cover == 0) continue;
          // u runs along the text, v down the glyph; vertical text maps u to -y and v to +x.
          const int u = static_cast<int>(whole) + x0 + gx;
          const int v = baseline + y0 + gy;
          if (vertical)
            canvas.blend_sample(v, -u - 1, color, cover / 255.0);
          else
            canvas.blend_sample(u, v, color, cover / 255.0);
        }
      }
    }
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(&impl_->info, cps[i], &advance, &bearing);
    pen += advance * static_cast<double>(scale);
    if (i + 1 < cps.size())
      pen += stbtt_GetCodepointKernAdvance(&impl_->info, cps[i], cps[i + 1]) *
             static_cast<double>(scale);
  }
}

}  // namespace sar::report
