#include "engine/sensors/tag_visibility.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "engine/world/ray_cast.h"

namespace sar::sensors {
namespace {

/// Nearer than this along the optical axis counts as behind the camera, m.
constexpr double kMinDepth = 1e-3;

/// Grade of one criterion; the worst grade over all decides the view.
enum class Grade { Pass, Near, Fail };

/// Accumulates grades, remembering the first criterion that was not a pass.
struct Verdict {
  Grade worst = Grade::Pass;
  const char* reason = "";

  void grade(Grade g, const char* why) {
    if (g == Grade::Pass) return;
    if (worst == Grade::Pass || (g == Grade::Fail && worst == Grade::Near)) reason = why;
    worst = std::max(worst, g);
  }
};

/// True when pixel p lies inside the image shrunk by margin (pixel centres at integers).
bool inside_image(const Intrinsics& in, const Eigen::Vector2d& p, double margin) {
  return p.x() >= -0.5 + margin && p.x() <= in.width - 0.5 - margin && p.y() >= -0.5 + margin &&
         p.y() <= in.height - 0.5 - margin;
}

/// How far pixel p lies inside the image (negative: outside), to the nearest border.
double margin_inside(const Intrinsics& in, const Eigen::Vector2d& p) {
  return std::min({p.x() + 0.5, in.width - 0.5 - p.x(), p.y() + 0.5, in.height - 0.5 - p.y()});
}

/// Whether the floor-plane ray from the camera to a point reaches it (no obstacle in between).
bool reaches(const world::World& world, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
             double tolerance) {
  const Eigen::Vector2d delta = to - from;
  const double dist = delta.norm();
  if (dist <= tolerance) return true;
  const auto hit = world::cast_ray(world, from, delta / dist, dist);
  return !hit || hit->distance >= dist - tolerance;
}

/// Projects a tag point to pixels; nullopt when it is behind the camera.
std::optional<Eigen::Vector2d> to_pixel(const Eigen::Isometry3d& optical_from_world,
                                        const Intrinsics& in, const Eigen::Vector3d& w) {
  const Eigen::Vector3d p = optical_from_world * w;
  if (p.z() <= kMinDepth) return std::nullopt;
  return Eigen::Vector2d(in.fx * p.x() / p.z() + in.cx, in.fy * p.y() / p.z() + in.cy);
}

/// Rays cast across the black square for its occluded fraction.
constexpr int kOcclusionRays = 33;

/// Fraction of the black square's width (at the tag's height, taken as one floor-plane segment)
/// whose rays from the camera are blocked.
double occluded_fraction(const world::World& world, const Eigen::Vector2d& cam,
                         const world::Tag& tag, double tolerance) {
  const double half_black = 0.5 * tag.black_size();
  const Eigen::Vector2d centre = tag.center.head<2>();
  int blocked = 0;
  for (int i = 0; i < kOcclusionRays; ++i) {
    const double k = -1.0 + 2.0 * i / (kOcclusionRays - 1);
    if (!reaches(world, cam, centre + k * half_black * tag.right, tolerance)) ++blocked;
  }
  return static_cast<double>(blocked) / kOcclusionRays;
}

}  // namespace

double min_side_px_for(const DetectorConfig& detector) {
  return std::max(14.0, 8.5 * detector.decimate);
}

TagDecisionParams decision_params_for(const DetectorConfig& detector) {
  TagDecisionParams rule;
  rule.min_side_px = 0.765 * min_side_px_for(detector);
  return rule;
}

TagViewDetail inspect_tag(const world::World& world, const CameraModel& camera, const Pose2& base,
                          const world::Tag& tag, const TagVisibilityParams& params) {
  const Intrinsics& in = camera.intrinsics;
  const Eigen::Isometry3d world_from_optical = camera.world_from_optical(base);
  const Eigen::Isometry3d optical_from_world = world_from_optical.inverse();
  const Eigen::Vector3d cam = world_from_optical.translation();
  TagViewDetail d;
  const Eigen::Vector3d to_cam = cam - tag.center;
  d.distance = to_cam.norm();
  const Eigen::Vector3d normal(tag.normal.x(), tag.normal.y(), 0.0);
  const double cos_facing = d.distance > 0.0 ? normal.dot(to_cam) / d.distance : -1.0;
  d.facing_angle = std::acos(std::clamp(cos_facing, -1.0, 1.0));

  const auto hidden = [&d](const char* why) {
    d.view = TagView::Hidden;
    d.reason = why;
    return d;
  };
  // Clear cases first: nothing of the tag can be decoded.
  const auto centre_px = to_pixel(optical_from_world, in, tag.center);
  if (!centre_px) return hidden("behind the camera");
  if (!inside_image(in, *centre_px, 0.0)) return hidden("centre outside the image");
  if (cos_facing <= 0.0) return hidden("back-facing");
  const Eigen::Vector2d cam2 = cam.head<2>();
  const Eigen::Vector2d centre2 = tag.center.head<2>();
  if (!reaches(world, cam2, centre2, params.occlusion_tolerance))
    return hidden("occluded at the centre");

  Verdict v;
  // Range: the detector drops tags whose estimated distance exceeds max_distance.
  if (d.distance > params.max_distance * (1.0 + params.distance_band))
    v.grade(Grade::Fail, "beyond range");
  else if (d.distance > params.max_distance * (1.0 - params.distance_band))
    v.grade(Grade::Near, "near the range limit");

  // Frame: the printed square (white ring included) inside the image with the margin.
  const std::array<Eigen::Vector3d, 4> printed = tag.corners();
  std::array<Eigen::Vector2d, 4> black_px;
  bool all_in_front = true, all_inside = true;
  d.frame_margin_px = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i) {
    const auto p = to_pixel(optical_from_world, in, printed[i]);
    const Eigen::Vector3d black = tag.center + 0.8 * (printed[i] - tag.center);
    const auto b = to_pixel(optical_from_world, in, black);
    if (!p || !b) {
      all_in_front = false;
      d.frame_margin_px = -std::numeric_limits<double>::infinity();
      continue;
    }
    all_inside = all_inside && inside_image(in, *p, params.border_margin_px);
    black_px[i] = *b;
    d.frame_margin_px = std::min(d.frame_margin_px, margin_inside(in, *b));
  }
  if (!all_in_front)
    v.grade(Grade::Near, "partly behind the camera");
  else if (!all_inside)
    v.grade(Grade::Near, "partly out of frame");

  // Size: the shortest side of the projected black square, foreshortening included.
  if (all_in_front) {
    d.min_side_px = (black_px[3] - black_px[0]).norm();
    for (std::size_t i = 0; i + 1 < 4; ++i)
      d.min_side_px = std::min(d.min_side_px, (black_px[i + 1] - black_px[i]).norm());
    if (d.min_side_px < params.min_decodable_side_px)
      v.grade(Grade::Fail, "too small to decode");
    else if (d.min_side_px < params.min_side_px * (1.0 + params.size_band))
      v.grade(Grade::Near, "near the size limit");
  }

  // Facing: steep views are decodable when large enough (the size criterion), so only Near.
  if (d.facing_angle > params.max_facing_angle - params.facing_band)
    v.grade(Grade::Near, "near the facing limit");

  // Occlusion of the rest of the tag: rays to its edges and quarter points.
  const double half = 0.5 * tag.size;
  for (const double k : {-1.0, -0.5, 0.5, 1.0}) {
    if (!reaches(world, cam2, centre2 + k * half * tag.right, params.occlusion_tolerance)) {
      v.grade(Grade::Near, "partly occluded");
      break;
    }
  }

  d.occluded_fraction = occluded_fraction(world, cam2, tag, params.occlusion_tolerance);

  d.reason = v.reason;
  d.view = v.worst == Grade::Pass   ? TagView::Visible
           : v.worst == Grade::Fail ? TagView::Hidden
                                    : TagView::Borderline;
  return d;
}

TagView classify_tag(const world::World& world, const CameraModel& camera, const Pose2& base,
                     const world::Tag& tag, const TagVisibilityParams& params) {
  return inspect_tag(world, camera, base, tag, params).view;
}

namespace {

/// Ids of the world's tags with the given view, ascending.
std::vector<int> tags_with_view(const world::World& world, const CameraModel& camera,
                                const Pose2& base, const TagVisibilityParams& params,
                                TagView view) {
  std::vector<int> ids;
  for (const world::Tag& tag : world.tags)
    if (classify_tag(world, camera, base, tag, params) == view) ids.push_back(tag.id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace

std::vector<int> visible_tags(const world::World& world, const CameraModel& camera,
                              const Pose2& base, const TagVisibilityParams& params) {
  return tags_with_view(world, camera, base, params, TagView::Visible);
}

bool expect_decoded(const TagViewDetail& d, const TagDecisionParams& rule) {
  switch (d.view) {
    case TagView::Visible:
      return true;
    case TagView::Hidden:
      return false;
    case TagView::Borderline:
      break;
  }
  return d.distance <= rule.max_distance && d.facing_angle <= rule.max_facing_angle &&
         d.min_side_px >= rule.min_side_px &&
         d.frame_margin_px >= rule.frame_margin_px - rule.frame_cut_fraction * d.min_side_px &&
         d.occluded_fraction <= rule.max_occluded_fraction;
}

std::vector<int> decoded_tags(const world::World& world, const CameraModel& camera,
                              const Pose2& base, const TagVisibilityParams& params,
                              const TagDecisionParams& rule) {
  std::vector<int> ids;
  for (const world::Tag& tag : world.tags)
    if (expect_decoded(inspect_tag(world, camera, base, tag, params), rule)) ids.push_back(tag.id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::vector<int> borderline_tags(const world::World& world, const CameraModel& camera,
                                 const Pose2& base, const TagVisibilityParams& params) {
  return tags_with_view(world, camera, base, params, TagView::Borderline);
}

const char* tag_view_name(TagView v) {
  switch (v) {
    case TagView::Visible:
      return "visible";
    case TagView::Hidden:
      return "hidden";
    case TagView::Borderline:
      return "borderline";
  }
  return "?";
}

}  // namespace sar::sensors
