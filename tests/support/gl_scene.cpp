#include "tests/support/gl_scene.h"

#include "engine/config/config_loader.h"
#include "engine/world/world_loader.h"
#include "render/overview_renderer.h"

namespace sar::test {

std::string asset_path(const std::string& relative) {
  return std::string(SAR_SOURCE_DIR) + "/assets/" + relative;
}

GlScene& gl_scene() {
  static GlScene* s = [] {
    auto* g = new GlScene();
    g->context = render::EglContext::create_headless();
    g->config = load_config(asset_path("config/paper.yaml"));
    g->world = world::load_world(asset_path("worlds/paper_room.yaml"), g->config.robot.radius);
    g->camera = sensors::CameraModel::from_config(g->config.kinect);
    g->scene = std::make_unique<render::SceneRenderer>(g->world, g->config.robot, g->camera);
    g->kinect = std::make_unique<render::KinectRenderer>(*g->scene, g->camera);
    return g;
  }();
  return *s;
}

GlWorld& gl_world(const std::string& name) {
  static std::map<std::string, GlWorld*> worlds;  // never destroyed, like gl_scene()
  GlWorld*& w = worlds[name];
  if (w == nullptr) {
    GlScene& g = gl_scene();
    w = new GlWorld();
    w->world = world::load_world(asset_path("worlds/" + name + ".yaml"), g.config.robot.radius);
    w->scene = std::make_unique<render::SceneRenderer>(w->world, g.config.robot, g.camera);
    w->kinect = std::make_unique<render::KinectRenderer>(*w->scene, g.camera);
  }
  return *w;
}

image::Image GlScene::rgb(const Pose2& pose) {
  sensors::RgbdFrame f;
  kinect->capture(pose, f);
  return image::Image{f.width, f.height, 3, f.rgb};
}

image::Image GlScene::overview(const Pose2& pose, int width, int height) {
  return render::render_overview(*scene, pose, width, height);
}

}  // namespace sar::test
