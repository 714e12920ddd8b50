#pragma once
/// render_overview: a third-person picture of the whole world with the robot in it.

#include <optional>

#include "engine/core/pose2.h"
#include "image/image.h"
#include "render/scene_renderer.h"

namespace sar::render {

/// Renders the overview camera of scene's world into a fresh width x height RGB image.
image::Image render_overview(const SceneRenderer& scene, const std::optional<Pose2>& robot,
                             int width, int height);

}  // namespace sar::render
