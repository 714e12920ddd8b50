// The headless host: an EGL context, ImGui's OpenGL3 renderer and no platform backend. It runs
// the requested steps on the worker, then draws the UI with a fixed time step and the mouse
// parked off-screen, and writes the framebuffer as a PNG (docs/architecture.md §14, identical
// screenshots).
#include <cfloat>
#include <chrono>
#include <cstdio>
#include <thread>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "app/gui/app.h"
#include "app/gui/frame_profile.h"
#include "app/gui/gui_options.h"
#include "app/gui/sim_worker.h"
#include "app/gui/ui_target.h"
#include "engine/core/error.h"
#include "engine/learning/checkpoint.h"
#include "image/png_io.h"
#include "render/egl_context.h"

namespace sar::gui {
namespace {

/// ImGui's context and OpenGL3 renderer for the life of a scope.
struct ImGuiSession {
  ImGuiSession() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    configure_imgui();
    if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
      throw RuntimeFailure("ImGui: the OpenGL 3 renderer did not start (is libgl1 installed?)");
  }
  ~ImGuiSession() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
  }
};

}  // namespace

void run_headless(const app::Scene& scene, const GuiOptions& o) {
  if (!o.load.empty()) learning::load_checkpoint(o.load);  // a bad file is an input error, up front
  auto context = render::EglContext::create_headless();
  ImGuiSession imgui;
  ImGuiIO& io = ImGui::GetIO();

  CommandQueue queue;
  SnapshotBuffer snapshots;
  SimWorker worker(scene, simulation_settings(o), false, false, queue, snapshots);
  if (!o.load.empty()) queue.push(cmd::Load{o.load});
  if (steps_per_frame(o) != 1) queue.push(cmd::SetSpeed{steps_per_frame(o)});
  queue.push(cmd::RunSteps{o.steps});
  const long pushed = queue.pushed();

  // --frames: the frame-time breakdown of drawing the UI, each GL stage finished before the next.
  GuiApp app(scene, queue, snapshots,
             AppSettings{true, o.sim.seed, o.load.empty() ? "gui.ckpt" : o.load, o.frames > 0});
  // Wait for the worker to apply both commands and finish the steps.
  for (;;) {
    app.refresh();
    const Snapshot& s = app.snapshot();
    if (s.fatal) std::rethrow_exception(s.fatal);
    if (s.version > 0 && s.applied_commands >= pushed && !s.busy) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // A command that failed (a checkpoint that does not load) fails the run, with its own type.
  if (app.snapshot().error) std::rethrow_exception(app.snapshot().error);

  UiTarget target;
  FrameProfile& profile = app.profile();
  // ImGui settles its layout over the first three frames; with --frames, that many more are drawn
  // and timed (the screenshot is the last frame's: the same pixels).
  const long frames = 3 + o.frames;
  for (long frame = 0; frame < frames; ++frame) {
    if (frame == 3) profile = FrameProfile(true);
    profile.begin_frame();
    io.DisplaySize = ImVec2(static_cast<float>(o.width), static_cast<float>(o.height));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = 1.0f / 60.0f;
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
    ImGui_ImplOpenGL3_NewFrame();
    app.frame(io.DisplaySize.x, io.DisplaySize.y, -1.0);
    {
      const FrameProfile::Scope timed(profile, FrameStage::Render);
      target.render(o.width, o.height);
    }
    profile.end_frame();
  }
  image::write_png(o.screenshot, target.read_rgb());
  worker.stop();
  if (o.frames > 0)
    std::fprintf(stderr, "gui: %ld frames at %dx%d, %d triangles, frame time %s\n",
                 profile.frames(), o.width, o.height, ImGui::GetDrawData()->TotalIdxCount / 3,
                 profile.summary(true).c_str());
  std::fprintf(stderr, "wrote %s (%dx%d) after %ld steps (%s sensors, seed %llu)\n",
               o.screenshot.c_str(), o.width, o.height, app.snapshot().step,
               app.snapshot().sensors.c_str(), static_cast<unsigned long long>(o.sim.seed));
}

}  // namespace sar::gui
