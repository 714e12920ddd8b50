// sar gui: the interactive Dear ImGui trainer (a GLFW window), or with --headless the same UI
// rendered into an EGL framebuffer after N steps and saved as a PNG.
#include <cstdlib>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/gui/gui_options.h"
#include "app/gui/modes.h"
#include "engine/core/error.h"

namespace sar::cli {
namespace {

void check(const gui::GuiOptions& o, bool steps_given, bool play_given) {
  const auto mode = gui::parse_mode(o.mode);
  if (!mode) throw InputError("--mode: " + o.mode + " not in {" + gui::mode_ids() + "}");
  if (!gui::mode_info(*mode).available)
    throw InputError(std::string("--mode: ") + gui::mode_info(*mode).unavailable);
  if (o.headless) {
    if (o.screenshot.empty()) throw InputError("--headless: needs --screenshot F.png");
    if (play_given) throw InputError("--play: only applies to the window (not --headless)");
    return;
  }
  if (steps_given) throw InputError("--steps: only applies with --headless");
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0')
    throw InputError("no display: DISPLAY is not set; use --headless --steps N --screenshot F.png");
}

}  // namespace

void add_gui_command(CLI::App& app) {
  auto o = std::make_shared<gui::GuiOptions>();
  CLI::App* cmd =
      app.add_subcommand("gui", "Interactive trainer (Dear ImGui), or --headless to a PNG");
  add_scene_options(*cmd, o->scene);
  add_sim_options(*cmd, o->sim);
  cmd->add_option("--mode", o->mode, "Starting mode: " + gui::mode_ids())->capture_default_str();
  cmd->add_option("--load", o->load, "Checkpoint to load at the start");
  cmd->add_flag("--headless", o->headless,
                "No window: run --steps, render the UI with EGL, save --screenshot");
  CLI::Option* steps =
      cmd->add_option("--steps", o->steps, "Headless: steps to run before the screenshot")
          ->check(CLI::Range(0L, 100000000L));
  cmd->add_option("--screenshot", o->screenshot,
                  "Headless: the PNG to write; window: where P/F12 save");
  cmd->add_option("--width", o->width,
                  "UI width in px (laid out for 1280 x 800; text keeps its size)")
      ->check(CLI::Range(960, 8192))
      ->capture_default_str();
  cmd->add_option("--height", o->height, "UI height in px")
      ->check(CLI::Range(600, 8192))
      ->capture_default_str();
  CLI::Option* play = cmd->add_flag("--play", o->play, "Window: start running instead of paused");
  cmd->add_option("--speed", o->speed, "Steps per UI frame")
      ->check(CLI::IsMember({"1", "2", "5", "10", "50", "max"}))
      ->capture_default_str();
  cmd->add_option("--tau-decay", o->tau_decay,
                  "Training steps tau decays over (default: --steps headless, else 1000)")
      ->check(CLI::Range(1L, 100000000L));
  CLI::Option* frames =
      cmd->add_option("--frames", o->frames,
                      "Headless: draw and time this many more frames, and print the frame-time "
                      "breakdown (each GL stage finished before the next)")
          ->check(CLI::Range(1L, 1000000L));
  CLI::Option* quit_after =
      cmd->add_option("--quit-after", o->quit_after,
                      "Window: quit this many seconds after the UI is ready (and print its fps "
                      "and frame-time breakdown)")
          ->check(CLI::Range(0.1, 1e6));
  CLI::Option* frame_sync = cmd->add_flag(
      "--frame-sync", o->frame_sync,
      "Window: finish the GL work of every stage before timing the next, so the frame-time "
      "breakdown gives each stage its own drawing (costs some fps)");
  cmd->callback([o, steps, play, frames, quit_after, frame_sync] {
    if (!o->headless && frames->count() > 0)
      throw InputError("--frames: only applies with --headless");
    if (o->headless && quit_after->count() > 0)
      throw InputError("--quit-after: only applies to the window (not --headless)");
    if (o->headless && frame_sync->count() > 0)
      throw InputError("--frame-sync: only applies to the window (not --headless)");
    check(*o, steps->count() > 0, play->count() > 0);
    const Scene scene = load_scene(o->scene);
    check_distinct_outputs({{"--screenshot", o->screenshot}}, {{"--world", o->scene.world_path},
                                                               {"--config", o->scene.config_path},
                                                               {"--load", o->load}});
    if (!o->screenshot.empty()) ensure_writable_file(o->screenshot, "--screenshot");
    if (o->headless)
      gui::run_headless(scene, *o);
    else
      gui::run_window(scene, *o);
  });
}

}  // namespace sar::cli
