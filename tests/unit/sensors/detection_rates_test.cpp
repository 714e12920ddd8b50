// DetectionRates: the CSV round-trips and refuses what is malformed, with its line; rates are
// bilinear over the grid, scaled by tag size; and the geometric backend's detections follow the
// table within binomial error.
#include "engine/sensors/detection_rates.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/world/world_loader.h"
#include "tests/support/paper_room.h"

namespace sar::sensors {
namespace {

/// A table over distances {1, 3} and angles {0, 60} for clean and medium, still/forward/turn:
/// clean detects everything, medium `near` at 1 m and `far` at 3 m (any angle, any motion but a
/// turn, which halves it).
DetectionRates table(double near, double far) {
  std::vector<RateCell> cells;
  for (const char* level : {"clean", "medium"})
    for (int m = 0; m < 3; ++m)
      for (double d : {1.0, 3.0})
        for (double a : {0.0, 60.0}) {
          RateCell c;
          c.level = level;
          c.motion = static_cast<MotionKind>(m);
          c.distance = d;
          c.angle_deg = a;
          c.trials = 1000;
          double r = std::string(level) == "clean" ? 1.0 : (d == 1.0 ? near : far);
          if (m == 2 && std::string(level) == "medium") r /= 2;
          c.detected = static_cast<int>(std::lround(r * 1000));
          cells.push_back(c);
        }
  return DetectionRates(cells, 0.5, "test table");
}

TEST(DetectionRates, TheCsvRoundTrips) {
  const DetectionRates t = table(0.8, 0.4);
  const DetectionRates u = DetectionRates::parse(t.to_csv(), "t.csv");
  EXPECT_EQ(u.to_csv(), t.to_csv());
  EXPECT_TRUE(u.has_level("medium"));
  EXPECT_FALSE(u.has_level("high"));
}

TEST(DetectionRates, RatesAreBilinearClampedAndScaledByTagSize) {
  const DetectionRates t = table(0.8, 0.4);
  const double deg = std::numbers::pi / 180;
  EXPECT_DOUBLE_EQ(t.rate("medium", MotionKind::Still, 1.0, 0.0, 0.5), 0.8);
  EXPECT_DOUBLE_EQ(t.rate("medium", MotionKind::Still, 2.0, 30 * deg, 0.5), 0.6);
  EXPECT_DOUBLE_EQ(t.rate("medium", MotionKind::Still, 0.2, 0.0, 0.5), 0.8) << "clamped";
  EXPECT_DOUBLE_EQ(t.rate("medium", MotionKind::Still, 9.0, 80 * deg, 0.5), 0.4) << "clamped";
  // A tag twice the size at 4 m looks like the calibrated one at 2 m.
  EXPECT_DOUBLE_EQ(t.rate("medium", MotionKind::Still, 4.0, 0.0, 1.0), 0.6);
  EXPECT_DOUBLE_EQ(t.rate("medium", MotionKind::Turn, 1.0, 0.0, 0.5), 0.4);
  EXPECT_THROW(t.rate("high", MotionKind::Still, 1.0, 0.0, 0.5), InputError);
}

TEST(DetectionRates, MalformedCsvIsRefusedWithItsLine) {
  const std::string good = table(0.8, 0.4).to_csv();
  const auto error_of = [](const std::string& text) {
    try {
      DetectionRates::parse(text, "t.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("level,x\n"),
            "t.csv:1: the header must be "
            "level,motion,distance_m,angle_deg,tag_size_m,trials,detected,rate");
  const std::string header = good.substr(0, good.find('\n') + 1);
  EXPECT_EQ(error_of(header + "clean,still,1,0,0.5,10,11,1.1\n"),
            "t.csv:2: trials and detected must be counts, detected <= trials");
  EXPECT_EQ(error_of(header + "clean,jog,1,0,0.5,10,10,1\n"),
            "t.csv:2: motion 'jog' is not one of still, forward, turn");
  EXPECT_EQ(error_of(header + "clean,still,x,0,0.5,10,10,1\n"),
            "t.csv:2: distance_m 'x' is not a number");
  // A grid with a cell missing.
  const std::string cut = good.substr(0, good.rfind('\n', good.size() - 2) + 1);
  EXPECT_NE(error_of(cut).find("cells, but 2 levels x 3 motions"), std::string::npos)
      << error_of(cut);
}

using ::sar::test::paper_room;

/// The share of frames in which the geometric backend detects tag `id` from pose.
double measured_rate(const DetectionRates& rates, const Pose2& pose, int id, const Motion& motion,
                     int frames, int* trials) {
  Config c;
  c.kinect_rgb.level = "medium";
  GeometricSensors s(paper_room(), CameraModel::from_config(c.kinect), c, 3, &rates);
  s.set_motion(motion);
  SensorFrame f;
  int hits = 0;
  for (int i = 0; i < frames; ++i) {
    s.capture(pose, f);
    for (const TagDetection& d : f.tags) hits += d.id == id ? 1 : 0;
  }
  *trials = frames;
  return static_cast<double>(hits) / frames;
}

TEST(GeometricDetectionRates, TheGeometricBackendDetectsAtTheTablesRateWithinBinomialError) {
  const DetectionRates rates = table(0.7, 0.3);
  // Facing the north wall from 2 m below tags 0 and 1 (y = 5): both Visible.
  const Pose2 pose{-2.0, 2.9, std::numbers::pi / 2};
  Config c;
  GeometricSensors exact(paper_room(), CameraModel::from_config(c.kinect), c, 3);
  SensorFrame f;
  exact.capture(pose, f);
  ASSERT_EQ(f.tags.size(), 2U) << "the clean geometric backend sees tags 0 and 1";
  const TagViewDetail detail = inspect_tag(paper_room(), CameraModel::from_config(c.kinect), pose,
                                           *paper_room().find_tag(0));
  const double expect =
      rates.rate("medium", MotionKind::Still, detail.distance, detail.facing_angle, 0.5);
  int n = 0;
  const double still = measured_rate(rates, pose, 0, {}, 4000, &n);
  EXPECT_NEAR(still, expect, 4.5 * std::sqrt(expect * (1 - expect) / n));
  const double turning = measured_rate(rates, pose, 0, {0.0, 1.0}, 4000, &n);
  EXPECT_NEAR(turning, expect / 2, 4.5 * std::sqrt(expect / 2 * (1 - expect / 2) / n));
}

TEST(GeometricDetectionRates, ALevelOtherThanCleanNeedsATableWithThatLevel) {
  Config c;
  c.kinect_rgb.level = "high";
  const CameraModel cam = CameraModel::from_config(c.kinect);
  EXPECT_THROW(GeometricSensors(paper_room(), cam, c, 1), InputError);
  const DetectionRates rates = table(0.7, 0.3);
  EXPECT_THROW(GeometricSensors(paper_room(), cam, c, 1, &rates), InputError);
}

}  // namespace
}  // namespace sar::sensors
