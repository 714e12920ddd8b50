// The tabular collision-avoidance learner: state bits, eq. 2, selection, learning a toy task.
#include "engine/learning/tabular_q.h"

#include <array>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/learning/boltzmann.h"

namespace sar::learning {
namespace {

TEST(TabularQ, StateIndexPutsEachFlagInItsOwnBit) {
  EXPECT_EQ(TabularQ::state_index(false, false, false, false, false, false), 0);
  EXPECT_EQ(TabularQ::state_index(true, false, false, false, false, false), 1);
  EXPECT_EQ(TabularQ::state_index(false, true, false, false, false, false), 2);
  EXPECT_EQ(TabularQ::state_index(false, false, true, false, false, false), 4);
  EXPECT_EQ(TabularQ::state_index(false, false, false, true, false, false), 8);
  EXPECT_EQ(TabularQ::state_index(false, false, false, false, true, false), 16);
  EXPECT_EQ(TabularQ::state_index(false, false, false, false, false, true), 32);
  EXPECT_EQ(TabularQ::state_index(true, true, true, true, true, true), 63);
}

TEST(TabularQ, ProximityMeansASectorMeanBelowTheThreshold) {
  EXPECT_EQ(TabularQ::state_from_ranges(false, false, false, 2.4, 2.5, 3.0, 2.5), 8);
  EXPECT_EQ(TabularQ::state_from_ranges(false, true, false, 5.0, 0.3, 2.49, 2.5), 2 | 16 | 32);
}

TEST(TabularQ, StartsAtZero) {
  const TabularQ learner;
  for (double v : learner.table()) EXPECT_EQ(v, 0.0);
}

TEST(TabularQ, UpdateFollowsEquationTwo) {
  TabularQ learner;
  std::vector<double> table(TabularQ::kStates * TabularQ::kActions, 0.0);
  table[5 * 3 + TabularQ::kForward] = 0.4;
  table[9 * 3 + 0] = 0.2;
  table[9 * 3 + 2] = 0.6;
  learner.set_table(table);
  EXPECT_DOUBLE_EQ(learner.update(5, TabularQ::kForward, 1.0, 9), 0.469);
  EXPECT_DOUBLE_EQ(learner.q(5, TabularQ::kForward), 0.469);
  EXPECT_EQ(learner.q(5, TabularQ::kTurnLeft), 0.0);
}

TEST(TabularQ, SelectIsTheBoltzmannRuleWithUnitWeights) {
  TabularQ learner;
  std::vector<double> table(TabularQ::kStates * TabularQ::kActions, 0.0);
  table[7 * 3 + 0] = -1.0;
  table[7 * 3 + 1] = 0.5;
  table[7 * 3 + 2] = 2.0;
  learner.set_table(table);
  std::mt19937_64 a(8);
  std::mt19937_64 b(8);
  const double weights[3] = {1, 1, 1};
  for (int i = 0; i < 500; ++i)
    ASSERT_EQ(learner.select(7, 0.4, a), boltzmann_select(&table[7 * 3], weights, 3, 0.4, b));
}

TEST(TabularQ, LearnsToGoForwardWhenClearAndToTurnWhenBlocked) {
  // Toy world: forward pays +1 when the front is clear and −1 (a bump) when it is not; turns pay
  // −0.1 and swap between the clear and the blocked heading.
  const int clear = TabularQ::state_index(false, false, false, false, false, false);
  const int blocked = TabularQ::state_index(false, false, false, false, true, false);
  TabularQ learner;
  std::mt19937_64 rng(12);
  const TauSchedule tau(0.8, 0.01, 3000);
  int s = clear;
  for (long step = 0; step < 3000; ++step) {
    const int a = learner.select(s, tau.at(step), rng);
    double r = -0.1;
    int next = s == clear ? blocked : clear;
    if (a == TabularQ::kForward) {
      r = s == clear ? 1.0 : -1.0;
      next = s;
    }
    learner.update(s, a, r, next);
    s = next;
  }
  EXPECT_EQ(learner.greedy(clear), TabularQ::kForward);
  EXPECT_NE(learner.greedy(blocked), TabularQ::kForward);
}

TEST(TabularQ, SetTableRejectsTheWrongSize) {
  TabularQ learner;
  EXPECT_THROW(learner.set_table(std::vector<double>(10, 0.0)), Error);
}

}  // namespace
}  // namespace sar::learning
