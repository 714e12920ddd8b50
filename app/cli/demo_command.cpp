// sar demo: the headless quick-start job. Drives the Kinect around the room and writes what it
// sees (RGB, depth, overview) as PNG frames, so a fresh checkout shows something real at once.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/common/render_session.h"
#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "image/png_io.h"
#include "render/depth_colormap.h"

namespace sar::cli {
namespace {

struct DemoOptions {
  SceneOptions scene;
  std::string out = "out";
  int frames = 8;
};

void run_demo(const DemoOptions& o) {
  const Scene scene = load_scene(o.scene);
  const std::string dir = o.out + "/frames";
  ensure_writable_dir(dir, "--out");
  RenderSession session(scene);
  const auto& cam = session.camera();
  // The frames replace those of an earlier demo only when this one succeeds.
  StagedDirectory frames(dir);
  // A loop around the middle of the world, looking a little outward to see walls and tags.
  const Eigen::Vector2d c = scene.world.bounds.center();
  const double r = 0.3 * std::min(scene.world.bounds.sizes().x(), scene.world.bounds.sizes().y());
  int written = 0;
  for (int i = 0; i < o.frames; ++i) {
    const double a = 2.0 * std::numbers::pi * i / o.frames - 0.75 * std::numbers::pi;
    Pose2 pose{c.x() + r * std::cos(a), c.y() + r * std::sin(a), a + 0.5 * std::numbers::pi + 0.6};
    pose.yaw = wrap_angle(pose.yaw);
    if (scene.world.blocked(pose.position(), scene.config.robot.radius)) continue;
    char stem[16];
    std::snprintf(stem, sizeof stem, "%03d", i);
    const sensors::RgbdFrame& f = session.kinect(pose);
    image::write_png(frames.path(std::string(stem) + "_rgb.png"),
                     image::Image{f.width, f.height, 3, f.rgb});
    image::write_png(
        frames.path(std::string(stem) + "_depth.png"),
        render::colorize_depth(f.depth, f.width, f.height, cam.depth_min, cam.depth_max));
    image::write_png(frames.path(std::string(stem) + "_overview.png"),
                     session.overview(pose, 800, 600));
    ++written;
  }
  frames.commit();
  std::cerr << "wrote " << 3 * written << " PNG frames under " << one_line(dir) << "/\n";
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd =
      app.add_subcommand("demo", "Headless demo: render Kinect and overview frames to PNG");
  add_scene_options(*cmd, o->scene);
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_option("--frames", o->frames, "Number of poses")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->callback([o] { run_demo(*o); });
}

}  // namespace sar::cli
