#pragma once
/// Mlp: a fully connected feed-forward network (sigmoid hidden layers, linear output) trained by
/// back-propagation with classic momentum; the Q-function approximator of paper §II.II.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sar::learning {

/// A multilayer perceptron over layer sizes such as {44, 26, 8} (input first, output last).
///
/// All parameters live in one flat vector, layer after layer, each layer as its weight matrix
/// (outputs x inputs, column-major) followed by its bias vector. The momentum buffer (the previous
/// update Δw) has the same layout. Copying an Mlp copies its whole state.
class Mlp {
 public:
  /// Builds the network with weights and biases drawn uniformly from ±1/sqrt(fan_in) by a
  /// std::mt19937_64 seeded with seed; throws sar::Error unless there are >= 2 positive sizes.
  Mlp(std::vector<int> layers, std::uint64_t seed);

  /// Layer sizes, input first.
  const std::vector<int>& layers() const { return layers_; }
  /// Size of the input layer.
  int inputs() const { return layers_.front(); }
  /// Size of the output layer.
  int outputs() const { return layers_.back(); }
  /// Number of weights and biases, the length of parameters() and momentum().
  Eigen::Index parameter_count() const { return parameters_.size(); }
  /// Parameter count of a network with these layer sizes (-1 if a size is not positive or the
  /// count overflows 64 bits).
  static std::int64_t parameter_count_for(const std::vector<int>& layers);

  /// Output for input x; the reference stays valid (and is overwritten) until the next call.
  const Eigen::VectorXd& forward(const Eigen::VectorXd& x);
  /// One back-propagation step on E = mean((y − t)²): Δw ← −learning_rate·∂E/∂w + momentum·Δw, w +=
  /// Δw.
  void train(const Eigen::VectorXd& x, const Eigen::VectorXd& target, double learning_rate,
             double momentum);
  /// ∂E/∂w for E = mean((forward(x) − target)²), flat, in the layout of parameters().
  Eigen::VectorXd gradient(const Eigen::VectorXd& x, const Eigen::VectorXd& target);
  /// E = mean((forward(x) − target)²).
  double error(const Eigen::VectorXd& x, const Eigen::VectorXd& target);

  /// All weights and biases, flat.
  const Eigen::VectorXd& parameters() const { return parameters_; }
  /// Replaces all weights and biases; throws sar::Error when the length differs.
  void set_parameters(const Eigen::VectorXd& values);
  /// The momentum buffer (the last update Δw), flat.
  const Eigen::VectorXd& momentum() const { return momentum_; }
  /// Replaces the momentum buffer; throws sar::Error when the length differs.
  void set_momentum(const Eigen::VectorXd& values);

 private:
  using MatrixMap = Eigen::Map<Eigen::MatrixXd>;
  using ConstMatrixMap = Eigen::Map<const Eigen::MatrixXd>;

  /// Fills gradient_ from the activations cached by the last forward() and the target.
  void backpropagate(const Eigen::VectorXd& target);
  /// Start of layer l's weights in parameters_ (l = 1 .. layers - 1); its bias follows them.
  Eigen::Index weight_offset(std::size_t l) const { return offsets_[l - 1]; }

  std::vector<int> layers_;
  std::vector<Eigen::Index> offsets_;  ///< start of each layer's weights in parameters_
  Eigen::VectorXd parameters_;
  Eigen::VectorXd momentum_;
  Eigen::VectorXd gradient_;                  ///< scratch for train()
  std::vector<Eigen::VectorXd> activations_;  ///< a_0 = input, ..., a_L = output
  std::vector<Eigen::VectorXd> deltas_;       ///< ∂E/∂z per layer (index 0 unused)
};

/// Layer sizes as written in messages: "44-26-8".
std::string describe_layers(const std::vector<int>& layers);

}  // namespace sar::learning
