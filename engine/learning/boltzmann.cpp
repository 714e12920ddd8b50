#include "engine/learning/boltzmann.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "engine/core/error.h"

namespace sar::learning {

namespace {

/// The distribution's parameters for one call: unnormalised(a) = w_a·exp((q̂_a − q̂*) / τ), where q̂*
/// is the largest q̂ among actions of positive weight, so every exponent of interest is <= 0.
class Shape {
 public:
  Shape(const double* q, const double* w, int n, double tau) : q_(q), w_(w), tau_(tau) {
    assert(n >= 1 && tau > 0.0);
    double lo = q[0];
    double hi = q[0];
    for (int a = 0; a < n; ++a) {
      if (!std::isfinite(q[a]))
        throw RuntimeFailure("Boltzmann selection: Q-value " + std::to_string(a) + " is " +
                             std::to_string(q[a]) + " (the network diverged)");
      lo = std::min(lo, q[a]);
      hi = std::max(hi, q[a]);
    }
    lo_ = lo;
    scale_ = hi > lo ? 1.0 / (hi - lo) : 0.0;
    bool any = false;
    for (int a = 0; a < n; ++a) {
      assert(w[a] >= 0.0);
      if (w[a] > 0.0) best_ = any ? std::max(best_, normalised(a)) : normalised(a);
      any = any || w[a] > 0.0;
    }
    assert(any);
  }

  double normalised(int a) const { return (q_[a] - lo_) * scale_; }

  double unnormalised(int a) const {
    if (!(w_[a] > 0.0)) return 0.0;
    return w_[a] * std::exp((normalised(a) - best_) / tau_);
  }

 private:
  const double* q_;
  const double* w_;
  double tau_;
  double lo_ = 0.0;
  double scale_ = 0.0;
  double best_ = 0.0;
};

}  // namespace

void boltzmann_probabilities(const double* q, const double* w, int n, double tau, double* p) {
  const Shape shape(q, w, n, tau);
  double total = 0.0;
  for (int a = 0; a < n; ++a) {
    p[a] = shape.unnormalised(a);
    total += p[a];
  }
  for (int a = 0; a < n; ++a) p[a] /= total;
}

int boltzmann_select(const double* q, const double* w, int n, double tau, std::mt19937_64& rng,
                     double* p) {
  const Shape shape(q, w, n, tau);
  double total = 0.0;
  for (int a = 0; a < n; ++a) total += shape.unnormalised(a);
  if (p != nullptr)
    for (int a = 0; a < n; ++a) p[a] = shape.unnormalised(a) / total;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double threshold = uniform(rng) * total;
  double cumulative = 0.0;
  int last_possible = 0;
  for (int a = 0; a < n; ++a) {
    const double u = shape.unnormalised(a);
    if (u <= 0.0) continue;
    cumulative += u;
    last_possible = a;
    if (threshold < cumulative) return a;
  }
  // Only rounding in the running sum gets here (threshold just below total).
  return last_possible;
}

TauSchedule::TauSchedule(double tau_max, double tau_min, long total_steps)
    : tau_max_(tau_max), tau_min_(tau_min), total_steps_(total_steps) {
  if (!(tau_min > 0.0) || !(tau_max >= tau_min) || !std::isfinite(tau_max))
    throw LogicError("temperature schedule: need 0 < tau_min <= tau_max, got tau_max " +
                     std::to_string(tau_max) + ", tau_min " + std::to_string(tau_min));
}

double TauSchedule::at(long step) const {
  const long last = total_steps_ - 1;
  if (last <= 0 || step >= last) return tau_min_;
  if (step <= 0) return tau_max_;
  const double f = static_cast<double>(step) / static_cast<double>(last);
  return tau_max_ + (tau_min_ - tau_max_) * f;
}

}  // namespace sar::learning
