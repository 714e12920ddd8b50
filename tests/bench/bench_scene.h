#pragma once
/// Shared set-up of the benchmarks: the paper room rendered headless (tests/support's GlScene)
/// and a few fixed viewpoints with tags, walls near and far.

#include <vector>

#include "engine/core/pose2.h"
#include "tests/support/gl_scene.h"

namespace sar::bench {

/// Viewpoints of the rendered-detection tests: two tags each, and one empty corner.
inline std::vector<Pose2> sample_poses() {
  return {{-2.0, 3.3, 1.5707963267948966},  {3.0, 2.0, 0.0},
          {3.0, 0.0, 3.141592653589793},    {-2.2, 2.0, 3.141592653589793},
          {2.0, -2.5, -1.5707963267948966}, {4.0, 4.0, 0.7853981633974483}};
}

}  // namespace sar::bench
