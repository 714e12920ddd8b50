// The window host: a resizable GLFW window with an OpenGL 3.3 core context, ImGui's GLFW and
// OpenGL3 backends, and the UI drawn into an RGBA8 framebuffer that is blitted to the window.
// Keyboard shortcuts are taken from GLFW's key events (queued, so a press shorter than a frame
// still counts) and handed to the UI after each poll.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "app/gui/app.h"
#include "app/gui/frame_profile.h"
#include "app/gui/gui_options.h"
#include "app/gui/sim_worker.h"
#include "app/gui/ui_target.h"
#include "engine/core/error.h"
#include "image/png_io.h"

namespace sar::gui {
namespace {

using Clock = std::chrono::steady_clock;

std::string g_glfw_error;

/// Events the callbacks collect for the frame loop.
struct WindowEvents {
  std::vector<Key> keys;
};

std::optional<Key> to_key(int k) {
  switch (k) {
    case GLFW_KEY_SPACE:
      return Key::Space;
    case GLFW_KEY_N:
      return Key::N;
    case GLFW_KEY_R:
      return Key::R;
    case GLFW_KEY_P:
      return Key::P;
    case GLFW_KEY_F12:
      return Key::F12;
    case GLFW_KEY_ESCAPE:
      return Key::Escape;
    case GLFW_KEY_UP:
      return Key::Up;
    case GLFW_KEY_DOWN:
      return Key::Down;
    case GLFW_KEY_LEFT:
      return Key::Left;
    case GLFW_KEY_RIGHT:
      return Key::Right;
    case GLFW_KEY_W:
      return Key::W;
    case GLFW_KEY_A:
      return Key::A;
    case GLFW_KEY_S:
      return Key::S;
    case GLFW_KEY_D:
      return Key::D;
    case GLFW_KEY_Q:
      return Key::Q;
    case GLFW_KEY_E:
      return Key::E;
    default:
      return std::nullopt;
  }
}

void on_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
  ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
  if (action != GLFW_PRESS) return;
  if (const auto k = to_key(key))
    static_cast<WindowEvents*>(glfwGetWindowUserPointer(w))->keys.push_back(*k);
}

/// GLFW, the window and ImGui's backends for the life of a scope.
struct Window {
  GLFWwindow* window = nullptr;
  WindowEvents events;

  Window(int width, int height) {
    glfwSetErrorCallback([](int, const char* text) { g_glfw_error = text; });
    if (glfwInit() != GLFW_TRUE)
      throw RuntimeFailure("cannot open the display (GLFW: " + g_glfw_error + ")");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window = glfwCreateWindow(width, height, "sar gui", nullptr, nullptr);
    if (window == nullptr) {
      glfwTerminate();
      throw RuntimeFailure("cannot create an OpenGL 3.3 window (GLFW: " + g_glfw_error + ")");
    }
    glfwSetWindowSizeLimits(window, 960, 600, GLFW_DONT_CARE, GLFW_DONT_CARE);
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    glfwSetWindowUserPointer(window, &events);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    configure_imgui();
    // Our callbacks forward to ImGui's and also queue the shortcuts.
    ImGui_ImplGlfw_InitForOpenGL(window, false);
    glfwSetKeyCallback(window, on_key);
    glfwSetCharCallback(window, ImGui_ImplGlfw_CharCallback);
    glfwSetMouseButtonCallback(window, ImGui_ImplGlfw_MouseButtonCallback);
    glfwSetScrollCallback(window, ImGui_ImplGlfw_ScrollCallback);
    glfwSetCursorEnterCallback(window, ImGui_ImplGlfw_CursorEnterCallback);
    glfwSetWindowFocusCallback(window, ImGui_ImplGlfw_WindowFocusCallback);
    if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
      throw RuntimeFailure("ImGui: the OpenGL 3 renderer did not start");
  }
  ~Window() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
  }
};

std::string screenshot_path(const GuiOptions& o, long step) {
  if (!o.screenshot.empty()) return o.screenshot;
  char name[64];
  std::snprintf(name, sizeof name, "sar_gui_step%06ld.png", step);
  return name;
}

}  // namespace

void run_window(const app::Scene& scene, const GuiOptions& o) {
  Window win(o.width, o.height);
  CommandQueue queue;
  SnapshotBuffer snapshots;
  std::optional<SimWorker> worker;
  worker.emplace(scene, simulation_settings(o), o.play, true, queue, snapshots);
  if (!o.load.empty()) queue.push(cmd::Load{o.load});
  if (steps_per_frame(o) != 1) queue.push(cmd::SetSpeed{steps_per_frame(o)});
  {
    GuiApp app(scene, queue, snapshots,
               AppSettings{false, o.sim.seed, o.load.empty() ? "gui.ckpt" : o.load, o.frame_sync});
    FrameProfile& profile = app.profile();
    UiTarget target;
    const auto start = Clock::now();
    auto fps_start = start;
    long frames = 0, fps_frames = 0;
    double fps = 0.0;
    bool announced = false;
    Clock::time_point ready_at{}, next_frame = start;
    long frames_at_ready = 0;
    constexpr auto kFramePeriod = std::chrono::microseconds(16667);
    while (!glfwWindowShouldClose(win.window) && !app.quit_requested()) {
      profile.begin_frame();
      glfwPollEvents();
      for (Key k : win.events.keys) app.on_key(k);
      win.events.keys.clear();
      if (app.quit_requested()) break;

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      int fb_w = 0, fb_h = 0;
      glfwGetFramebufferSize(win.window, &fb_w, &fb_h);
      if (fb_w < 1 || fb_h < 1) {  // minimised
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        continue;
      }
      const ImVec2 display = ImGui::GetIO().DisplaySize;
      app.frame(display.x, display.y, fps);
      const bool screenshot = app.take_screenshot_request();
      if (screenshot) target.render(fb_w, fb_h);  // the same draw data, as headless draws it
      {
        const FrameProfile::Scope timed(profile, FrameStage::Render);
        UiTarget::render_to_window(fb_w, fb_h);
      }
      {
        const FrameProfile::Scope timed(profile, FrameStage::Present);
        glfwSwapBuffers(win.window);
      }
      queue.tick_frame();
      if (screenshot) {
        const std::string path = screenshot_path(o, app.snapshot().step);
        try {
          image::write_png(path, target.read_rgb());
          std::fprintf(stderr, "gui: screenshot %s (%dx%d) at step %ld\n", path.c_str(), fb_w, fb_h,
                       app.snapshot().step);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "gui: screenshot failed: %s\n", e.what());
        }
        std::fflush(stderr);
      }
      profile.end_frame();
      ++frames;
      ++fps_frames;
      const double w = std::chrono::duration<double>(Clock::now() - fps_start).count();
      if (w >= 1.0) {
        fps = fps_frames / w;
        fps_start = Clock::now();
        fps_frames = 0;
      }
      if (!announced && app.snapshot().version > 0) {
        // The layout is known once a frame with the simulation's snapshot has been drawn.
        std::fprintf(
            stderr,
            "gui: ready (window %.0fx%.0f; play button at %.0f,%.0f; teleop mode at %.0f,%.0f)\n",
            static_cast<double>(display.x), static_cast<double>(display.y),
            static_cast<double>(app.play_button().x), static_cast<double>(app.play_button().y),
            static_cast<double>(app.teleop_button().x), static_cast<double>(app.teleop_button().y));
        std::fflush(stderr);
        announced = true;
        ready_at = Clock::now();
        frames_at_ready = frames;
      }
      if (announced && o.quit_after > 0.0 &&
          Clock::now() - ready_at >= std::chrono::duration<double>(o.quit_after))
        break;
      // 60 frames a second on average, no more: the UI leaves the cores to the simulation. The
      // deadlines are a fixed grid, so a frame that wakes late is made up by the next; a frame
      // more than a period late restarts the grid (no burst of frames after a stall).
      next_frame += kFramePeriod;
      const auto now = Clock::now();
      if (now > next_frame + kFramePeriod) next_frame = now;
      std::this_thread::sleep_until(next_frame);
    }
    const auto end = Clock::now();
    const double seconds = std::chrono::duration<double>(end - start).count();
    const double since_ready =
        announced ? std::chrono::duration<double>(end - ready_at).count() : 0.0;
    worker->stop();
    const WorkerTotals t = worker->totals();
    std::fprintf(
        stderr,
        "gui: quit after %ld frames in %.1f s (%.1f fps; %.1f fps since ready); %ld steps "
        "in %.1f s of stepping (%.1f steps/s, %.0fx real time)\n",
        frames, seconds, frames / std::max(1e-9, seconds),
        since_ready > 0.0 ? static_cast<double>(frames - frames_at_ready) / since_ready : 0.0,
        t.steps, t.busy_seconds, t.steps / std::max(1e-9, t.busy_seconds),
        t.sim_seconds / std::max(1e-9, t.busy_seconds));
    std::fprintf(stderr, "gui: frame time %s\n", profile.summary(true).c_str());
  }
  worker.reset();
}

}  // namespace sar::gui
