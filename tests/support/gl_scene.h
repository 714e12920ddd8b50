#pragma once
/// GlScene: one headless EGL context and the paper room uploaded once, shared by the GL tests.

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "engine/config/config.h"
#include "engine/sensors/camera_model.h"
#include "engine/world/world.h"
#include "image/image.h"
#include "render/egl_context.h"
#include "render/kinect_renderer.h"
#include "render/scene_renderer.h"

namespace sar::test {

/// The paper's world, config and Kinect, rendered headless.
struct GlScene {
  std::unique_ptr<render::EglContext> context;
  Config config;
  world::World world;
  sensors::CameraModel camera;
  std::unique_ptr<render::SceneRenderer> scene;
  std::unique_ptr<render::KinectRenderer> kinect;

  /// RGB of the Kinect at pose, as an Image.
  image::Image rgb(const Pose2& pose);
  /// Overview image with the robot at pose.
  image::Image overview(const Pose2& pose, int width = 800, int height = 600);
};

/// The process-wide scene (created on first use, on the calling thread).
GlScene& gl_scene();

/// Another world, uploaded on gl_scene()'s context, with a Kinect renderer of gl_scene()'s camera.
struct GlWorld {
  world::World world;
  std::unique_ptr<render::SceneRenderer> scene;
  std::unique_ptr<render::KinectRenderer> kinect;
};

/// The process-wide upload of assets/worlds/<name>.yaml, loaded for gl_scene()'s robot radius
/// (created on first use, on the calling thread).
GlWorld& gl_world(const std::string& name);
/// The same for the world `sar world generate --set <set> --seed <seed>` writes, set being a
/// file of assets/worlds/sets/ (named "<set>_<seed>", like the spec's generated worlds).
GlWorld& gl_generated_world(const std::string& set, std::uint64_t seed);

/// Path of a file under the repository's assets/.
std::string asset_path(const std::string& relative);

}  // namespace sar::test
