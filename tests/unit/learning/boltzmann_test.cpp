// Boltzmann selection (eq. 1 as docs/architecture.md §8 gives it) and the temperature schedule.
#include "engine/learning/boltzmann.h"

#include <array>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace sar::learning {
namespace {

constexpr std::array<double, 7> kPaperWeights = {3, 1, 1, 1, 1, 1, 1};

TEST(Boltzmann, ProbabilitiesMatchEquationOneOnAHandExample) {
  const double q[3] = {0.2, 1.0, 0.6};  // normalised: 0, 1, 0.5
  const double w[3] = {3, 1, 1};
  double p[3];
  boltzmann_probabilities(q, w, 3, 0.5, p);
  const double u[3] = {3 * std::exp(0.0), std::exp(2.0), std::exp(1.0)};
  const double total = u[0] + u[1] + u[2];
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(p[a], u[a] / total, 1e-15) << a;
}

TEST(Boltzmann, DependsOnlyOnTheNormalisedQValues) {
  const double q[4] = {-2.0, 0.5, 3.0, 1.0};
  const double shifted[4] = {-15.0, 10.0, 35.0, 15.0};  // 10 q + 5
  const double w[4] = {3, 1, 1, 1};
  double p[4];
  double r[4];
  boltzmann_probabilities(q, w, 4, 0.3, p);
  boltzmann_probabilities(shifted, w, 4, 0.3, r);
  for (int a = 0; a < 4; ++a) EXPECT_NEAR(p[a], r[a], 1e-15) << a;
}

TEST(Boltzmann, SmallTauPicksTheArgmax) {
  const double q[7] = {0.1, 0.3, -0.2, 0.9, 0.5, 0.89, 0.0};
  double p[7];
  for (double tau : {1e-5, 1e-9, 1e-300, std::numeric_limits<double>::denorm_min()}) {
    boltzmann_probabilities(q, kPaperWeights.data(), 7, tau, p);
    for (int a = 0; a < 7; ++a) EXPECT_EQ(p[a], a == 3 ? 1.0 : 0.0) << "tau " << tau << " a " << a;
  }
  std::mt19937_64 rng(1);
  for (int i = 0; i < 1000; ++i)
    EXPECT_EQ(boltzmann_select(q, kPaperWeights.data(), 7, 1e-6, rng), 3);
}

TEST(Boltzmann, EqualQAtTauOneGivesProbabilitiesProportionalToTheWeights) {
  const double q[7] = {0.37, 0.37, 0.37, 0.37, 0.37, 0.37, 0.37};
  double p[7];
  boltzmann_probabilities(q, kPaperWeights.data(), 7, 1.0, p);
  EXPECT_NEAR(p[0], 3.0 / 9.0, 1e-15);
  for (int a = 1; a < 7; ++a) EXPECT_NEAR(p[a], 1.0 / 9.0, 1e-15) << a;
}

TEST(Boltzmann, ZeroWeightActionsAreNeverChosen) {
  const double q[3] = {5.0, 0.0, 1.0};
  const double w[3] = {0.0, 1.0, 1.0};
  double p[3];
  boltzmann_probabilities(q, w, 3, 1e-9, p);
  EXPECT_EQ(p[0], 0.0);
  EXPECT_EQ(p[2], 1.0);
  std::mt19937_64 rng(3);
  for (int i = 0; i < 1000; ++i) EXPECT_NE(boltzmann_select(q, w, 3, 0.5, rng), 0);
}

TEST(Boltzmann, SampledFrequenciesMatchTheProbabilitiesWithinFourStandardErrors) {
  const double q[7] = {0.4, -0.1, 0.25, 0.8, 0.1, 0.6, 0.3};
  double p[7];
  boltzmann_probabilities(q, kPaperWeights.data(), 7, 0.3, p);
  std::mt19937_64 rng(2024);
  const int draws = 200000;
  std::array<int, 7> counts{};
  for (int i = 0; i < draws; ++i) ++counts[boltzmann_select(q, kPaperWeights.data(), 7, 0.3, rng)];
  for (int a = 0; a < 7; ++a) {
    const double se = std::sqrt(p[a] * (1 - p[a]) / draws);
    EXPECT_NEAR(static_cast<double>(counts[a]) / draws, p[a], 4 * se) << "action " << a;
  }
}

TEST(Boltzmann, SelectionIsDeterministicPerSeed) {
  const double q[7] = {0.4, -0.1, 0.25, 0.8, 0.1, 0.6, 0.3};
  std::mt19937_64 a(77);
  std::mt19937_64 b(77);
  for (int i = 0; i < 1000; ++i)
    ASSERT_EQ(boltzmann_select(q, kPaperWeights.data(), 7, 0.5, a),
              boltzmann_select(q, kPaperWeights.data(), 7, 0.5, b));
  EXPECT_EQ(a(), b());  // one draw per selection on both sides
}

TEST(Boltzmann, NonFiniteQValuesAreARuntimeFailure) {
  const double q[3] = {0.0, std::numeric_limits<double>::quiet_NaN(), 1.0};
  const double w[3] = {1, 1, 1};
  double p[3];
  EXPECT_THROW(boltzmann_probabilities(q, w, 3, 0.5, p), RuntimeFailure);
}

TEST(TauSchedule, StartsAtTauMaxAndEndsAtTauMinOnTheLastTrainingStep) {
  const TauSchedule schedule(0.8, 0.01, 1001);
  EXPECT_EQ(schedule.at(0), 0.8);
  EXPECT_EQ(schedule.at(1000), 0.01);
  EXPECT_EQ(schedule.at(5000), 0.01);
  EXPECT_EQ(schedule.at(-3), 0.8);
}

TEST(TauSchedule, DecaysLinearly) {
  const TauSchedule schedule(0.8, 0.01, 1001);
  EXPECT_NEAR(schedule.at(500), 0.405, 1e-15);
  EXPECT_NEAR(schedule.at(250), 0.8 - 0.25 * 0.79, 1e-15);
  EXPECT_GT(schedule.at(999), schedule.at(1000));
}

TEST(TauSchedule, IsConstantWithoutTrainingStepsOrForARandomWalk) {
  EXPECT_EQ(TauSchedule(0.8, 0.01, 0).at(0), 0.01);
  const TauSchedule walk(1.0, 1.0, 1000);
  EXPECT_EQ(walk.at(0), 1.0);
  EXPECT_EQ(walk.at(600), 1.0);
}

TEST(TauSchedule, RejectsANonPositiveOrInvertedRange) {
  EXPECT_THROW(TauSchedule(0.8, 0.0, 10), LogicError);
  EXPECT_THROW(TauSchedule(0.01, 0.8, 10), LogicError);
}

}  // namespace
}  // namespace sar::learning
