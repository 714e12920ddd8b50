// Where the decision rule's thresholds come from (engine/sensors/tag_visibility.h, the second
// table): sweeps of one criterion at a time on Kinect renders of a 30 x 12 m hall, with the
// real detector. A measurement, not a check: it runs only with SAR_CALIBRATE_TAGS=1 (its value
// scales the sample counts; 1 takes a few minutes on 2 cores) and prints, per criterion, the
// share of tags the detector decodes in bins of the measure, and how often expect_decoded()
// agrees with it on the Borderline ones.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/sensors/tag_detector.h"
#include "engine/sensors/tag_visibility.h"
#include "engine/world/world_loader.h"
#include "render/kinect_renderer.h"
#include "render/scene_renderer.h"
#include "tests/support/gl_scene.h"

namespace sar::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Tag 0 on the east wall with nothing in front of it; tag 1 on the west wall behind a 0.2 m
/// pillar 2 m out.
const world::World& hall() {
  static const world::World w = world::parse_world(R"(name: hall
walls:
  - {name: north, center: [0.0, 6.1], size: [30.4, 0.2], height: 1.0}
  - {name: south, center: [0.0, -6.1], size: [30.4, 0.2], height: 1.0}
  - {name: east, center: [15.1, 0.0], size: [0.2, 12.4], height: 1.0}
  - {name: west, center: [-15.1, 0.0], size: [0.2, 12.4], height: 1.0}
boxes:
  - {name: pillar, center: [-13.0, 0.0], size: [0.2, 0.2], height: 1.0}
tag_size: 0.5
tag_z: 0.35
tags:
  - {id: 0, on: east, face: -x, offset: 0.0}
  - {id: 1, on: west, face: +x, offset: 0.0}
start: {x: 0.0, y: 0.0, yaw: 0.0}
)",
                                                   "hall.yaml", gl_scene().config.robot.radius);
  return w;
}

/// One render: the geometry's measures and whether the detector decoded the tag.
struct Sample {
  const char* sweep = "";
  sensors::TagViewDetail detail;
  double margin_x = 0.0;  ///< px, the black corners inside the left and right borders, at least
  double margin_y = 0.0;  ///< px, ... the top and bottom borders
  bool decoded = false;
  double estimated_distance = 0.0;
};

/// A bin of one measure.
struct Bin {
  double lo, hi;
  int n = 0, decoded = 0;
};

/// Prints the share decoded per bin of `measure` over the samples `keep` accepts, and how often
/// the rule agrees with the detector on the Borderline ones.
void print_bins(const char* title, const char* unit, const std::vector<Sample>& samples,
                const std::function<bool(const Sample&)>& keep,
                const std::function<double(const Sample&)>& measure, std::vector<double> edges,
                const sensors::TagDecisionParams& rule) {
  std::vector<Bin> bins;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) bins.push_back({edges[i], edges[i + 1]});
  int borderline = 0, agree = 0;
  for (const Sample& s : samples) {
    if (!keep(s)) continue;
    const double m = measure(s);
    for (Bin& b : bins)
      if (m >= b.lo && m < b.hi) {
        ++b.n;
        b.decoded += s.decoded ? 1 : 0;
      }
    if (s.detail.view == sensors::TagView::Borderline) {
      ++borderline;
      agree += sensors::expect_decoded(s.detail, rule) == s.decoded ? 1 : 0;
    }
  }
  std::printf("== %s (the rule agrees on %d of %d Borderline)\n", title, agree, borderline);
  for (const Bin& b : bins)
    if (b.n > 0)
      std::printf("  %8.2f - %8.2f %s: %4d renders, decoded %5.1f %%\n", b.lo, b.hi, unit, b.n,
                  100.0 * b.decoded / b.n);
}

TEST(TagDecisionCalibration, SweepsEachCriterionOnRenders) {
  const char* scale_text = std::getenv("SAR_CALIBRATE_TAGS");
  if (scale_text == nullptr) GTEST_SKIP() << "a measurement: set SAR_CALIBRATE_TAGS=1 to run it";
  const int n = std::max(1, std::atoi(scale_text)) * 150;
  GlScene& g = gl_scene();
  const world::World& w = hall();
  render::SceneRenderer scene(w, g.config.robot, g.camera);
  render::KinectRenderer kinect(scene, g.camera);
  sensors::TagDetectorLimits unlimited;
  unlimited.max_distance = 1e9;
  sensors::TagDetector unlimited_detector(g.config.detector, unlimited);
  sensors::TagDetector detector(g.config.detector);
  sensors::TagVisibilityParams params;
  params.min_side_px = sensors::min_side_px_for(g.config.detector);
  const sensors::TagDecisionParams rule = sensors::decision_params_for(g.config.detector);
  // For the size sweep beyond 5 m: no range limit in the detector, the geometry or the rule.
  sensors::TagVisibilityParams unlimited_params = params;
  unlimited_params.max_distance = 1e9;
  sensors::TagDecisionParams unlimited_rule = rule;
  unlimited_rule.max_distance = 1e9;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  const auto sign = [&] { return unit(rng) < 0.5 ? -1.0 : 1.0; };

  // The camera `d` from tag `id`, `theta` off its normal, turned `yaw_offset` from it.
  const auto pose_of = [&](int id, double d, double theta, double yaw_offset) {
    const world::Tag& tag = *w.find_tag(id);
    const Eigen::Vector2d t = tag.center.head<2>();
    const Eigen::Vector2d cam =
        t + d * (std::cos(theta) * tag.normal + std::sin(theta) * tag.right);
    const double yaw = std::atan2(t.y() - cam.y(), t.x() - cam.x()) + yaw_offset;
    const Eigen::Vector2d mount = Pose2{0.0, 0.0, yaw}.to_world(g.camera.mount.head<2>());
    return Pose2{cam.x() - mount.x(), cam.y() - mount.y(), yaw};
  };
  // The black square's margins inside the image, horizontally and vertically.
  const auto margins = [&](const Pose2& pose, const world::Tag& tag) {
    const sensors::Intrinsics& in = g.camera.intrinsics;
    double mx = 1e9, my = 1e9;
    for (const Eigen::Vector3d& c : tag.corners()) {
      const auto p = g.camera.project(pose, tag.center + 0.8 * (c - tag.center));
      if (!p) return std::pair{-1e9, -1e9};
      mx = std::min({mx, p->x() + 0.5, in.width - 0.5 - p->x()});
      my = std::min({my, p->y() + 0.5, in.height - 0.5 - p->y()});
    }
    return std::pair{mx, my};
  };
  const char* sweep = "";
  const auto render = [&](int id, double d, double theta, double yaw_offset,
                          sensors::TagDetector& det,
                          const sensors::TagVisibilityParams& view_params) {
    const world::Tag& tag = *w.find_tag(id);
    const Pose2 pose = pose_of(id, d, theta, yaw_offset);
    sensors::RgbdFrame f;
    kinect.capture(pose, f);
    Sample s;
    s.sweep = sweep;
    s.detail = sensors::inspect_tag(w, g.camera, pose, tag, view_params);
    std::tie(s.margin_x, s.margin_y) = margins(pose, tag);
    for (const sensors::TagDetection& x : det.detect(f, g.camera, w))
      if (x.id == id) {
        s.decoded = true;
        s.estimated_distance = x.distance;
      }
    return s;
  };
  const auto deg = [](const Sample& s) { return s.detail.facing_angle / kDeg; };
  const auto side = [](const Sample& s) { return s.detail.min_side_px; };
  const auto margin = [](const Sample& s) { return s.detail.frame_margin_px; };
  const auto in_frame = [](const Sample& s) { return s.detail.frame_margin_px >= 10.0; };

  std::vector<Sample> size, steep, border, close, occluded, range;
  sweep = "size";
  for (int i = 0; i < n; ++i)
    size.push_back(render(0, uniform(4, 28), uniform(-20, 20) * kDeg, uniform(-5, 5) * kDeg,
                          unlimited_detector, unlimited_params));
  sweep = "facing";
  for (int i = 0; i < 2 * n; ++i)
    steep.push_back(render(0, uniform(0.8, 5), sign() * uniform(60, 89) * kDeg,
                           uniform(-3, 3) * kDeg, detector, params));
  // Turned so that the black square's outer corner lies a chosen margin inside the left or right
  // border (bisection on the turn).
  sweep = "border";
  for (int i = 0; i < 2 * n; ++i) {
    const double d = uniform(0.6, 4.5), theta = uniform(-50, 50) * kDeg, s = sign();
    const double target = uniform(-25, 12);
    double lo = 0.0, hi = 40 * kDeg;  // margin(lo) > target > margin(hi)
    for (int k = 0; k < 40; ++k) {
      const double mid = 0.5 * (lo + hi);
      const double m = margins(pose_of(0, d, theta, s * mid), *w.find_tag(0)).first;
      (m > target ? lo : hi) = mid;
    }
    border.push_back(render(0, d, theta, s * 0.5 * (lo + hi), detector, params));
  }
  sweep = "close-up";
  for (int i = 0; i < n; ++i)
    close.push_back(render(0, uniform(0.4, 0.9), uniform(-30, 30) * kDeg, 0.0, detector, params));
  sweep = "occlusion";
  for (int i = 0; i < n; ++i) {
    const double d = uniform(3.0, 4.5), lateral = uniform(-0.9, 0.9);
    occluded.push_back(render(1, std::hypot(d, lateral), std::atan2(lateral, d),
                              uniform(-3, 3) * kDeg, detector, params));
  }
  // Without the detector's range limit, then its 5 m cut applied to the estimate.
  std::vector<double> errors;
  sweep = "range";
  for (int i = 0; i < n; ++i) {
    Sample s = render(0, uniform(4.7, 5.3), uniform(-40, 40) * kDeg, uniform(-3, 3) * kDeg,
                      unlimited_detector, params);
    if (s.decoded) errors.push_back(s.estimated_distance - s.detail.distance);
    s.decoded = s.decoded && s.estimated_distance <= sensors::kTagMaxDistance;
    range.push_back(s);
  }

  print_bins("size: 0.4 m black square 4-28 m away, within 20 deg of its normal, no range limit",
             "px", size, in_frame, side,
             {0, 6, 8, 10, 11, 12, 13, 14, 15, 16, 17, 18, 20, 25, 30, 50, 500}, unlimited_rule);
  print_bins(
      "facing, black sides >= 20 px", "deg", steep,
      [&](const Sample& s) { return in_frame(s) && side(s) >= 20.0; }, deg,
      {60, 70, 75, 80, 82, 83, 84, 85, 86, 87, 88, 90}, rule);
  print_bins(
      "size at 60-80 deg", "px", steep,
      [&](const Sample& s) { return in_frame(s) && deg(s) < 80.0; }, side,
      {0, 6, 8, 10, 11, 12, 13, 14, 15, 16, 17, 18, 20, 25, 30, 500}, rule);
  for (const auto& [lo, hi] : {std::pair{20.0, 90.0}, {90.0, 200.0}, {200.0, 1000.0}}) {
    const std::string title = "frame: a black corner near the left or right border, sides " +
                              std::to_string(static_cast<int>(lo)) + "-" +
                              std::to_string(static_cast<int>(hi)) + " px";
    print_bins(
        title.c_str(), "px inside", border,
        [&](const Sample& s) { return side(s) >= lo && side(s) < hi && deg(s) < 70.0; }, margin,
        {-100, -30, -20, -15, -10, -5, -3, -2, -1, 0, 1, 2, 3, 4, 5, 6, 8, 10, 1000}, rule);
  }
  print_bins(
      "frame: close-ups 0.4-0.9 m, the top black corners above the image", "px inside", close,
      [](const Sample&) { return true; }, margin, {-300, -100, -60, -40, -20, -10, 0, 10, 1000},
      rule);
  print_bins(
      "occlusion: a pillar's shadow across the tag", "of the black width", occluded,
      [&](const Sample& s) { return in_frame(s); },
      [](const Sample& s) { return s.detail.occluded_fraction; },
      {0, 0.001, 0.05, 0.07, 0.1, 0.15, 0.2, 0.5, 1.01}, rule);
  print_bins(
      "range: the detector's 5 m cut on its estimate", "m", range,
      [&](const Sample& s) { return in_frame(s) && side(s) >= 20.0; },
      [](const Sample& s) { return s.detail.distance; },
      {4.7, 4.9, 4.95, 4.98, 5.0, 5.02, 5.05, 5.1, 5.3}, rule);
  if (const char* path = std::getenv("SAR_CALIBRATE_CSV")) {
    std::FILE* csv = std::fopen(path, "w");
    ASSERT_NE(csv, nullptr) << path;
    std::fprintf(csv,
                 "sweep,view,reason,distance,facing_deg,side_px,margin_px,margin_x,margin_y,"
                 "occluded,decoded,estimate,rule\n");
    for (const auto* sweep_samples : {&size, &steep, &border, &close, &occluded, &range})
      for (const Sample& x : *sweep_samples)
        std::fprintf(
            csv, "%s,%s,%s,%.4f,%.2f,%.2f,%.2f,%.2f,%.2f,%.4f,%d,%.4f,%d\n", x.sweep,
            sensors::tag_view_name(x.detail.view), x.detail.reason, x.detail.distance, deg(x),
            side(x), margin(x), x.margin_x, x.margin_y, x.detail.occluded_fraction,
            x.decoded ? 1 : 0, x.estimated_distance,
            sensors::expect_decoded(x.detail, sweep_samples == &size ? unlimited_rule : rule) ? 1
                                                                                              : 0);
    std::fclose(csv);
  }
  std::sort(errors.begin(), errors.end());
  if (!errors.empty())
    std::printf("  estimate - truth over %zu decodes: p5 %+.3f m, median %+.3f m, p95 %+.3f m\n",
                errors.size(), errors[errors.size() / 20], errors[errors.size() / 2],
                errors[errors.size() * 19 / 20]);
}

}  // namespace
}  // namespace sar::test
