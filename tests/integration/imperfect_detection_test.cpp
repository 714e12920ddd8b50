// Imperfect detection through the real pipeline: the rendered backend with camera effects loses
// tags in a fast turn at level high and not at rest; its frames follow the seed, the motion each
// was submitted with and the saved random state; detection faults act in both backends alike
// (the same fault draws for the same detections); and the shipped rate table covers every level.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/sensors/camera_effects.h"
#include "engine/sensors/detection_rates.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/sensors/rendered_sensors.h"
#include "tests/support/gl_scene.h"

namespace sar::test {
namespace {

/// Facing pair 0 on the north wall from 3 m: tags 0 and 1 well inside the image.
const Pose2 kFacingPair0{-2.0, 2.0, std::numbers::pi / 2};

Config at_level(const std::string& level) {
  Config c = gl_scene().config;
  c.kinect_rgb.level = level;
  return c;
}

/// Tags detected by a rendered backend of config c moving with `motion`, over `frames` frames.
int detections(const Config& c, const sensors::Motion& motion, int frames, std::uint64_t seed) {
  GlScene& g = gl_scene();
  g.kinect->set_shaded(sensors::resolve_rgb_effects(c.kinect_rgb).shading);
  sensors::RenderedSensors s(*g.kinect, g.world, g.camera, c, seed);
  s.set_motion(motion);
  sensors::SensorFrame f;
  int n = 0;
  for (int i = 0; i < frames; ++i) {
    s.capture(kFacingPair0, f);
    n += static_cast<int>(f.tags.size());
  }
  g.kinect->set_shaded(false);
  return n;
}

TEST(ImperfectDetection, AtLevelHighAFastTurnLosesTheTagsThatStandingStillKeeps) {
  const Config high = at_level("high");
  EXPECT_EQ(detections(high, {}, 6, 1), 12) << "at rest both tags, every frame";
  EXPECT_LT(detections(high, {0.0, 1.0}, 6, 1), 6) << "a 1 rad/s turn in a 33 ms exposure";
  EXPECT_EQ(detections(at_level("clean"), {0.0, 1.0}, 6, 1), 12) << "a clean camera never blurs";
}

TEST(ImperfectDetection, RenderedFramesWithEffectsFollowTheirSeedMotionAndSavedState) {
  GlScene& g = gl_scene();
  const Config c = at_level("medium");
  g.kinect->set_shaded(true);
  const auto grey_of = [&](sensors::RenderedSensors& s, const sensors::Motion& m) {
    s.set_motion(m);
    sensors::SensorFrame f;
    s.capture(kFacingPair0, f);
    return s.last_frame().grey;
  };
  sensors::RenderedSensors a(*g.kinect, g.world, g.camera, c, 4),
      b(*g.kinect, g.world, g.camera, c, 4);
  sensors::RenderedSensors other(*g.kinect, g.world, g.camera, c, 5);
  const auto first = grey_of(a, {});
  EXPECT_EQ(first, grey_of(b, {}));
  EXPECT_NE(first, grey_of(other, {}));
  // The frames pipelined with different motions keep their own.
  sensors::RenderedSensors p(*g.kinect, g.world, g.camera, c, 4);
  p.set_motion({});
  p.submit(kFacingPair0);
  p.set_motion({0.0, 1.0});
  p.submit(kFacingPair0);
  sensors::SensorFrame f;
  p.collect(f);
  EXPECT_EQ(p.last_frame().grey, first) << "the first frame was submitted at rest";
  p.collect(f);
  // A saved state continues the same frames.
  const std::string state = a.random_state();
  EXPECT_NE(state.find("\ncamera "), std::string::npos) << state;
  EXPECT_EQ(state.substr(state.size() - 2), " 1") << "one frame taken: " << state;
  sensors::RenderedSensors r(*g.kinect, g.world, g.camera, c, 9);  // the state's key wins
  EXPECT_NE(grey_of(r, {}), first) << "another seed, another noise";
  r.restore_random_state(state);
  EXPECT_EQ(grey_of(a, {}), grey_of(r, {}));
  sensors::RenderedSensors clean(*g.kinect, g.world, g.camera, at_level("clean"), 4);
  EXPECT_THROW(clean.restore_random_state(state), InputError);
  g.kinect->set_shaded(false);
}

TEST(ImperfectDetection, BothBackendsApplyTheSameFaultsToTheSameDetections) {
  GlScene& g = gl_scene();
  Config c = g.config;
  c.detection.misclassification_rate = 0.5;
  c.detection.miss_rate = 0.2;
  sensors::RenderedSensors rendered(*g.kinect, g.world, g.camera, c, 8);
  sensors::GeometricSensors geometric(g.world, g.camera, c, 8);
  sensors::SensorFrame fr, fg;
  int relabelled = 0;
  for (int i = 0; i < 40; ++i) {
    rendered.capture(kFacingPair0, fr);
    geometric.capture(kFacingPair0, fg);
    ASSERT_EQ(fr.tags.size(), fg.tags.size()) << "frame " << i;
    for (std::size_t k = 0; k < fr.tags.size(); ++k) {
      EXPECT_EQ(fr.tags[k].id, fg.tags[k].id) << "frame " << i;
      EXPECT_EQ(fr.tags[k].genuine, fg.tags[k].genuine) << "frame " << i;
      relabelled += fr.tags[k].genuine ? 0 : 1;
    }
    EXPECT_EQ(fr.pairs, fg.pairs);
    EXPECT_EQ(fr.genuine_pairs, fg.genuine_pairs);
  }
  EXPECT_GT(relabelled, 5);
}

TEST(ImperfectDetection, TheShippedRateTableCoversEveryLevelAndMotion) {
  const sensors::DetectionRates t =
      sensors::DetectionRates::load(asset_path("calibration/detector_rates.csv"));
  for (const char* level : sensors::kRgbLevels) EXPECT_TRUE(t.has_level(level)) << level;
  // Head-on at 2 m every level decodes at rest; the clean camera in a turn too.
  for (const char* level : sensors::kRgbLevels)
    EXPECT_GE(t.rate(level, sensors::MotionKind::Still, 2.0, 0.0, 0.5), 0.9) << level;
  EXPECT_GE(t.rate("clean", sensors::MotionKind::Turn, 2.0, 0.0, 0.5), 0.9);
  EXPECT_LT(t.rate("high", sensors::MotionKind::Turn, 4.0, 0.0, 0.5),
            t.rate("low", sensors::MotionKind::Turn, 4.0, 0.0, 0.5));
}

}  // namespace
}  // namespace sar::test
