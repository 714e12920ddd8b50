#include "app/report/axis_ticks.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

namespace sar::report {
namespace {

/// Tick count of step over [lo, hi], with a little slack so a tick on an edge counts.
long tick_count(double lo, double hi, double step) {
  const double eps = 1e-9;
  return static_cast<long>(std::floor(hi / step + eps) - std::ceil(lo / step - eps)) + 1;
}

}  // namespace

AxisTicks nice_ticks(double lo, double hi, int max_ticks) {
  assert(std::isfinite(lo) && std::isfinite(hi) && lo < hi);
  max_ticks = std::max(max_ticks, 2);
  const double raw = (hi - lo) / (max_ticks - 1);
  int k = static_cast<int>(std::floor(std::log10(raw))) - 1;
  AxisTicks t;
  for (;; ++k) {
    const double decade = std::pow(10.0, k);
    bool found = false;
    for (const double m : {1.0, 2.0, 5.0}) {
      if (tick_count(lo, hi, m * decade) <= max_ticks) {
        t.step = m * decade;
        found = true;
        break;
      }
    }
    if (found) break;
  }
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(t.step) + 1e-9)));
  const double eps = 1e-9;
  const long first = static_cast<long>(std::ceil(lo / t.step - eps));
  const long last = static_cast<long>(std::floor(hi / t.step + eps));
  for (long i = first; i <= last; ++i) {
    const double v = i * t.step;
    char buf[64];
    // i == 0 prints "0", never "-0.0".
    std::snprintf(buf, sizeof buf, "%.*f", decimals, i == 0 ? 0.0 : v);
    t.values.push_back(v);
    t.labels.emplace_back(buf);
  }
  return t;
}

}  // namespace sar::report
