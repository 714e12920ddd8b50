#pragma once
/// Boltzmann (soft-max) action selection, paper eq. 1 as docs/architecture.md §8 gives it, and the
/// linear temperature schedule.

#include <random>

namespace sar::learning {

/// p(a) ∝ w_a·exp(q̂_a / τ) over n actions, where q̂ = q min–max normalised to [0, 1] (all equal:
/// all 0). Numerically stable for any τ > 0 (the largest exponent is subtracted). Needs n >= 1,
/// w_a >= 0 with at least one w_a > 0, and τ > 0; throws sar::RuntimeFailure if a q is not finite.
void boltzmann_probabilities(const double* q, const double* w, int n, double tau, double* p);

/// Samples an action from boltzmann_probabilities() with one draw of
/// std::uniform_real_distribution<double>(0, 1) from rng.
/// When p is given, it receives the probabilities sampled from (boltzmann_probabilities' values).
int boltzmann_select(const double* q, const double* w, int n, double tau, std::mt19937_64& rng,
                     double* p = nullptr);

/// τ falls linearly from tau_max at step 0 to tau_min at the last training step
/// (total_steps − 1), and stays at tau_min after; with total_steps <= 1 it is tau_min throughout.
class TauSchedule {
 public:
  /// Throws sar::Error unless 0 < tau_min <= tau_max.
  TauSchedule(double tau_max, double tau_min, long total_steps);

  /// Temperature at training step `step` (0-based); steps before 0 give tau_max.
  double at(long step) const;

  /// Temperature at step 0.
  double tau_max() const { return tau_max_; }
  /// Temperature from the last training step on.
  double tau_min() const { return tau_min_; }
  /// Number of training steps the decay spans.
  long total_steps() const { return total_steps_; }

 private:
  double tau_max_;
  double tau_min_;
  long total_steps_;
};

}  // namespace sar::learning
