#pragma once
/// TabularQ: the paper's first learner (§III.III), a state-action matrix for collision avoidance.

#include <array>
#include <random>
#include <vector>

#include "engine/config/config.h"

namespace sar::learning {

/// Q[64][3] over 3 bump bits and 3 proximity bits; actions turn left π/2, forward 0.5 m, turn
/// right π/2. Updated by eq. 2 (α_RL, γ); actions chosen by the Boltzmann rule with weights 1.
class TabularQ {
 public:
  /// Number of discrete states (2^6).
  static constexpr int kStates = 64;
  /// Number of actions.
  static constexpr int kActions = 3;
  /// Action indices, in table order.
  enum Action : int { kTurnLeft = 0, kForward = 1, kTurnRight = 2 };

  /// All-zero table with α_RL and γ from config.
  explicit TabularQ(const LearningConfig& config = {});

  /// State index: bit 0 bump left, 1 bump front, 2 bump right, 3 proximity left, 4 proximity
  /// front, 5 proximity right.
  static int state_index(bool bl, bool bf, bool br, bool pl, bool pf, bool pr);
  /// State index from bumps and the left/front/right sector mean ranges (proximity = mean < that).
  static int state_from_ranges(bool bl, bool bf, bool br, double left, double front, double right,
                               double proximity);

  /// Q(s, a).
  double q(int s, int a) const { return table_[index(s, a)]; }
  /// Q(s, a) ← (1 − α_RL)·Q(s, a) + α_RL·[r + γ·max_a' Q(s', a')]; returns the new value.
  double update(int s, int a, double reward, int s_next);
  /// Samples an action for state s at temperature tau (Boltzmann, min–max normalised, weights 1);
  /// p, when given, receives the kActions probabilities it sampled from.
  int select(int s, double tau, std::mt19937_64& rng, double* p = nullptr) const;
  /// The probabilities select() samples from, for a row of kActions values.
  static void probabilities(const double* row, double tau, double* p);
  /// The action of highest Q in state s (lowest index on ties).
  int greedy(int s) const;

  /// The table, row-major: entry s·kActions + a.
  const std::array<double, kStates * kActions>& table() const { return table_; }
  /// Replaces the table; throws sar::Error unless values has kStates·kActions entries.
  void set_table(const std::vector<double>& values);

 private:
  static int index(int s, int a);

  double alpha_;
  double gamma_;
  std::array<double, kStates * kActions> table_{};
};

}  // namespace sar::learning
