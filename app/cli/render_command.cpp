// sar render: one Kinect RGB, depth or overview image of the world, headless, to PNG.
#include <cmath>
#include <cstdint>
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
  std::string motion;
  std::uint64_t seed = 1;
  std::string out;
};

/// --motion FORWARD,YAW_RATE: two finite numbers.
sensors::Motion parse_motion(const std::string& text) {
  const auto comma = text.find(',');
  double v[2] = {0, 0};
  bool ok = comma != std::string::npos && text.find(',', comma + 1) == std::string::npos;
  for (int i = 0; ok && i < 2; ++i) {
    const std::string part = i == 0 ? text.substr(0, comma) : text.substr(comma + 1);
    try {
      std::size_t used = 0;
      v[i] = std::stod(part, &used);
      ok = used == part.size() && std::isfinite(v[i]);
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok) throw InputError("--motion: expected FORWARD,YAW_RATE (m/s, rad/s), got '" + text + "'");
  return {v[0], v[1]};
}

void run_render(const RenderOptions& o) {
  const Scene scene = load_scene(o.scene);
  const Pose2 pose = o.pose.empty() ? scene.world.start : parse_pose(o.pose, "--pose");
  check_pose_free(scene, pose, "--pose");
  if (o.raw && o.view != "depth") throw InputError("--raw: only applies to --view depth");
  const sensors::Motion motion = o.motion.empty() ? sensors::Motion{} : parse_motion(o.motion);
  check_distinct_outputs({{"--out", o.out}},
                         {{"--world", o.scene.world_path}, {"--config", o.scene.config_path}});
  ensure_writable_file(o.out, "--out");

  const bool kinect_view = o.view != "overview";
  RenderSession session(scene, kinect_view ? o.width : 0, kinect_view ? o.height : 0, o.seed);
  if (o.view == "overview") {
    const int w = o.width > 0 ? o.width : 1024, h = o.height > 0 ? o.height : 768;
    image::write_png(o.out, session.overview(pose, w, h));
  } else {
    const sensors::RgbdFrame& f = session.kinect(pose, motion);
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
  cmd->add_option("--motion", o->motion,
                  "The base's motion FORWARD,YAW_RATE (m/s, rad/s) during the exposure: blurs the "
                  "RGB when kinect.rgb has an exposure time");
  cmd->add_option("--seed", o->seed, "Seed of the camera effects' noise and exposure (kinect.rgb)")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Output PNG")->required();
  cmd->callback([o] { run_render(*o); });
}

}  // namespace sar::cli
