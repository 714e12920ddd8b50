#include "engine/learning/replay_buffer.h"

#include <cassert>
#include <cmath>
#include <limits>

#include "engine/core/error.h"
#include "engine/learning/checkpoint.h"

namespace sar::learning {

ReplayBuffer::ReplayBuffer(int inputs, int capacity, std::uint64_t seed)
    : inputs_(inputs), capacity_(capacity), rng_(seed) {
  assert(inputs > 0 && capacity >= 0);
}

void ReplayBuffer::add(const Eigen::VectorXd& s, int action, double reward,
                       const Eigen::VectorXd& s_next, std::optional<double> victim_target) {
  assert(s.size() == inputs_ && s_next.size() == inputs_);
  if (capacity_ == 0) return;
  const double victim = victim_target.value_or(std::numeric_limits<double>::quiet_NaN());
  const auto n = static_cast<std::size_t>(inputs_);
  if (size() < capacity_) {
    states_.insert(states_.end(), s.data(), s.data() + n);
    next_states_.insert(next_states_.end(), s_next.data(), s_next.data() + n);
    actions_.push_back(action);
    rewards_.push_back(reward);
    victims_.push_back(victim);
    return;
  }
  const auto slot = static_cast<std::size_t>(cursor_);
  std::copy(s.data(), s.data() + n, states_.begin() + static_cast<std::ptrdiff_t>(slot * n));
  std::copy(s_next.data(), s_next.data() + n,
            next_states_.begin() + static_cast<std::ptrdiff_t>(slot * n));
  actions_[slot] = action;
  rewards_[slot] = reward;
  victims_[slot] = victim;
  cursor_ = (cursor_ + 1) % static_cast<std::uint64_t>(capacity_);
}

int ReplayBuffer::sample() {
  assert(size() > 0);
  // Modulo bias is below size / 2^64: nothing a test could see.
  return static_cast<int>(rng_() % static_cast<std::uint64_t>(size()));
}

std::optional<double> ReplayBuffer::victim_target(int i) const {
  const double v = victims_[static_cast<std::size_t>(i)];
  if (std::isnan(v)) return std::nullopt;
  return v;
}

ReplayState ReplayBuffer::save() const {
  return {states_, next_states_, actions_, rewards_, victims_, cursor_, rng_state(rng_)};
}

void ReplayBuffer::restore(const ReplayState& s) {
  const std::size_t n = s.actions.size();
  const auto width = static_cast<std::size_t>(inputs_);
  if (n > static_cast<std::size_t>(capacity_))
    throw InputError(std::to_string(n) +
                     " replay transitions, more than learning.replay_capacity (" +
                     std::to_string(capacity_) + ")");
  if (s.states.size() != n * width || s.next_states.size() != n * width || s.rewards.size() != n ||
      s.victims.size() != n)
    throw InputError("the replay buffer's arrays do not hold " + std::to_string(n) +
                     " transitions of " + std::to_string(inputs_) + " inputs");
  if (n > 0 && s.cursor >= n) throw InputError("the replay cursor is past the stored transitions");
  std::mt19937_64 rng;
  if (!s.rng_state.empty()) restore_rng(s.rng_state, rng, "the replay buffer");
  states_ = s.states;
  next_states_ = s.next_states;
  actions_ = s.actions;
  rewards_ = s.rewards;
  victims_ = s.victims;
  // A buffer that was full under a larger capacity would need reordering; one that is not full
  // keeps appending, and the cursor only matters once it is.
  cursor_ = n == static_cast<std::size_t>(capacity_) ? s.cursor : 0;
  rng_ = rng;
}

}  // namespace sar::learning
