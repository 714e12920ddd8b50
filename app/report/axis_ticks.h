#pragma once
/// AxisTicks: "nice" tick positions (1, 2 or 5 x 10^k apart) and their labels for a plot axis.

#include <string>
#include <vector>

namespace sar::report {

/// Ticks inside an axis range, all multiples of step, labelled with a fixed number of decimals.
struct AxisTicks {
  double step = 1;
  std::vector<double> values;
  std::vector<std::string> labels;
};

/// The densest nice ticks in [lo, hi] (lo < hi, both finite) with at most max_ticks of them
/// (at least 2 are asked for, so a range always gets its step).
AxisTicks nice_ticks(double lo, double hi, int max_ticks);

}  // namespace sar::report
