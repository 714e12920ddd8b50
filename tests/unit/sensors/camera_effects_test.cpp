// CameraEffects: levels and overrides resolve as documented; measured noise, exposure jitter
// and blur length follow their settings; clean changes nothing; the effects follow their seed
// and saved state; the grey image is the processed RGB's.
#include "engine/sensors/camera_effects.h"

#include <cmath>
#include <limits>
#include <numeric>

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace sar::sensors {
namespace {

CameraModel camera() { return CameraModel::from_config(KinectConfig{}); }

/// A 640 x 480 frame of one grey value, with depth `z` everywhere.
RgbdFrame flat(std::uint8_t value, float z = 2.0f) {
  RgbdFrame f;
  f.width = 640;
  f.height = 480;
  f.rgb.assign(640 * 480 * 3, value);
  f.depth.assign(640 * 480, z);
  return f;
}

double stddev(const RgbdFrame& f, double* mean_out = nullptr) {
  double sum = 0, sq = 0;
  const std::size_t n = f.grey.size();
  for (const std::uint8_t g : f.grey) {
    sum += g;
    sq += static_cast<double>(g) * g;
  }
  const double mean = sum / static_cast<double>(n);
  if (mean_out) *mean_out = mean;
  return std::sqrt(sq / static_cast<double>(n) - mean * mean);
}

TEST(CameraEffects, LevelsResolveToTheirPresetsAndFieldsOverrideThem) {
  KinectRgbConfig c;
  EXPECT_TRUE(resolve_rgb_effects(c).clean());
  c.level = "medium";
  RgbEffects e = resolve_rgb_effects(c);
  EXPECT_TRUE(e.shading);
  EXPECT_DOUBLE_EQ(e.read_noise, 4.0);
  EXPECT_DOUBLE_EQ(e.exposure_time, 0.015);
  c.read_noise = 0;
  c.shading = 0;
  e = resolve_rgb_effects(c);
  EXPECT_FALSE(e.shading);
  EXPECT_DOUBLE_EQ(e.read_noise, 0.0);
  EXPECT_DOUBLE_EQ(e.shot_noise, 0.2) << "the others stay the level's";
  c.level = "foggy";
  EXPECT_THROW(resolve_rgb_effects(c), InputError);
}

TEST(CameraEffects, TheMeasuredReadNoiseMatchesItsSetting) {
  RgbEffects e;
  e.read_noise = 5.0;
  CameraEffects fx(e, camera(), 1);
  RgbdFrame f = flat(100);
  fx.apply(f, {});
  double mean = 0;
  EXPECT_NEAR(stddev(f, &mean), 5.0, 0.1);
  EXPECT_NEAR(mean, 100.0, 0.1);
}

TEST(CameraEffects, TheMeasuredShotNoiseGrowsWithTheSignal) {
  RgbEffects e;
  e.shot_noise = 0.5;
  CameraEffects fx(e, camera(), 2);
  RgbdFrame dark = flat(20), bright = flat(180);
  fx.apply(dark, {});
  fx.apply(bright, {});
  EXPECT_NEAR(stddev(dark), std::sqrt(0.5 * 20), 0.15);
  EXPECT_NEAR(stddev(bright), std::sqrt(0.5 * 180), 0.25);
}

TEST(CameraEffects, TheExposureGainVariesFromFrameToFrameAsItsJitter) {
  RgbEffects e;
  e.exposure_jitter = 0.3;
  const CameraEffects fx(e, camera(), 3);
  double sum = 0, sq = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double l = std::log(fx.gain(static_cast<std::uint64_t>(i)));
    sum += l;
    sq += l * l;
  }
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.5 * 0.3 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.3, 0.015);
  EXPECT_EQ(CameraEffects(RgbEffects{}, camera(), 3).gain(5), 1.0);
}

/// The columns of row 240 that are lit (above 10).
int lit_columns(const RgbdFrame& f) {
  int n = 0;
  for (int u = 0; u < f.width; ++u) n += f.grey[240 * 640 + static_cast<std::size_t>(u)] > 10;
  return n;
}

TEST(CameraEffects, ATurnSmearsAnEdgeByTheAngleTurnedDuringTheExposure) {
  RgbEffects e;
  e.exposure_time = 0.03;
  CameraEffects fx(e, camera(), 4);
  RgbdFrame f = flat(0, std::numeric_limits<float>::quiet_NaN());
  for (int v = 0; v < 480; ++v)  // a bright vertical line at the centre, 1 px wide
    for (int c = 0; c < 3; ++c) f.rgb[(static_cast<std::size_t>(v) * 640 + 320) * 3 + c] = 255;
  RgbdFrame still = f;
  fx.apply(still, {});
  EXPECT_EQ(lit_columns(still), 1) << "at rest nothing blurs";
  fx.apply(f, {0.0, 1.0});
  // 1 rad/s for 30 ms at fx = 589 px: 17.7 px of smear.
  const double smear = camera().intrinsics.fx * 0.03;
  EXPECT_NEAR(lit_columns(f), smear, 2.0);
}

TEST(CameraEffects, DrivingForwardBlursMoreNearTheImageEdgeAndNearerSurfaces) {
  RgbEffects e;
  e.exposure_time = 0.05;
  CameraEffects fx(e, camera(), 5);
  const auto spread_at = [&](int column, float z) {
    RgbdFrame f = flat(0, z);
    for (int v = 0; v < 480; ++v)
      for (int c = 0; c < 3; ++c)
        f.rgb[(static_cast<std::size_t>(v) * 640 + static_cast<std::size_t>(column)) * 3 + c] = 255;
    fx.apply(f, {0.3, 0.0});
    return lit_columns(f);
  };
  EXPECT_EQ(spread_at(320, 0.5f), 1) << "the centre of expansion does not move";
  EXPECT_GT(spread_at(620, 0.5f), spread_at(420, 0.5f));
  EXPECT_GT(spread_at(620, 0.5f), spread_at(620, 3.0f));
}

TEST(CameraEffects, TheSameSeedAndFramesGiveTheSameImagesAndAStateContinuesThem) {
  RgbEffects e;
  e.read_noise = 4;
  e.exposure_jitter = 0.2;
  CameraEffects a(e, camera(), 9), b(e, camera(), 9), c(e, camera(), 10);
  RgbdFrame fa = flat(90), fb = flat(90), fc = flat(90);
  a.apply(fa, {});
  b.apply(fb, {});
  c.apply(fc, {});
  EXPECT_EQ(fa.rgb, fb.rgb);
  EXPECT_NE(fa.rgb, fc.rgb);
  CameraEffects d(e, camera(), 11);  // another seed: the state's key wins
  d.restore(a.state());
  fa = flat(90);
  RgbdFrame fd = flat(90);
  a.apply(fa, {});
  d.apply(fd, {});
  EXPECT_EQ(fa.rgb, fd.rgb);
  EXPECT_THROW(d.restore("x1"), InputError);
}

TEST(CameraEffects, TheGreyImageIsTheProcessedRgbs) {
  RgbEffects e;
  e.read_noise = 6;
  CameraEffects fx(e, camera(), 6);
  RgbdFrame f = flat(128);
  for (std::size_t i = 0; i < f.rgb.size(); i += 3) f.rgb[i] = 200;  // reddish
  fx.apply(f, {});
  std::vector<std::uint8_t> grey;
  rgb_to_grey(f.rgb, grey);
  EXPECT_EQ(grey, f.grey);
}

}  // namespace
}  // namespace sar::sensors
