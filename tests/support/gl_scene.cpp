#include "tests/support/gl_scene.h"

#include "engine/config/config_loader.h"
#include "engine/world/world_generator.h"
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

namespace {

/// The uploads by name, never destroyed (like gl_scene()); `load` makes the world on first use.
template <typename Load>
GlWorld& uploaded(const std::string& key, Load load) {
  static std::map<std::string, GlWorld*> worlds;
  GlWorld*& w = worlds[key];
  if (w == nullptr) {
    GlScene& g = gl_scene();
    w = new GlWorld();
    w->world = load();
    w->scene = std::make_unique<render::SceneRenderer>(w->world, g.config.robot, g.camera);
    w->kinect = std::make_unique<render::KinectRenderer>(*w->scene, g.camera);
  }
  return *w;
}

}  // namespace

GlWorld& gl_world(const std::string& name) {
  return uploaded(name, [&name] {
    return world::load_world(asset_path("worlds/" + name + ".yaml"),
                             gl_scene().config.robot.radius);
  });
}

GlWorld& gl_generated_world(const std::string& set, std::uint64_t seed) {
  return uploaded("generated " + set + "_" + std::to_string(seed), [&] {
    return world::generate_world(
        world::load_generator_params(asset_path("worlds/sets/" + set + ".yaml")), seed);
  });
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
