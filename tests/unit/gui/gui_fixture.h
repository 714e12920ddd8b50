#pragma once
/// The scene the GUI tests run: the paper's room and config, loaded once.

#include <string>

#include "app/common/scene.h"

namespace sar::gui::test {

/// The default scene (assets/worlds/paper_room.yaml, assets/config/paper.yaml).
inline const app::Scene& paper_scene() {
  static const app::Scene scene = app::load_scene(app::default_scene_options());
  return scene;
}

}  // namespace sar::gui::test
