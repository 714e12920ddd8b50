#include "engine/learning/mlp.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "engine/core/error.h"
#include "engine/core/resource_limits.h"

namespace sar::learning {

std::string describe_layers(const std::vector<int>& layers) {
  std::string s;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    if (i > 0) s += '-';
    s += std::to_string(layers[i]);
  }
  return s;
}

std::int64_t Mlp::parameter_count_for(const std::vector<int>& layers) {
  return network_parameters_for(layers);
}

Mlp::Mlp(std::vector<int> layers, std::uint64_t seed) : layers_(std::move(layers)) {
  const std::int64_t count = parameter_count_for(layers_);
  if (count < 0)
    throw LogicError("network layer sizes " + describe_layers(layers_) +
                     ": need at least an input and an output layer, all sizes positive");
  parameters_.resize(count);
  momentum_ = Eigen::VectorXd::Zero(count);
  gradient_ = Eigen::VectorXd::Zero(count);

  std::mt19937_64 rng(seed);
  Eigen::Index offset = 0;
  for (std::size_t l = 1; l < layers_.size(); ++l) {
    offsets_.push_back(offset);
    const Eigen::Index n = Eigen::Index{layers_[l]} * (layers_[l - 1] + 1);
    const double bound = 1.0 / std::sqrt(static_cast<double>(layers_[l - 1]));
    std::uniform_real_distribution<double> uniform(-bound, bound);
    for (Eigen::Index i = 0; i < n; ++i) parameters_[offset + i] = uniform(rng);
    offset += n;
  }
  for (int size : layers_) activations_.push_back(Eigen::VectorXd::Zero(size));
  for (int size : layers_) deltas_.push_back(Eigen::VectorXd::Zero(size));
}

const Eigen::VectorXd& Mlp::forward(const Eigen::VectorXd& x) {
  assert(x.size() == inputs());
  activations_[0] = x;
  const std::size_t last = layers_.size() - 1;
  for (std::size_t l = 1; l <= last; ++l) {
    const Eigen::Index rows = layers_[l];
    const Eigen::Index cols = layers_[l - 1];
    const double* w = parameters_.data() + weight_offset(l);
    const ConstMatrixMap weights(w, rows, cols);
    const Eigen::Map<const Eigen::VectorXd> bias(w + rows * cols, rows);
    Eigen::VectorXd& a = activations_[l];
    a.noalias() = weights * activations_[l - 1];
    a += bias;
    // Hidden layers squash with the logistic sigmoid; the output stays linear (Q-values).
    if (l < last) a = (1.0 + (-a.array()).exp()).inverse().matrix();
  }
  return activations_[last];
}

void Mlp::backpropagate(const Eigen::VectorXd& target) {
  assert(target.size() == outputs());
  const std::size_t last = layers_.size() - 1;
  // E = mean over the outputs of (y - t)^2, the paper's "mean-squared error" (§II.II): with
  // half the summed square instead, α_NN = 0.3 oversteps a 44-26-8 net (step ≈ 0.3·(‖h‖² + 1) > 2).
  deltas_[last] = (2.0 / static_cast<double>(outputs())) * (activations_[last] - target);
  for (std::size_t l = last; l >= 1; --l) {
    const Eigen::Index rows = layers_[l];
    const Eigen::Index cols = layers_[l - 1];
    const Eigen::Index offset = weight_offset(l);
    MatrixMap grad_w(gradient_.data() + offset, rows, cols);
    grad_w.noalias() = deltas_[l] * activations_[l - 1].transpose();
    gradient_.segment(offset + rows * cols, rows) = deltas_[l];
    if (l == 1) break;
    // δ_{l-1} = (W_lᵀ δ_l) ⊙ σ'(z_{l-1}), with σ' = a (1 − a) for the sigmoid.
    const ConstMatrixMap weights(parameters_.data() + offset, rows, cols);
    const Eigen::VectorXd& a = activations_[l - 1];
    Eigen::VectorXd& d = deltas_[l - 1];
    d.noalias() = weights.transpose() * deltas_[l];
    d.array() *= a.array() * (1.0 - a.array());
  }
}

void Mlp::train(const Eigen::VectorXd& x, const Eigen::VectorXd& target, double learning_rate,
                double momentum) {
  forward(x);
  backpropagate(target);
  momentum_ = momentum * momentum_ - learning_rate * gradient_;
  parameters_ += momentum_;
}

Eigen::VectorXd Mlp::gradient(const Eigen::VectorXd& x, const Eigen::VectorXd& target) {
  forward(x);
  backpropagate(target);
  return gradient_;
}

double Mlp::error(const Eigen::VectorXd& x, const Eigen::VectorXd& target) {
  return (forward(x) - target).squaredNorm() / static_cast<double>(outputs());
}

void Mlp::set_parameters(const Eigen::VectorXd& values) {
  if (values.size() != parameters_.size())
    throw LogicError("network " + describe_layers(layers_) + " has " +
                     std::to_string(parameters_.size()) + " parameters, got " +
                     std::to_string(values.size()));
  parameters_ = values;
}

void Mlp::set_momentum(const Eigen::VectorXd& values) {
  if (values.size() != momentum_.size())
    throw LogicError("network " + describe_layers(layers_) + " has " +
                     std::to_string(momentum_.size()) + " momentum entries, got " +
                     std::to_string(values.size()));
  momentum_ = values;
}

}  // namespace sar::learning
