// The worker thread: it applies the UI's commands in order between steps, runs what they ask for,
// publishes snapshots, and hands errors back typed.
#include "app/gui/sim_worker.h"

#include <chrono>
#include <exception>
#include <functional>
#include <thread>

#include <gtest/gtest.h>

#include "tests/unit/gui/gui_fixture.h"

namespace sar::gui {
namespace {

SimulationSettings geometric() {
  SimulationSettings s;
  s.sensors = "geometric";
  s.seed = 5;
  return s;
}

/// Takes snapshots until `until` holds for one (or 60 s pass: a failure).
Snapshot wait_for(SnapshotBuffer& buffer, const std::function<bool(const Snapshot&)>& until) {
  Snapshot s;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < give_up) {
    if (buffer.acquire(s) && until(s)) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ADD_FAILURE() << "the worker never published the snapshot waited for (last: step " << s.step
                << ", applied " << s.applied_commands << ")";
  return s;
}

TEST(SimWorker, RunsTheStepsAskedForAndThenPauses) {
  CommandQueue queue;
  SnapshotBuffer out;
  SimWorker worker(test::paper_scene(), geometric(), false, false, queue, out);
  queue.push(cmd::RunSteps{7});
  const long pushed = queue.pushed();
  const Snapshot s =
      wait_for(out, [&](const Snapshot& x) { return x.applied_commands >= pushed && !x.busy; });
  EXPECT_EQ(s.step, 7);
  EXPECT_FALSE(s.running);
  worker.stop();
  EXPECT_EQ(worker.totals().steps, 7);
}

TEST(SimWorker, AppliesCommandsInOrderBetweenSteps) {
  CommandQueue queue;
  SnapshotBuffer out;
  SimWorker worker(test::paper_scene(), geometric(), false, false, queue, out);
  queue.push(cmd::SetMode{Mode::Teleop});
  queue.push(cmd::Teleop{sim::Action::L60});
  queue.push(cmd::Teleop{sim::Action::Forward});
  const long pushed = queue.pushed();
  const Snapshot s =
      wait_for(out, [&](const Snapshot& x) { return x.applied_commands >= pushed && !x.busy; });
  EXPECT_EQ(s.mode, Mode::Teleop);
  EXPECT_EQ(s.step, 2);
  ASSERT_TRUE(s.last);
  EXPECT_EQ(s.last->choice.action, sim::Action::Forward) << "the second teleop step came second";
}

TEST(SimWorker, AFailedCommandComesBackAsItsOwnErrorType) {
  CommandQueue queue;
  SnapshotBuffer out;
  SimWorker worker(test::paper_scene(), geometric(), false, false, queue, out);
  queue.push(cmd::Load{"/nonexistent/agent.ckpt"});
  const long pushed = queue.pushed();
  const Snapshot s = wait_for(out, [&](const Snapshot& x) { return x.applied_commands >= pushed; });
  ASSERT_TRUE(s.error) << s.message;
  EXPECT_EQ(s.message.rfind("error: ", 0), 0U) << s.message;
  EXPECT_THROW(std::rethrow_exception(s.error), InputError);
  // A later notice clears it.
  queue.push(cmd::RunSteps{1});
  const long again = queue.pushed();
  const Snapshot t =
      wait_for(out, [&](const Snapshot& x) { return x.applied_commands >= again && !x.busy; });
  EXPECT_EQ(t.step, 1);
}

TEST(SimWorker, ASimulationThatCannotBeBuiltIsReportedFatalWithItsType) {
  CommandQueue queue;
  SnapshotBuffer out;
  SimulationSettings bad = geometric();
  bad.sensors = "sonar";
  SimWorker worker(test::paper_scene(), bad, false, false, queue, out);
  const Snapshot s = wait_for(out, [](const Snapshot& x) { return x.fatal != nullptr; });
  ASSERT_TRUE(s.fatal);
  EXPECT_EQ(s.fatal_message, "sensors: 'sonar' is not rendered or geometric");
  EXPECT_THROW(std::rethrow_exception(s.fatal), InputError);
}

}  // namespace
}  // namespace sar::gui
