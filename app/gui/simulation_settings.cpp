#include "app/gui/gui_options.h"

#include <string>

namespace sar::gui {

SimulationSettings simulation_settings(const GuiOptions& o) {
  SimulationSettings s;
  s.mode = parse_mode(o.mode).value_or(Mode::Train);
  s.sensors = o.sim.sensors;
  s.seed = o.sim.seed;
  // As `sar train --steps N` does, a headless run of N steps decays tau over those N steps.
  s.schedule_steps = o.tau_decay > 0 ? o.tau_decay : (o.headless && o.steps > 0 ? o.steps : 1000);
  return s;
}

int steps_per_frame(const GuiOptions& o) { return o.speed == "max" ? 0 : std::stoi(o.speed); }

}  // namespace sar::gui
