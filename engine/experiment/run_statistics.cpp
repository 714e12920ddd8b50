#include "engine/experiment/run_statistics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace sar::experiment {

double quantile(std::vector<double> values, double q) {
  assert(!values.empty());
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  const double a = values[lo], b = values[hi];
  if (std::isinf(a) || std::isinf(b)) return pos == static_cast<double>(lo) ? a : b;
  return a + (pos - static_cast<double>(lo)) * (b - a);
}

Quartiles steps_quartiles(const std::vector<long>& steps) {
  Quartiles out;
  out.runs = static_cast<int>(steps.size());
  if (steps.empty()) return out;
  std::vector<double> v;
  v.reserve(steps.size());
  for (long s : steps) {
    if (s >= 0) ++out.successes;
    v.push_back(s >= 0 ? static_cast<double>(s) : std::numeric_limits<double>::infinity());
  }
  auto known = [](double x) { return std::isinf(x) ? std::nullopt : std::optional<double>(x); };
  out.q1 = known(quantile(v, 0.25));
  out.median = known(quantile(v, 0.5));
  out.q3 = known(quantile(v, 0.75));
  return out;
}

QuartileCurves quartile_curves(const std::vector<std::vector<double>>& runs, long length) {
  QuartileCurves c;
  if (runs.empty() || length <= 0) return c;
  const auto n = static_cast<std::size_t>(length);
  c.q1.resize(n);
  c.median.resize(n);
  c.q3.resize(n);
  std::vector<double> at(runs.size());
  for (std::size_t t = 0; t < n; ++t) {
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const auto& run = runs[r];
      at[r] = run.empty() ? 0.0 : run[std::min(t, run.size() - 1)];
    }
    c.q1[t] = quantile(at, 0.25);
    c.median[t] = quantile(at, 0.5);
    c.q3[t] = quantile(at, 0.75);
  }
  return c;
}

}  // namespace sar::experiment
