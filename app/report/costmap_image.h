#pragma once
/// The costmap as a picture, like the paper's appendix maps: unknown grey, free white, lethal
/// black, the robot's trail on top, north up.

#include <vector>

#include "engine/core/pose2.h"
#include "engine/mapping/costmap.h"
#include "image/image.h"

namespace sar::report {

/// An RGB image of map, `scale` pixels per cell, with the trail (a polyline through the poses,
/// start marked green, end red) drawn over it.
image::Image costmap_image(const mapping::Costmap& map, const std::vector<Pose2>& trail,
                           int scale = 2);

}  // namespace sar::report
