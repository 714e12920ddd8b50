#pragma once
/// Command: a request from the UI thread to the simulation worker, applied between steps
/// (docs/architecture.md §12, threads in the GUI).

#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "app/gui/modes.h"
#include "engine/sim/action.h"

namespace sar::gui {

/// The requests; each is applied by the worker between two steps.
namespace cmd {
struct Play {};         ///< run continuously
struct Pause {};        ///< stop after the current step
struct TogglePause {};  ///< space bar
struct Step {};         ///< exactly one step, then pause
struct RunSteps {
  long count = 0;
};                       ///< count steps as fast as possible, then pause
struct ResetEpisode {};  ///< fresh map, robot at the start pose
struct Restart {
  std::uint64_t seed = 1;
};  ///< new network, new episode, step 0, from seed
struct SetMode {
  Mode mode = Mode::Train;
};
struct SetSpeed {
  int steps_per_frame = 1;
};  ///< 0 = as fast as possible
struct SetTau {
  std::optional<double> tau;
};                         ///< override the schedule (nullopt: schedule)
struct SetLearningRates {  ///< override alpha_NN / alpha_RL (nullopt: config)
  std::optional<double> alpha_nn;
  std::optional<double> alpha_rl;
};
struct SetSensors {
  std::string backend;
};  ///< "rendered" or "geometric"
struct SetScheduleSteps {
  long steps = 1000;
};  ///< tau decays over this many training steps
struct Save {
  std::string path;
};  ///< write a checkpoint
struct Load {
  std::string path;
};  ///< read a checkpoint
struct Teleop {
  sim::Action action = sim::Action::Forward;
};  ///< one driven step (teleop mode)
struct Quit {};
}  // namespace cmd

/// Any one request.
using Command = std::variant<cmd::Play, cmd::Pause, cmd::TogglePause, cmd::Step, cmd::RunSteps,
                             cmd::ResetEpisode, cmd::Restart, cmd::SetMode, cmd::SetSpeed,
                             cmd::SetTau, cmd::SetLearningRates, cmd::SetSensors,
                             cmd::SetScheduleSteps, cmd::Save, cmd::Load, cmd::Teleop, cmd::Quit>;

/// A short name for logs: "play", "step", "teleop F", "mode teleop", ...
std::string describe(const Command& command);

}  // namespace sar::gui
