#pragma once
/// Statistics over the runs of one arm: quartiles of a "steps to reach a goal" measure where
/// some runs never reach it (right-censored), and per-step quartile curves for the figures.

#include <optional>
#include <vector>

namespace sar::experiment {

/// Quartiles of a measure over runs; a quantile that falls among runs that never reached the
/// goal is unknown (nullopt): "more than the step limit".
struct Quartiles {
  std::optional<double> q1, median, q3;
  int runs = 0;       ///< runs counted
  int successes = 0;  ///< runs that reached the goal
  double success_rate() const { return runs > 0 ? static_cast<double>(successes) / runs : 0.0; }
};

/// Quartiles of steps (one per run, a negative value = never reached), by linear interpolation
/// between order statistics (numpy's default); runs that never reached the goal sort last.
Quartiles steps_quartiles(const std::vector<long>& steps);

/// The q-quantile (0..1) of values by linear interpolation between order statistics; values must
/// not be empty.
double quantile(std::vector<double> values, double q);

/// Per-step quartile curves over runs of different lengths: a run shorter than `length` holds its
/// last value (coverage and victims found never fall within an episode).
struct QuartileCurves {
  std::vector<double> q1, median, q3;
};
QuartileCurves quartile_curves(const std::vector<std::vector<double>>& runs, long length);

}  // namespace sar::experiment
