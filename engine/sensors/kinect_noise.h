#pragma once
/// KinectNoise: seeded axial depth noise of the Kinect v1 (Nguyen, Izadi, Lovell 2012).

#include <cstdint>
#include <random>
#include <vector>

namespace sar::sensors {

/// sigma(z) = 0.0012 + 0.0019 (z - 0.4)^2 metres, Gaussian, along the optical axis.
class KinectNoise {
 public:
  /// A noise stream; the same seed gives the same noise.
  explicit KinectNoise(std::uint64_t seed) : rng_(seed) {}
  /// The model's standard deviation at depth z (m).
  static double sigma(double z) { return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4); }
  /// Perturbs one depth value (NaN stays NaN).
  float perturb(float z);
  /// Perturbs every valid value of a depth image.
  void apply(std::vector<float>& depth);

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

}  // namespace sar::sensors
