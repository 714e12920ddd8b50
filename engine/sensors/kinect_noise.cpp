#include "engine/sensors/kinect_noise.h"

#include <cmath>
#include <sstream>

#include "engine/core/error.h"

namespace sar::sensors {

float KinectNoise::perturb(float z) {
  if (!std::isfinite(z)) return z;  // invalid or too near: nothing to perturb
  const double zd = static_cast<double>(z);
  return static_cast<float>(zd + sigma(zd) * unit_(rng_));
}

void KinectNoise::apply(std::vector<float>& depth) {
  for (float& z : depth) z = perturb(z);
}

std::string KinectNoise::state() const {
  std::ostringstream out;
  out << rng_ << ' ' << unit_;
  return out.str();
}

void KinectNoise::restore(const std::string& state) {
  std::istringstream in(state);
  std::mt19937_64 rng;
  std::normal_distribution<double> unit;
  in >> rng >> unit;
  if (in.fail()) throw InputError("Kinect noise: not a noise state");
  rng_ = rng;
  unit_ = unit;
}

std::string noise_state(const std::optional<KinectNoise>& noise) {
  return noise ? noise->state() : std::string();
}

void restore_noise_state(std::optional<KinectNoise>& noise, const std::string& state) {
  if (noise.has_value() != !state.empty())
    throw InputError(noise ? "Kinect noise: kinect.noise is on here, but no noise state was saved"
                           : "Kinect noise: a noise state was saved, but kinect.noise is off here");
  if (noise) noise->restore(state);
}

}  // namespace sar::sensors
