#include "engine/world/tag_bitmap.h"

#include <string>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/common/image_u8.h>
#include <apriltag/tag36h11.h>
}

#include "engine/core/error.h"

namespace sar::world {
namespace {

/// The family object, created once; apriltag never mutates it after creation.
apriltag_family_t* family() {
  static apriltag_family_t* f = tag36h11_create();
  return f;
}

}  // namespace

int tag36h11_count() { return static_cast<int>(family()->ncodes); }

TagBitmap tag36h11_bitmap(int id) {
  if (id < 0 || id >= tag36h11_count())
    throw InputError("tag id " + std::to_string(id) + " is not a tag36h11 id (0.." +
                     std::to_string(tag36h11_count() - 1) + ")");
  image_u8_t* img = apriltag_to_image(family(), static_cast<uint32_t>(id));
  TagBitmap bmp;
  bmp.size = img->width;
  bmp.cells.resize(static_cast<std::size_t>(img->width) * img->height);
  // Rows are padded to the image's stride: copy them one by one (docs/architecture.md §14).
  for (int y = 0; y < img->height; ++y)
    for (int x = 0; x < img->width; ++x)
      bmp.cells[static_cast<std::size_t>(y) * img->width + x] = img->buf[y * img->stride + x];
  image_u8_destroy(img);
  return bmp;
}

}  // namespace sar::world
