#pragma once
/// GuiOptions: the flags of `sar gui`.

#include <string>

#include "app/common/scene.h"
#include "app/common/sensor_stack.h"
#include "app/gui/simulation.h"

namespace sar::gui {

/// Everything `sar gui` was asked for.
struct GuiOptions {
  app::SceneOptions scene;
  app::SimOptions sim;
  std::string mode = "train";
  std::string load;
  bool headless = false;
  long steps = 0;          ///< headless: steps to run before the screenshot
  std::string screenshot;  ///< headless: the PNG; windowed: where P / F12 save
  int width = 1280;
  int height = 800;
  bool play = false;        ///< windowed: start running
  std::string speed = "1";  ///< steps per UI frame: 1, 2, 5, 10, 50 or max
  long tau_decay = 0;       ///< steps tau decays over; 0: --steps when headless, else 1000
  long frames = 0;          ///< headless: frames to draw and time after the first three
  double quit_after = 0.0;  ///< windowed: s after the UI is ready to quit by itself (0: never)
  bool frame_sync = false;  ///< glFinish() after every GL stage of a frame (frame_profile.h)
};

/// The simulation settings the options ask for.
SimulationSettings simulation_settings(const GuiOptions& options);
/// --speed as steps per frame (0 = as fast as possible).
int steps_per_frame(const GuiOptions& options);

/// Runs the GUI in a GLFW window until it is closed; throws sar::Error / RuntimeFailure.
void run_window(const app::Scene& scene, const GuiOptions& options);
/// Runs --steps steps, renders the same UI into an EGL framebuffer, writes --screenshot.
void run_headless(const app::Scene& scene, const GuiOptions& options);

}  // namespace sar::gui
