// StageClock: exclusive accounting (a nested stage is not also charged to the outer one), time
// outside every scope going to Other, install/uninstall per thread, and stage names.
#include "engine/core/stage_clock.h"

#include <chrono>
#include <cstdint>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace sar {
namespace {

/// Busy-waits at least ms milliseconds (a sleep may be charged the same, but spins are exact
/// enough for lower bounds; no upper bound on wall time is ever asserted).
void spend(double ms) {
  const auto until = StageClock::Clock::now() + std::chrono::duration<double, std::milli>(ms);
  while (StageClock::Clock::now() < until) {
  }
}

TEST(StageClock, EveryStageHasItsOwnLowerCaseName) {
  std::set<std::string> names;
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s)
    names.insert(stage_name(static_cast<Stage>(s)));
  EXPECT_EQ(names.size(), static_cast<std::size_t>(Stage::Count));
  EXPECT_STREQ(stage_name(Stage::Other), "other");
  EXPECT_STREQ(stage_name(Stage::Physics), "physics");
  EXPECT_STREQ(stage_name(Stage::Costmap), "costmap");
  EXPECT_STREQ(stage_name(Stage::Learn), "learn");
}

TEST(StageClock, WithoutAClockScopesDoNothing) {
  ASSERT_EQ(StageClock::current(), nullptr);
  const StageScope scope(Stage::Physics);  // must not crash or install anything
  EXPECT_EQ(StageClock::current(), nullptr);
}

TEST(StageClock, ANestedStageIsChargedOnlyToItself) {
  StageClock clock;
  const auto t0 = StageClock::Clock::now();
  clock.install();
  EXPECT_EQ(StageClock::current(), &clock);
  {
    const StageScope physics(Stage::Physics);
    spend(3);
    {
      const StageScope render(Stage::Render);
      spend(5);
    }
    spend(3);
  }
  spend(2);
  clock.uninstall();
  const std::int64_t span = (StageClock::Clock::now() - t0).count();
  EXPECT_EQ(StageClock::current(), nullptr);
  EXPECT_GE(clock.ms(Stage::Render), 5.0);
  EXPECT_GE(clock.ms(Stage::Physics), 6.0);
  EXPECT_GE(clock.ms(Stage::Other), 2.0);
  // Exclusive: no nanosecond is charged twice, so the stages add up to no more than the time
  // that passed (counting Render inside Physics too would exceed it by 5 ms).
  const std::int64_t sum =
      clock.ns(Stage::Other) + clock.ns(Stage::Physics) + clock.ns(Stage::Render);
  EXPECT_LE(sum, span);
  EXPECT_DOUBLE_EQ(clock.total_ms(), static_cast<double>(sum) * 1e-6);
  EXPECT_EQ(clock.ns(Stage::Detect), 0);
  EXPECT_EQ(clock.ns(Stage::Learn), 0);
}

TEST(StageClock, AStoppedClockChargesNothingMoreAndClearZeroesIt) {
  StageClock clock;
  clock.install();
  {
    const StageScope scan(Stage::Scan);
    spend(1);
  }
  clock.uninstall();
  const std::int64_t scan = clock.ns(Stage::Scan);
  EXPECT_GT(scan, 0);
  {
    const StageScope more(Stage::Scan);  // no clock installed now
    spend(1);
  }
  EXPECT_EQ(clock.ns(Stage::Scan), scan);
  clock.clear();
  EXPECT_EQ(clock.total_ms(), 0.0);
}

TEST(StageClock, InstallingAnotherClockStopsTheFirst) {
  StageClock first, second;
  first.install();
  second.install();
  EXPECT_EQ(StageClock::current(), &second);
  {
    const StageScope learn(Stage::Learn);
    spend(1);
  }
  EXPECT_EQ(first.ns(Stage::Learn), 0);
  EXPECT_GT(second.ns(Stage::Learn), 0);
  first.uninstall();  // not installed: no effect on the thread's clock
  EXPECT_EQ(StageClock::current(), &second);
  second.uninstall();
  EXPECT_EQ(StageClock::current(), nullptr);
}

TEST(StageClock, EachThreadHasItsOwnClock) {
  StageClock mine;
  mine.install();
  StageClock* seen_there = &mine;
  std::thread([&] { seen_there = StageClock::current(); }).join();
  EXPECT_EQ(seen_there, nullptr);
  mine.uninstall();
}

}  // namespace
}  // namespace sar
