#pragma once
/// UiContext: what every panel may use — the scene, the Kinect model, the command queue — and
/// the requests panels leave for the host (screenshot, quit).

#include <string>
#include <utility>

#include <imgui.h>

#include "app/common/scene.h"
#include "app/gui/command_queue.h"
#include "app/gui/frame_profile.h"
#include "engine/sensors/camera_model.h"

namespace sar::gui {

/// Shared by the panels of one GUI; lives on the UI thread.
struct UiContext {
  const app::Scene& scene;
  sensors::CameraModel camera;
  CommandQueue& queue;
  bool headless = false;  ///< no wall-clock numbers, no window
  FrameProfile profile;   ///< where the frames' time goes (the panels time their GL work)

  bool screenshot_requested = false;
  bool quit_requested = false;
  ImVec2 play_button{0, 0};    ///< centre of the Play button, in display pixels
  ImVec2 teleop_button{0, 0};  ///< centre of the teleop mode button

  /// Sends a command to the worker.
  void send(Command c) { queue.push(std::move(c)); }
};

}  // namespace sar::gui
