#pragma once
/// PNG reading and writing (libpng). Every write goes to a temp name and is renamed into place.

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.h"

namespace sar::image {

/// Writes an 8-bit PNG (1, 3 or 4 channels) atomically; throws sar::Error on failure.
void write_png(const std::string& path, const Image& image);
/// Writes a 16-bit greyscale PNG (e.g. depth in millimetres) atomically.
void write_png16(const std::string& path, int width, int height,
                 const std::vector<std::uint16_t>& pixels);
/// Reads a PNG as 8-bit RGBA (palette, grey and 16-bit are converted); throws sar::Error.
Image read_png_rgba(const std::string& path);
/// Reads a 16-bit (or 8-bit) greyscale PNG as 16-bit values; throws sar::Error.
std::vector<std::uint16_t> read_png16(const std::string& path, int& width, int& height);

}  // namespace sar::image
