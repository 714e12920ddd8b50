// The UI-to-worker queue: commands arrive in the order they were pushed, and a waiting worker
// wakes on a command or a new UI frame, not only at its timeout.
#include "app/gui/command_queue.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

namespace sar::gui {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

TEST(CommandQueue, CommandsComeOutInTheOrderTheyWentIn) {
  CommandQueue q;
  EXPECT_EQ(q.push(cmd::Play{}), 1);
  EXPECT_EQ(q.push(cmd::SetSpeed{5}), 2);
  EXPECT_EQ(q.push(cmd::Teleop{sim::Action::L30}), 3);
  EXPECT_EQ(q.pushed(), 3);
  Command c;
  ASSERT_TRUE(q.pop(c));
  EXPECT_TRUE(std::holds_alternative<cmd::Play>(c));
  ASSERT_TRUE(q.pop(c));
  ASSERT_TRUE(std::holds_alternative<cmd::SetSpeed>(c));
  EXPECT_EQ(std::get<cmd::SetSpeed>(c).steps_per_frame, 5);
  ASSERT_TRUE(q.pop(c));
  EXPECT_EQ(std::get<cmd::Teleop>(c).action, sim::Action::L30);
  EXPECT_FALSE(q.pop(c));
  EXPECT_EQ(describe(Command{cmd::Teleop{sim::Action::L30}}), "teleop L30");
}

TEST(CommandQueue, AWaitingWorkerWakesOnACommandAndOnAFrame) {
  CommandQueue q;
  for (int round = 0; round < 2; ++round) {
    const long frames = q.frames();
    std::thread ui([&] {
      std::this_thread::sleep_for(milliseconds(20));
      if (round == 0)
        q.push(cmd::Step{});
      else
        q.tick_frame();
    });
    const auto start = Clock::now();
    q.wait(milliseconds(60000), frames);
    const auto waited = Clock::now() - start;
    ui.join();
    // Woken by the push or the frame, not by the 60 s timeout.
    EXPECT_LT(waited, milliseconds(30000)) << "round " << round;
  }
  EXPECT_EQ(q.frames(), 1);
  Command c;
  EXPECT_TRUE(q.pop(c));
}

TEST(CommandQueue, WaitReturnsAtOnceWhenACommandIsAlreadyThere) {
  CommandQueue q;
  q.push(cmd::Pause{});
  const auto start = Clock::now();
  q.wait(milliseconds(60000), q.frames());
  EXPECT_LT(Clock::now() - start, milliseconds(30000));
}

}  // namespace
}  // namespace sar::gui
