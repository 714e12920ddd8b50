#pragma once
/// ReplayBuffer: the transitions a Q-learner has seen, replayed to it in random order (Lin 1992,
/// the experience replay of DQN). Not in the paper: its agent learns from each transition once, in
/// the order it happens, and we measured that this cannot learn "forward is safe in open space"
/// from 1000 steps (docs/architecture.md §11; learning.replay: 0 gives the paper's update).

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sar::learning {

/// The buffer's whole state, for checkpoints: transitions in slot order, the next slot to
/// overwrite and the sampling generator.
struct ReplayState {
  std::vector<double> states;       ///< size × inputs, transition after transition
  std::vector<double> next_states;  ///< size × inputs
  std::vector<int> actions;         ///< size
  std::vector<double> rewards;      ///< size
  std::vector<double> victims;      ///< size; NaN = no victim target
  std::uint64_t cursor = 0;         ///< slot the next transition goes to once the buffer is full
  std::string rng_state;            ///< the sampling generator (rng_state())
};

/// A ring of at most `capacity` transitions (s, a, r, s', victim target); the oldest is
/// overwritten first. Sampling is uniform, from its own generator, so replay never changes the
/// action-selection random stream.
class ReplayBuffer {
 public:
  /// Transitions of `inputs`-long states; capacity 0 keeps nothing.
  ReplayBuffer(int inputs, int capacity, std::uint64_t seed);

  /// Stores a transition (copying the states).
  void add(const Eigen::VectorXd& s, int action, double reward, const Eigen::VectorXd& s_next,
           std::optional<double> victim_target);
  /// Index of a uniformly drawn stored transition; the buffer must not be empty.
  int sample();

  /// Transitions stored.
  int size() const { return static_cast<int>(actions_.size()); }
  int capacity() const { return capacity_; }
  int inputs() const { return inputs_; }

  /// Transition i's state, action, reward, next state and victim target.
  Eigen::Map<const Eigen::VectorXd> state(int i) const { return row(states_, i); }
  Eigen::Map<const Eigen::VectorXd> next_state(int i) const { return row(next_states_, i); }
  int action(int i) const { return actions_[static_cast<std::size_t>(i)]; }
  double reward(int i) const { return rewards_[static_cast<std::size_t>(i)]; }
  std::optional<double> victim_target(int i) const;

  /// The whole state, and back; restore throws sar::Error when it does not fit this buffer
  /// (another state length, more transitions than the capacity, ragged arrays, a bad generator).
  ReplayState save() const;
  void restore(const ReplayState& state);

 private:
  Eigen::Map<const Eigen::VectorXd> row(const std::vector<double>& v, int i) const {
    return {v.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(inputs_), inputs_};
  }

  int inputs_;
  int capacity_;
  std::vector<double> states_, next_states_, rewards_, victims_;
  std::vector<int> actions_;
  std::uint64_t cursor_ = 0;
  std::mt19937_64 rng_;
};

}  // namespace sar::learning
