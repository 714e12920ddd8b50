// sar render: one Kinect RGB, depth or overview image of the world, headless, to PNG.
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/common/render_session.h"
#include "engine/core/error.h"
#include "image/png_io.h"
#include "render/depth_colormap.h"

namespace sar::cli {
namespace {

struct RenderOptions {
  SceneOptions scene;
  std::string pose;
  std::string view = "rgb";
  bool raw = false;
  int width = 0;
  int height = 0;
  std::string out;
};

void run_render(const RenderOptions& o) {
  const Scene scene = load_scene(o.scene);
  const Pose2 pose = o.pose.empty() ? scene.world.start : parse_pose(o.pose, "--pose");
  check_pose_free(scene, pose, "--pose");
  if (o.raw && o.view != "depth") throw InputError("--raw: only applies to --view depth");
  ensure_writable_file(o.out, "--out");

  const bool kinect_view = o.view != "overview";
  RenderSession session(scene, kinect_view ? o.width : 0, kinect_view ? o.height : 0);
  if (o.view == "overview") {
    const int w = o.width > 0 ? o.width : 1024, h = o.height > 0 ? o.height : 768;
    image::write_png(o.out, session.overview(pose, w, h));
  } else {
    const sensors::RgbdFrame& f = session.kinect(pose);
    if (o.view == "rgb") {
      image::write_png(o.out, image::Image{f.width, f.height, 3, f.rgb});
    } else if (o.raw) {
      image::write_png16(o.out, f.width, f.height, render::depth_to_millimetres(f.depth));
    } else {
      const auto& c = session.camera();
      image::write_png(
          o.out, render::colorize_depth(f.depth, f.width, f.height, c.depth_min, c.depth_max));
    }
  }
  std::cerr << "wrote " << o.out << "\n";
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd =
      app.add_subcommand("render", "Render the Kinect's RGB or depth, or an overview, to PNG");
  add_scene_options(*cmd, o->scene);
  cmd->add_option("--pose", o->pose, "Robot pose X,Y,YAW (m, m, rad); default: the world's start");
  cmd->add_option("--view", o->view, "What to render")
      ->check(CLI::IsMember({"rgb", "depth", "overview"}))
      ->capture_default_str();
  cmd->add_flag("--raw", o->raw, "Depth as 16-bit millimetres (0 = invalid) instead of colours");
  cmd->add_option("--width", o->width, "Image width in px (Kinect views keep their 57 deg FOV)")
      ->check(CLI::Range(16, 8192));
  cmd->add_option("--height", o->height, "Image height in px")->check(CLI::Range(16, 8192));
  cmd->add_option("--out", o->out, "Output PNG")->required();
  cmd->callback([o] { run_render(*o); });
}

}  // namespace sar::cli
