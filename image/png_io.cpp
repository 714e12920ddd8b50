#include "image/png_io.h"

#include <csetjmp>
#include <cstdio>
#include <memory>

#include <png.h>

#include "engine/core/atomic_file.h"
#include "engine/core/error.h"

namespace sar::image {
namespace {

/// Writes rows of `bytes_per_row` bytes with the given libpng colour type and bit depth.
void write_rows(const std::string& path, int width, int height, int color_type, int bit_depth,
                const std::uint8_t* data, std::size_t bytes_per_row) {
  if (width < 1 || height < 1) throw LogicError("cannot write " + path + ": empty image");
  AtomicFile file(path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw RuntimeFailure("cannot write " + path + ": out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw RuntimeFailure("cannot write " + path + ": libpng failed");
  }
  png_init_io(png, file.stream());
  png_set_compression_level(png, 6);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height),
               bit_depth, color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bit_depth == 16) png_set_swap(png);  // our 16-bit samples are little-endian in memory
  for (int y = 0; y < height; ++y)
    png_write_row(png, const_cast<png_bytep>(data + bytes_per_row * static_cast<std::size_t>(y)));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  file.commit();
}

struct ReadResult {
  int width = 0, height = 0;
  std::vector<std::uint8_t> bytes;
};

/// Reads a PNG through libpng's simplified API in the given format.
ReadResult read_simple(const std::string& path, png_uint_32 format, int bytes_per_pixel) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str()))
    throw InputError("cannot read " + path + ": " + img.message);
  img.format = format;
  ReadResult r;
  r.width = static_cast<int>(img.width);
  r.height = static_cast<int>(img.height);
  r.bytes.resize(static_cast<std::size_t>(r.width) * r.height * bytes_per_pixel);
  if (!png_image_finish_read(&img, nullptr, r.bytes.data(), 0, nullptr)) {
    png_image_free(&img);
    throw InputError("cannot read " + path + ": " + img.message);
  }
  return r;
}

}  // namespace

void write_png(const std::string& path, const Image& image) {
  int type = 0;
  switch (image.channels) {
    case 1:
      type = PNG_COLOR_TYPE_GRAY;
      break;
    case 3:
      type = PNG_COLOR_TYPE_RGB;
      break;
    case 4:
      type = PNG_COLOR_TYPE_RGBA;
      break;
    default:
      throw LogicError("cannot write " + path + ": unsupported channel count");
  }
  if (image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * image.channels)
    throw LogicError("cannot write " + path + ": pixel buffer does not match the image size");
  write_rows(path, image.width, image.height, type, 8, image.pixels.data(),
             static_cast<std::size_t>(image.width) * image.channels);
}

void write_png16(const std::string& path, int width, int height,
                 const std::vector<std::uint16_t>& pixels) {
  if (pixels.size() != static_cast<std::size_t>(width) * height)
    throw LogicError("cannot write " + path + ": pixel buffer does not match the image size");
  write_rows(path, width, height, PNG_COLOR_TYPE_GRAY, 16,
             reinterpret_cast<const std::uint8_t*>(pixels.data()),
             static_cast<std::size_t>(width) * 2);
}

Image read_png_rgba(const std::string& path) {
  ReadResult r = read_simple(path, PNG_FORMAT_RGBA, 4);
  return Image{r.width, r.height, 4, std::move(r.bytes)};
}

std::vector<std::uint16_t> read_png16(const std::string& path, int& width, int& height) {
  // PNG_FORMAT_LINEAR_Y would apply a gamma conversion; read the raw samples with libpng instead.
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw InputError("cannot read " + path);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> guard(f, std::fclose);
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw RuntimeFailure("cannot read " + path + ": out of memory");
  }
  std::vector<std::uint16_t> out;
  std::vector<std::uint8_t> row;  // declared before setjmp: a longjmp must skip no destructor
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError("cannot read " + path + ": not a valid PNG");
  }
  png_init_io(png, f);
  png_read_info(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (png_get_color_type(png, info) != PNG_COLOR_TYPE_GRAY || (depth != 16 && depth != 8)) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError("cannot read " + path + ": expected an 8- or 16-bit greyscale PNG");
  }
  width = static_cast<int>(png_get_image_width(png, info));
  height = static_cast<int>(png_get_image_height(png, info));
  if (depth == 16) png_set_swap(png);
  out.resize(static_cast<std::size_t>(width) * height);
  row.resize(static_cast<std::size_t>(width) * 2);
  for (int y = 0; y < height; ++y) {
    png_read_row(png, row.data(), nullptr);
    for (int x = 0; x < width; ++x)
      out[static_cast<std::size_t>(y) * width + x] =
          depth == 16 ? static_cast<std::uint16_t>(row[2 * x] | (row[2 * x + 1] << 8)) : row[x];
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return out;
}

}  // namespace sar::image
