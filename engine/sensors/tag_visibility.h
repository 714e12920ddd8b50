#pragma once
/// Tag visibility: the geometric truth of which tags the Kinect of a base at a pose can decode.
///
/// Each criterion below is graded pass / near / fail. A tag is Visible when every criterion
/// passes, Hidden when one fails, Borderline otherwise: the rendered detector must find every
/// Visible tag, must find no Hidden one, and may go either way on a Borderline one.
///
/// criterion  | Visible (pass)                                  | Hidden (fail)
/// -----------|-------------------------------------------------|------------------------------
/// in front   | centre in front of the camera                   | centre behind it
/// frame      | 4 printed corners border_margin_px inside image | centre outside the image
/// facing     | angle(normal, tag->camera) <= max_facing_angle  | >= 90 deg (back-facing)
///            |   - facing_band                                 |
/// range      | distance <= max_distance (1 - distance_band)    | > max_distance (1 + band)
/// size       | shortest projected black side                   | < min_decodable_side_px
///            |   >= min_side_px (1 + size_band)                |
/// occlusion  | 2D rays camera -> 5 points across the tag reach | the ray to the centre is
///            |                                                 |   blocked
///
/// Where the thresholds come from (synthetic renders, nearest-neighbour texels like the
/// renderer's, apriltag 3.3, refine_edges on, 25-40 renders per cell with sub-pixel jitter):
/// - size, decimate 2: every tag with a shortest side >= 20 px was decoded (0-70 deg); 17-19 px
///   >= 95 %; 9-16 px intermittently; <= 8 px never. Hence 17 px (x 1.15 = 19.6 to be Visible).
///   Decimate 1 decodes >= 90 % from 12 px, decimate 3 reliably from ~26 px, 4 from ~33 px:
///   min_side_px_for() gives max(14, 8.5 decimate). Below 6 px nothing was ever decoded at any
///   decimation (the 8 data cells need ~1 px each).
/// - facing: apriltag decodes large tags up to ~86 deg of obliquity, so a steep view by itself
///   never hides a tag (the size criterion, measured on the foreshortened quad, does); 75 deg is
///   the limit the geometric sensor reports, and 70-90 deg is Borderline.
/// - range: the detector decodes 0.4 m tags far beyond 5 m; the range is a sensor limit that
///   TagDetector applies to its pose estimate (within 4 % here), so Hidden-by-range holds only
///   for a detector whose max_distance equals max_distance (both default to kTagMaxDistance).
/// - occlusion: obstacles are taken as taller than the line of sight (true in the paper room:
///   walls and box 1 m, camera 0.297 m, tags 0.1-0.6 m); a blocked ray counts when it hits more
///   than occlusion_tolerance short of the point (tags sit 1 mm proud of their face).
/// - frame: apriltag needs the black square's outer edge with some white beyond it, so a
///   printed corner out of frame (white ring cut) or behind the camera is Borderline.

#include <numbers>
#include <vector>

#include "engine/config/config.h"
#include "engine/core/pose2.h"
#include "engine/sensors/camera_model.h"
#include "engine/sensors/tag_detector.h"
#include "engine/world/world.h"

namespace sar::sensors {

/// Thresholds of the classification; see the table above.
struct TagVisibilityParams {
  double max_distance = kTagMaxDistance;                    ///< m, camera to tag centre
  double max_facing_angle = 75.0 * std::numbers::pi / 180;  ///< rad, normal vs tag->camera
  double min_side_px = 17.0;      ///< reliable detector minimum of the black square's side
  double border_margin_px = 2.0;  ///< printed corners must be this far inside the image
  double distance_band = 0.15;    ///< relative band around max_distance that is Borderline
  double size_band = 0.15;        ///< relative band above min_side_px that is Borderline
  double facing_band = 5.0 * std::numbers::pi / 180;  ///< rad below max_facing_angle: Borderline
  double min_decodable_side_px = 6.0;                 ///< shorter is never decoded: Hidden
  double occlusion_tolerance = 0.02;  ///< m a ray may stop short of a tag point and still reach it
};

/// How sure the geometry is that the detector sees a tag.
enum class TagView { Visible, Hidden, Borderline };

/// A classification with the measurements behind it, for tests and the GUI.
struct TagViewDetail {
  TagView view = TagView::Hidden;
  const char* reason = "";    ///< the first criterion that did not pass ("" when Visible)
  double distance = 0.0;      ///< m, optical centre to tag centre
  double facing_angle = 0.0;  ///< rad, between the tag normal and the direction to the camera
  double min_side_px = 0.0;   ///< shortest projected side of the black square (0: not computed)
};

/// min_side_px for a detector decimation (calibrated above): max(14, 8.5 * decimate).
double min_side_px_for(const DetectorConfig& detector);
/// The classification of one tag and the measurements it rests on.
TagViewDetail inspect_tag(const world::World& world, const CameraModel& camera, const Pose2& base,
                          const world::Tag& tag, const TagVisibilityParams& params = {});
/// The classification of one tag.
TagView classify_tag(const world::World& world, const CameraModel& camera, const Pose2& base,
                     const world::Tag& tag, const TagVisibilityParams& params = {});
/// Ids of the world's tags classified Visible, ascending.
std::vector<int> visible_tags(const world::World& world, const CameraModel& camera,
                              const Pose2& base, const TagVisibilityParams& params = {});
/// Ids of the world's tags classified Borderline, ascending.
std::vector<int> borderline_tags(const world::World& world, const CameraModel& camera,
                                 const Pose2& base, const TagVisibilityParams& params = {});
/// "visible", "hidden" or "borderline".
const char* tag_view_name(TagView v);

}  // namespace sar::sensors
