// The network: gradients against finite differences, training, momentum, initialisation.
#include "engine/learning/mlp.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace sar::learning {
namespace {

Eigen::VectorXd random_vector(int n, std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> uniform(lo, hi);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = uniform(rng);
  return v;
}

/// ‖g − g_fd‖ / max(‖g‖, ‖g_fd‖) with g_fd by central differences of Mlp::error.
double gradient_relative_error(Mlp& net, const Eigen::VectorXd& x, const Eigen::VectorXd& t) {
  const Eigen::VectorXd analytic = net.gradient(x, t);
  const Eigen::VectorXd p = net.parameters();
  Eigen::VectorXd numeric(p.size());
  const double h = 1e-5;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    Eigen::VectorXd q = p;
    q[i] = p[i] + h;
    net.set_parameters(q);
    const double up = net.error(x, t);
    q[i] = p[i] - h;
    net.set_parameters(q);
    const double down = net.error(x, t);
    numeric[i] = (up - down) / (2 * h);
  }
  net.set_parameters(p);
  return (analytic - numeric).norm() / std::max(analytic.norm(), numeric.norm());
}

void expect_gradient_matches_finite_differences(const std::vector<int>& layers) {
  std::mt19937_64 rng(11);
  Mlp net(layers, 3);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd x = random_vector(layers.front(), rng, 0.0, 1.0);
    const Eigen::VectorXd t = random_vector(layers.back(), rng, -1.0, 1.0);
    EXPECT_LT(gradient_relative_error(net, x, t), 1e-6) << "trial " << trial;
  }
}

TEST(Mlp, GradientMatchesCentralFiniteDifferencesForThePaperNetwork) {
  expect_gradient_matches_finite_differences({44, 26, 8});
}

TEST(Mlp, GradientMatchesCentralFiniteDifferencesForADeeperNetwork) {
  expect_gradient_matches_finite_differences({9, 12, 7, 5, 3});
}

TEST(Mlp, HasTheParameterCountOfItsLayers) {
  const Mlp net({44, 26, 8}, 1);
  EXPECT_EQ(net.parameter_count(), 45 * 26 + 27 * 8);
  EXPECT_EQ(Mlp::parameter_count_for({44, 26, 8}), 1386);
  EXPECT_EQ(Mlp::parameter_count_for({44, 0, 8}), -1);
  EXPECT_EQ(net.momentum().size(), net.parameter_count());
  EXPECT_EQ(net.momentum().squaredNorm(), 0.0);
  EXPECT_EQ(describe_layers(net.layers()), "44-26-8");
}

TEST(Mlp, AParameterCountBeyond64BitsIsNoNetwork) {
  // A checkpoint file can claim such layers (tests/fuzz/regressions/checkpoint); UBSan caught the
  // signed overflow this used to be.
  constexpr int kHuge = std::numeric_limits<int>::max();
  EXPECT_EQ(Mlp::parameter_count_for({kHuge, kHuge, kHuge}), (std::int64_t{kHuge} + 1) * kHuge * 2);
  EXPECT_EQ(Mlp::parameter_count_for({kHuge, kHuge, kHuge, kHuge}), -1);
}

TEST(Mlp, InitialisationIsDeterministicAndBoundedByFanIn) {
  const Mlp a({44, 26, 8}, 42);
  const Mlp b({44, 26, 8}, 42);
  const Mlp c({44, 26, 8}, 43);
  EXPECT_EQ(a.parameters(), b.parameters());
  EXPECT_NE(a.parameters(), c.parameters());
  const Eigen::VectorXd& p = a.parameters();
  const Eigen::Index first = 45 * 26;
  EXPECT_LE(p.head(first).cwiseAbs().maxCoeff(), 1.0 / std::sqrt(44.0));
  EXPECT_LE(p.tail(27 * 8).cwiseAbs().maxCoeff(), 1.0 / std::sqrt(26.0));
  EXPECT_GT(p.tail(27 * 8).cwiseAbs().maxCoeff(), 1.0 / std::sqrt(44.0));
}

TEST(Mlp, ForwardComputesSigmoidHiddenAndLinearOutput) {
  Mlp net({2, 2, 1}, 0);
  // Layout: W1 (2x2 column-major), b1, W2 (1x2), b2.
  Eigen::VectorXd p(9);
  p << 0.5, -1.0, 2.0, 0.25, 0.1, -0.2, 1.5, -3.0, 0.7;
  net.set_parameters(p);
  Eigen::VectorXd x(2);
  x << 0.3, -0.6;
  const double z0 = 0.5 * 0.3 + 2.0 * -0.6 + 0.1;
  const double z1 = -1.0 * 0.3 + 0.25 * -0.6 - 0.2;
  auto sigmoid = [](double z) { return 1.0 / (1.0 + std::exp(-z)); };
  EXPECT_NEAR(net.forward(x)[0], 1.5 * sigmoid(z0) - 3.0 * sigmoid(z1) + 0.7, 1e-15);
}

TEST(Mlp, ForwardReusesItsOutputBuffer) {
  Mlp net({4, 3, 2}, 5);
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(4, 0.2);
  const double* first = net.forward(x).data();
  EXPECT_EQ(net.forward(2 * x).data(), first);
}

TEST(Mlp, TrainingReducesTheErrorOnAFixedTarget) {
  std::mt19937_64 rng(2);
  Mlp net({44, 26, 8}, 9);
  const Eigen::VectorXd x = random_vector(44, rng, 0.0, 1.0);
  const Eigen::VectorXd t = random_vector(8, rng, -1.0, 1.0);
  const double before = net.error(x, t);
  for (int i = 0; i < 50; ++i) net.train(x, t, 0.3, 0.1);
  EXPECT_LT(net.error(x, t), 1e-6 * before);
}

TEST(Mlp, MomentumIsAppliedAsSpecifiedOverTwoSteps) {
  std::mt19937_64 rng(4);
  Mlp net({5, 4, 3}, 8);
  const Eigen::VectorXd x = random_vector(5, rng, 0.0, 1.0);
  const Eigen::VectorXd t = random_vector(3, rng, -1.0, 1.0);
  const double lr = 0.3;
  const double mu = 0.1;

  const Eigen::VectorXd p0 = net.parameters();
  const Eigen::VectorXd g1 = net.gradient(x, t);
  net.train(x, t, lr, mu);
  const Eigen::VectorXd d1 = -lr * g1;  // the buffer starts at zero
  EXPECT_LT((net.momentum() - d1).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((net.parameters() - (p0 + d1)).cwiseAbs().maxCoeff(), 1e-15);

  const Eigen::VectorXd p1 = net.parameters();
  const Eigen::VectorXd g2 = net.gradient(x, t);
  net.train(x, t, lr, mu);
  const Eigen::VectorXd d2 = -lr * g2 + mu * d1;
  EXPECT_LT((net.momentum() - d2).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((net.parameters() - (p1 + d2)).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Mlp, ACopyTrainsIndependently) {
  Mlp a({3, 4, 2}, 1);
  Mlp b = a;
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(3, 0.5);
  const Eigen::VectorXd t = Eigen::VectorXd::Constant(2, 1.0);
  a.train(x, t, 0.3, 0.1);
  EXPECT_NE(a.parameters(), b.parameters());
  b.train(x, t, 0.3, 0.1);
  EXPECT_EQ(a.parameters(), b.parameters());
  EXPECT_EQ(a.forward(x), b.forward(x));
}

TEST(Mlp, RejectsBadLayerSizesAndParameterLengths) {
  EXPECT_THROW(Mlp({44}, 0), LogicError);
  EXPECT_THROW(Mlp({44, 0, 8}, 0), LogicError);
  Mlp net({3, 2, 1}, 0);
  EXPECT_THROW(net.set_parameters(Eigen::VectorXd::Zero(5)), LogicError);
  EXPECT_THROW(net.set_momentum(Eigen::VectorXd::Zero(12)), LogicError);
}

}  // namespace
}  // namespace sar::learning
