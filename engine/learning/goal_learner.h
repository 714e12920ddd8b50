#pragma once
/// GoalLearner: the learned searcher's Q-function over candidate goals (semi-MDP Q-learning with a
/// neural network), and the victim classifier it reads.
///
/// Q(x) is one network output for a candidate's inputs x (agents/searcher_policy.h lists them).
/// An option — driving to the chosen goal until it is reached, no longer valid, or a victim is
/// found — of k steps earns R = Σ_i γ^i r_i; its target is R + γ^k max over the next decision's
/// candidates of Q (R alone when the option ended the episode). One back-propagation step trains
/// the network on it, then `replay` stored options drawn uniformly, each with its target
/// recomputed from the current network.
///
/// The victim classifier is a logistic regression over a feature's class (one-hot, with a bias):
/// P(a victim lies within the world's radius of this feature). It is trained, in training
/// worlds, on the ground truth of every feature at its first sighting, and is never told which
/// classes predict victims. Plain copyable state.

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/config/config.h"
#include "engine/core/binary_io.h"
#include "engine/learning/mlp.h"

namespace sar::learning {

/// One option to learn from.
struct OptionTransition {
  Eigen::VectorXd chosen;  ///< the chosen candidate's inputs
  double reward = 0.0;     ///< Σ γ^i r_i over the option's steps
  int steps = 0;           ///< k
  Eigen::MatrixXd next;    ///< the next decision's candidates, one column each (none: terminal)
  bool terminal = false;   ///< the option ended the episode: no value follows
};

/// An option's bytes, as checkpoints carry them (the learner's replay, the searcher's option
/// waiting to be learned): [f64] chosen, f64 reward, i32 steps, u64 columns, [f64] next (column
/// by column), u8 terminal.
void write_option(BinaryWriter& out, const OptionTransition& t);
/// Reads write_option's bytes for candidates of `inputs` inputs; fails through `in` (sar::Error
/// "<where>: corrupt ...") for another width, a non-finite number, negative steps or a terminal
/// byte other than 0 or 1.
OptionTransition read_option(BinaryReader& in, int inputs);

class GoalLearner {
 public:
  /// The feature classes the classifier tells apart (world::kFeatureClassCount).
  static constexpr int kClasses = 4;

  /// A network inputs-hidden...-1 with weights from seed; throws sar::Error for bad sizes.
  GoalLearner(const SearcherConfig& config, int inputs, std::uint64_t seed);

  int inputs() const { return network_.inputs(); }
  /// Q of one candidate.
  double q(const Eigen::VectorXd& x);
  /// The target of transition t under the current network.
  double target(const OptionTransition& t);
  /// Trains on t, stores it, then replays. Returns Q(t.chosen) before the update.
  double update(const OptionTransition& t);

  /// P(victim within the radius) of a feature of class c (0-3).
  double victim_probability(int feature_class) const;
  /// One gradient step of the classifier on a feature of class c with label victim_near.
  void learn_victim(int feature_class, bool victim_near);
  /// Classifier weights: bias, then one per class.
  const std::array<double, kClasses + 1>& classifier() const { return classifier_; }

  const Mlp& network() const { return network_; }
  Mlp& network() { return network_; }
  /// Options stored for replay.
  int stored() const { return static_cast<int>(replay_.size()); }

  /// The replay buffer, the classifier and the replay generator, as bytes (checkpoints: the
  /// network goes into the checkpoint's own fields); restore throws sar::Error naming where
  /// when the bytes do not fit this learner.
  std::string save() const;
  void restore(const std::string& bytes, const std::string& where);

 private:
  SearcherConfig config_;
  Mlp network_;
  std::vector<OptionTransition> replay_;
  std::size_t cursor_ = 0;
  std::mt19937_64 rng_;
  std::array<double, kClasses + 1> classifier_{};
  Eigen::VectorXd target_;  // scratch
};

}  // namespace sar::learning
