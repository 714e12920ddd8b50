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
///   never hides a tag (the size criterion, measured on the foreshortened quad, does); Visible
///   to 70 deg (75 less the band), Borderline from 70 to 90 deg.
/// - range: the detector decodes 0.4 m tags far beyond 5 m; the range is a sensor limit that
///   TagDetector applies to its pose estimate (within 4 % here), so Hidden-by-range holds only
///   for a detector whose max_distance equals max_distance (both default to kTagMaxDistance).
/// - occlusion: obstacles are taken as taller than the line of sight (true in the paper room:
///   walls and box 1 m, camera 0.297 m, tags 0.1-0.6 m); a blocked ray counts when it hits more
///   than occlusion_tolerance short of the point (tags sit 1 mm proud of their face).
/// - frame: apriltag needs the black square's outer edge with some white beyond it, so a
///   printed corner out of frame (white ring cut) or behind the camera is Borderline.
///
/// Inside the Borderline band the detector goes either way, and on real trajectories most tags in
/// view that are not Hidden are there (1380 of 2279 over 2527 frames). The geometric sensor
/// decides them with a sharper rule, each threshold near the 50 % point of the rendered detector
/// (default DetectorConfig) in sweeps of one criterion at a time on Kinect renders, the others
/// passing (tests/integration/tag_decision_calibration_test.cpp, SAR_CALIBRATE_TAGS=2, prints
/// these tables), then checked at the poses of real episodes (backend_agreement_test.cpp):
///
/// criterion | decoded when (TagDecisionParams)       | measured: share of renders decoded
/// ----------|----------------------------------------|--------------------------------------
/// range     | distance <= max_distance (5 m)         | the detector cuts its pose estimate
///           |                                        |   at 5 m: 100 % to 4.95 m, 85 % at
///           |                                        |   4.95-4.98, 1 of 160 beyond (the
///           |                                        |   estimate is -5 to +9 cm off, p5-p95)
/// facing    | facing angle <= 85 deg                 | sides >= 20 px: 100 % to 82 deg, 75-
///           |                                        |   100 % to 87, 0/4 beyond; on real
///           |                                        |   poses only 4 of 13 at 84-86 deg
/// size      | shortest black side >= 13 px           | 4-28 m head-on: 0/65 below 11 px, 6 %
///           |   (decimate 2; other decimations:      |   11-12, 43 % 12-13, 77 % 13-14, 53-93
///           |   0.765 min_side_px_for())             |   % 14-17, 100 % from 17; at 60-80
///           |                                        |   deg alike (55 % 12-13, 62 % 13-14)
/// frame     | every black corner at least            | 50 % points, corners near the left
///           |   8 px - 0.07 x shortest side inside   |   or right border: +3 px inside for
///           |   the image (frame_margin_px)          |   sides of 20-90 px, -2 px 90-200 px,
///           |                                        |   -12 px above 200 px (apriltag fits
///           |                                        |   the edges' lines past the border);
///           |                                        |   close-ups cut at the top, 300-500
///           |                                        |   px: 100 % to -20 px, ~50 % -20 to
///           |                                        |   -60, 4 % -60 to -100, 0 beyond
/// occlusion | <= 7 % of the black square's width     | a pillar's shadow: 10/10 decoded at
///           |   hidden (33 rays across it)           |   <= 7 %, 0/64 above (the white ring
///           |                                        |   alone hidden: 100 %)
/// A Visible tag is always decoded, a Hidden one never.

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
  /// px, how far the black square's corners lie inside the image at least (negative: one is
  /// outside; -infinity: one is behind the camera). This and occluded_fraction stay 0 for a tag
  /// found Hidden before they are measured (behind, back-facing, centre out or occluded).
  double frame_margin_px = 0.0;
  /// Fraction of the black square's width (33 rays across it) whose rays are blocked.
  double occluded_fraction = 0.0;
};

/// The geometric sensor's rule for a Borderline tag (the second table above).
struct TagDecisionParams {
  double max_distance = kTagMaxDistance;                    ///< m, camera to tag centre
  double max_facing_angle = 85.0 * std::numbers::pi / 180;  ///< rad
  double min_side_px = 13.0;            ///< shortest projected black side, decimate 2
  double frame_margin_px = 8.0;         ///< black corners this far inside the image ...
  double frame_cut_fraction = 0.07;     ///< ... less this fraction of the shortest side
  double max_occluded_fraction = 0.07;  ///< of the black square's width
};

/// min_side_px for a detector decimation (calibrated above): max(14, 8.5 * decimate).
double min_side_px_for(const DetectorConfig& detector);
/// The decision rule for a detector: min_side_px = 0.765 min_side_px_for() (13 px at decimate 2,
/// where it was measured; other decimations scale with the reliable minimum).
TagDecisionParams decision_params_for(const DetectorConfig& detector);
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
/// Whether the detector is expected to decode the tag: Visible ones yes, Hidden ones no,
/// Borderline ones when every criterion of the decision rule holds.
bool expect_decoded(const TagViewDetail& detail, const TagDecisionParams& rule);
/// Ids of the world's tags expect_decoded() accepts, ascending.
std::vector<int> decoded_tags(const world::World& world, const CameraModel& camera,
                              const Pose2& base, const TagVisibilityParams& params,
                              const TagDecisionParams& rule);
/// "visible", "hidden" or "borderline".
const char* tag_view_name(TagView v);

}  // namespace sar::sensors
