#include "render/overview_renderer.h"

#include "render/framebuffer.h"
#include "render/view_camera.h"

namespace sar::render {

image::Image render_overview(const SceneRenderer& scene, const std::optional<Pose2>& robot,
                             int width, int height) {
  Framebuffer target(width, height);
  target.begin(kBackground[0], kBackground[1], kBackground[2]);
  scene.draw(overview_camera(scene.world(), width, height), robot);
  image::Image img{width, height, 3, {}};
  target.read_rgb(img.pixels);
  return img;
}

}  // namespace sar::render
