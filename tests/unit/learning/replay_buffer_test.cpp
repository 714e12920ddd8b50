// ReplayBuffer: a ring of the newest transitions, uniform sampling from its own generator, and
// its checkpoint state (save / restore, and what restore refuses).
#include "engine/learning/replay_buffer.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace sar::learning {
namespace {

TEST(ReplayBuffer, KeepsTheNewestTransitionsAndSamplesAllOfThem) {
  ReplayBuffer buffer(2, 3, 1);
  for (int i = 0; i < 5; ++i)
    buffer.add(Eigen::Vector2d(i, 0), i, 0.1 * i, Eigen::Vector2d(0, i),
               i % 2 ? std::optional<double>(1.0) : std::nullopt);
  ASSERT_EQ(buffer.size(), 3);
  std::vector<int> actions;
  for (int i = 0; i < 3; ++i) actions.push_back(buffer.action(i));
  std::sort(actions.begin(), actions.end());
  EXPECT_EQ(actions, (std::vector<int>{2, 3, 4}));  // 0 and 1, the oldest, were overwritten
  for (int i = 0; i < 3; ++i) {
    const int a = buffer.action(i);
    EXPECT_EQ(buffer.state(i)[0], a);
    EXPECT_EQ(buffer.next_state(i)[1], a);
    EXPECT_DOUBLE_EQ(buffer.reward(i), 0.1 * a);
    EXPECT_EQ(buffer.victim_target(i).has_value(), a % 2 == 1);
  }
  std::vector<int> seen(3, 0);
  for (int k = 0; k < 300; ++k) ++seen[static_cast<std::size_t>(buffer.sample())];
  for (int n : seen) EXPECT_GT(n, 60) << "uniform sampling: about 100 each";
}

TEST(ReplayBuffer, SaveAndRestoreContinueIdentically) {
  ReplayBuffer a(2, 4, 3);
  for (int i = 0; i < 6; ++i)
    a.add(Eigen::Vector2d(i, i), i, i, Eigen::Vector2d(i, -i), std::nullopt);
  ReplayBuffer b(2, 4, 99);
  b.restore(a.save());
  for (int k = 0; k < 10; ++k) EXPECT_EQ(a.sample(), b.sample());
  a.add(Eigen::Vector2d(7, 7), 7, 7, Eigen::Vector2d(7, 7), 1.0);
  b.add(Eigen::Vector2d(7, 7), 7, 7, Eigen::Vector2d(7, 7), 1.0);
  EXPECT_EQ(a.save().actions, b.save().actions);
  ReplayBuffer small(2, 2, 1);
  EXPECT_THROW(small.restore(a.save()), Error);  // 4 transitions do not fit in 2
  ReplayBuffer wide(3, 4, 1);
  EXPECT_THROW(wide.restore(a.save()), Error);  // states of 2 inputs, not 3
}

TEST(ReplayBuffer, CapacityZeroKeepsNothing) {
  ReplayBuffer buffer(2, 0, 1);
  buffer.add(Eigen::Vector2d(1, 2), 3, 1.0, Eigen::Vector2d(3, 4), 0.5);
  EXPECT_EQ(buffer.size(), 0);
  EXPECT_EQ(buffer.capacity(), 0);
  EXPECT_TRUE(buffer.save().actions.empty());
}

TEST(ReplayBuffer, StoresCopiesOfTheStatesAndTheVictimTargetOrItsAbsence) {
  ReplayBuffer buffer(3, 4, 1);
  Eigen::Vector3d s(1, 2, 3), next(4, 5, 6);
  buffer.add(s, 2, -0.5, next, 0.75);
  buffer.add(next, 1, 0.25, s, std::nullopt);
  s.setZero();  // the buffer holds its own copy
  next.setZero();
  ASSERT_EQ(buffer.size(), 2);
  EXPECT_EQ(buffer.state(0), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(buffer.next_state(0), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(buffer.action(0), 2);
  EXPECT_EQ(buffer.reward(0), -0.5);
  EXPECT_EQ(buffer.victim_target(0), std::optional<double>(0.75));
  EXPECT_EQ(buffer.state(1), Eigen::Vector3d(4, 5, 6));
  EXPECT_FALSE(buffer.victim_target(1).has_value());
}

TEST(ReplayBuffer, OverwritesTheOldestSlotFirstInOrder) {
  ReplayBuffer buffer(1, 3, 1);
  for (int i = 0; i < 7; ++i)
    buffer.add(Eigen::VectorXd::Constant(1, i), i, 0, Eigen::VectorXd::Constant(1, i),
               std::nullopt);
  // 0 1 2, then 3 over 0, 4 over 1, 5 over 2, 6 over 3.
  EXPECT_EQ(buffer.save().actions, (std::vector<int>{6, 4, 5}));
  EXPECT_EQ(buffer.save().cursor, 1u);
}

TEST(ReplayBuffer, TheSameSeedDrawsTheSameIndicesAndAnotherSeedOthers) {
  auto draws = [](std::uint64_t seed) {
    ReplayBuffer buffer(1, 50, seed);
    for (int i = 0; i < 50; ++i)
      buffer.add(Eigen::VectorXd::Zero(1), 0, 0, Eigen::VectorXd::Zero(1), std::nullopt);
    std::vector<int> out;
    for (int k = 0; k < 20; ++k) out.push_back(buffer.sample());
    return out;
  };
  EXPECT_EQ(draws(7), draws(7));
  EXPECT_NE(draws(7), draws(8));
  for (const int i : draws(9)) {
    EXPECT_GE(i, 0);
    EXPECT_LT(i, 50);
  }
}

/// A saved state of n one-input transitions with actions 0..n-1.
ReplayState state_of(int n, int capacity) {
  ReplayBuffer buffer(1, capacity, 1);
  for (int i = 0; i < n; ++i)
    buffer.add(Eigen::VectorXd::Constant(1, i), i, i, Eigen::VectorXd::Constant(1, -i),
               i % 2 ? std::optional<double>(0.5) : std::nullopt);
  return buffer.save();
}

TEST(ReplayBuffer, RestoreRefusesRaggedArraysABadCursorAndABadGenerator) {
  ReplayBuffer buffer(1, 4, 1);
  ReplayState ragged = state_of(3, 4);
  ragged.rewards.pop_back();
  EXPECT_THROW(buffer.restore(ragged), Error);
  ReplayState short_next = state_of(3, 4);
  short_next.next_states.pop_back();
  EXPECT_THROW(buffer.restore(short_next), Error);
  ReplayState no_victims = state_of(3, 4);
  no_victims.victims.clear();
  EXPECT_THROW(buffer.restore(no_victims), Error);
  ReplayState cursor = state_of(3, 4);
  cursor.cursor = 3;
  EXPECT_THROW(buffer.restore(cursor), Error);
  ReplayState rng = state_of(3, 4);
  rng.rng_state = "not a generator";
  EXPECT_THROW(buffer.restore(rng), Error);
  // Nothing of a refused state was taken.
  EXPECT_EQ(buffer.size(), 0);
  buffer.restore(state_of(3, 4));
  EXPECT_EQ(buffer.size(), 3);
  EXPECT_EQ(buffer.victim_target(1), std::optional<double>(0.5));
  EXPECT_FALSE(buffer.victim_target(2).has_value());
}

TEST(ReplayBuffer, ARestoredBufferThatIsNotFullKeepsAppending) {
  // Saved full under capacity 3 (cursor 1), restored into capacity 5: two more slots to fill,
  // then the overwriting starts at slot 0.
  ReplayState full = state_of(4, 3);
  ASSERT_EQ(full.cursor, 1u);
  ReplayBuffer bigger(1, 5, 1);
  bigger.restore(full);
  for (int i = 10; i < 13; ++i)
    bigger.add(Eigen::VectorXd::Constant(1, i), i, 0, Eigen::VectorXd::Zero(1), std::nullopt);
  EXPECT_EQ(bigger.save().actions, (std::vector<int>{12, 1, 2, 10, 11}));
}

}  // namespace
}  // namespace sar::learning
