#pragma once
/// KinectNoise: seeded axial depth noise of the Kinect v1 (Nguyen, Izadi, Lovell 2012).

#include <cstdint>
#include <optional>
#include <random>
#include <string>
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

  /// The stream's whole state (generator and the normal distribution's cached value) as text.
  std::string state() const;
  /// Continues from a state(); throws sar::Error when the text is not such a state.
  void restore(const std::string& state);

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

/// A backend's noise state: "" when the noise is off.
std::string noise_state(const std::optional<KinectNoise>& noise);
/// Restores noise_state() output; throws sar::Error when it does not fit (a state for noise that
/// is off here, or none for noise that is on).
void restore_noise_state(std::optional<KinectNoise>& noise, const std::string& state);

}  // namespace sar::sensors
