#include "app/gui/command.h"

#include <cstdio>

#include "app/gui/overloaded.h"

namespace sar::gui {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string optional_number(const std::optional<double>& v) { return v ? number(*v) : "config"; }

}  // namespace

std::string describe(const Command& command) {
  return std::visit(
      Overloaded{
          [](const cmd::Play&) -> std::string { return "play"; },
          [](const cmd::Pause&) -> std::string { return "pause"; },
          [](const cmd::TogglePause&) -> std::string { return "toggle-pause"; },
          [](const cmd::Step&) -> std::string { return "step"; },
          [](const cmd::RunSteps& c) { return "run " + std::to_string(c.count); },
          [](const cmd::ResetEpisode&) -> std::string { return "reset"; },
          [](const cmd::Restart& c) { return "restart seed " + std::to_string(c.seed); },
          [](const cmd::SetMode& c) { return std::string("mode ") + mode_info(c.mode).id; },
          [](const cmd::SetSpeed& c) {
            return c.steps_per_frame > 0 ? "speed " + std::to_string(c.steps_per_frame) + "/frame"
                                         : std::string("speed max");
          },
          [](const cmd::SetTau& c) {
            return "tau " + (c.tau ? number(*c.tau) : std::string("schedule"));
          },
          [](const cmd::SetLearningRates& c) {
            return "alpha_nn " + optional_number(c.alpha_nn) + " alpha_rl " +
                   optional_number(c.alpha_rl);
          },
          [](const cmd::SetSensors& c) { return "sensors " + c.backend; },
          [](const cmd::SetScheduleSteps& c) { return "tau-decay " + std::to_string(c.steps); },
          [](const cmd::Save& c) { return "save " + c.path; },
          [](const cmd::Load& c) { return "load " + c.path; },
          [](const cmd::Teleop& c) { return std::string("teleop ") + sim::action_name(c.action); },
          [](const cmd::Quit&) -> std::string { return "quit"; },
      },
      command);
}

}  // namespace sar::gui
