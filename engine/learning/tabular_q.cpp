#include "engine/learning/tabular_q.h"

#include <algorithm>
#include <cassert>
#include <string>

#include "engine/core/error.h"
#include "engine/learning/boltzmann.h"

namespace sar::learning {

TabularQ::TabularQ(const LearningConfig& config) : alpha_(config.alpha_rl), gamma_(config.gamma) {}

int TabularQ::state_index(bool bl, bool bf, bool br, bool pl, bool pf, bool pr) {
  return int{bl} | int{bf} << 1 | int{br} << 2 | int{pl} << 3 | int{pf} << 4 | int{pr} << 5;
}

int TabularQ::state_from_ranges(bool bl, bool bf, bool br, double left, double front, double right,
                                double proximity) {
  return state_index(bl, bf, br, left < proximity, front < proximity, right < proximity);
}

int TabularQ::index(int s, int a) {
  assert(s >= 0 && s < kStates && a >= 0 && a < kActions);
  return s * kActions + a;
}

double TabularQ::update(int s, int a, double reward, int s_next) {
  const double* next = table_.data() + index(s_next, 0);
  const double max_next = *std::max_element(next, next + kActions);
  double& value = table_[index(s, a)];
  value = (1.0 - alpha_) * value + alpha_ * (reward + gamma_ * max_next);
  return value;
}

namespace {
constexpr double kWeights[TabularQ::kActions] = {1.0, 1.0, 1.0};
}  // namespace

int TabularQ::select(int s, double tau, std::mt19937_64& rng, double* p) const {
  return boltzmann_select(table_.data() + index(s, 0), kWeights, kActions, tau, rng, p);
}

void TabularQ::probabilities(const double* row, double tau, double* p) {
  boltzmann_probabilities(row, kWeights, kActions, tau, p);
}

int TabularQ::greedy(int s) const {
  const double* row = table_.data() + index(s, 0);
  return static_cast<int>(std::max_element(row, row + kActions) - row);
}

void TabularQ::set_table(const std::vector<double>& values) {
  if (values.size() != table_.size())
    throw InputError("tabular Q: the table has " + std::to_string(table_.size()) +
                     " entries, got " + std::to_string(values.size()));
  std::copy(values.begin(), values.end(), table_.begin());
}

}  // namespace sar::learning
