// KinectNoise: the model's sigma, and a saved stream that continues exactly where it stopped.
#include "engine/sensors/kinect_noise.h"

#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace sar::sensors {
namespace {

std::vector<float> draws(KinectNoise& noise, int n) {
  std::vector<float> out;
  for (int i = 0; i < n; ++i) out.push_back(noise.perturb(2.0F));
  return out;
}

TEST(KinectNoise, SigmaFollowsTheNguyenModel) {
  EXPECT_DOUBLE_EQ(KinectNoise::sigma(0.4), 0.0012);
  EXPECT_DOUBLE_EQ(KinectNoise::sigma(2.4), 0.0012 + 0.0019 * 4.0);
}

TEST(KinectNoise, ARestoredStreamContinuesExactlyIncludingTheCachedNormal) {
  // An odd number of draws leaves the second value of a polar-method pair cached in the
  // distribution: a state without it would be off by one draw.
  for (int before : {0, 1, 2, 7}) {
    KinectNoise original(42);
    draws(original, before);
    const std::string state = original.state();
    const std::vector<float> expected = draws(original, 9);
    KinectNoise restored(7);
    draws(restored, 3);
    restored.restore(state);
    EXPECT_EQ(draws(restored, 9), expected) << before << " draws before the save";
  }
}

TEST(KinectNoise, AStateThatIsNotOneIsRefused) {
  KinectNoise noise(1);
  EXPECT_THROW(noise.restore("not a state"), Error);
  EXPECT_THROW(noise.restore(""), Error);
}

TEST(KinectNoise, NoiseOnOneSideOnlyIsRefused) {
  std::optional<KinectNoise> on(KinectNoise(3)), off;
  EXPECT_EQ(noise_state(off), "");
  EXPECT_THROW(restore_noise_state(off, noise_state(on)), Error);
  EXPECT_THROW(restore_noise_state(on, ""), Error);
  EXPECT_NO_THROW(restore_noise_state(off, ""));
  EXPECT_NO_THROW(restore_noise_state(on, noise_state(on)));
}

}  // namespace
}  // namespace sar::sensors
