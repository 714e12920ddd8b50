#pragma once
/// Where in a Kinect frame a world tag can be: the tag detector searches only these
/// regions instead of the whole frame. A tag is a candidate when it faces the camera, lies within
/// range and is not hidden wholly behind one obstacle at least as tall as the camera and the tag
/// (the rays to both ends of the tag meet it first). Its region is the box of its projected
/// corners, padded (motion blur, the detector's thresholding tiles), aligned to the detector's
/// decimation grid so that apriltag sees the same pixels it would in the full frame, and clipped
/// to the image. Overlapping regions are merged. A tag that straddles the camera plane is boxed
/// by its part in front of the camera. The set is a superset of what the detector could find: a
/// tag hidden in part, or by several obstacles together, keeps its region (searched, it holds
/// nothing).

#include <vector>

#include "engine/core/pose2.h"
#include "engine/sensors/camera_model.h"
#include "engine/sensors/rgbd_source.h"
#include "engine/world/world.h"

namespace sar::sensors {

/// How generous the regions are.
struct TagRegionParams {
  double max_distance = 5.0;   ///< m, the detector's range; tags farther are not candidates
  double range_margin = 0.6;   ///< m added to it (the pose estimate's error, the tag's size)
  int min_pad = 24;            ///< px around the projected box at least (blur reaches ~19 px)
  double pad_fraction = 0.25;  ///< and this fraction of the box's larger side
  int align = 8;               ///< px grid the regions snap to (4 x the detector's decimation)
  /// Above this fraction of the frame the regions save nothing: search the whole frame.
  double full_frame_fraction = 0.6;
};

/// The regions of a frame from `camera` on a base at `base`.
struct TagRegions {
  bool full_frame = false;  ///< search the whole frame (regions is then empty): they cover most
                            ///< of it
  std::vector<PixelRect> regions;  ///< disjoint; empty and !full_frame: nothing to search
};

/// The regions to search; `out` is reused.
void tag_regions(const CameraModel& camera, const Pose2& base, const world::World& world,
                 const TagRegionParams& params, TagRegions& out);

}  // namespace sar::sensors
