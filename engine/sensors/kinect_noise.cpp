#include "engine/sensors/kinect_noise.h"

#include <cmath>

namespace sar::sensors {

float KinectNoise::perturb(float z) {
  if (!std::isfinite(z)) return z;  // invalid or too near: nothing to perturb
  const double zd = static_cast<double>(z);
  return static_cast<float>(zd + sigma(zd) * unit_(rng_));
}

void KinectNoise::apply(std::vector<float>& depth) {
  for (float& z : depth) z = perturb(z);
}

}  // namespace sar::sensors
