#pragma once
/// FrameProfile: where a GUI frame's time goes (per panel). The host and the panels time
/// their stages with FrameProfile::Scope; the profile keeps the last frame's milliseconds per
/// stage and the mean over the last second, for the status bar's tooltip and the quit line.
///
/// GL calls return before llvmpipe has drawn: unsynchronised, a stage's time is what it cost the
/// UI thread, and drawing the GL work queued earlier shows up wherever the driver waits for it
/// (usually the present). With `sync` the profile calls glFinish() at the end of every GL stage,
/// so each stage's time includes its own drawing; that costs the overlap, so fps drop a little.

#include <array>
#include <chrono>
#include <cstddef>
#include <string>

namespace sar::gui {

enum class FrameStage : std::size_t {
  UiBuild,        ///< ImGui's NewFrame ... Render, without the stages below
  View3D,         ///< the 3D view: the scene and overlays into its FBO
  KinectPreview,  ///< the Kinect panel: the preview render and the RGB / depth textures
  PanelTextures,  ///< the cost-map textures of the cost-map panel and the 3D view's floor
  Render,         ///< ImGui's draw data into the window's back buffer
  Present,        ///< the buffer swap
  Other,          ///< the rest of the frame: events, the backends' NewFrame, the screenshot
  Count
};

inline constexpr std::size_t kFrameStages = static_cast<std::size_t>(FrameStage::Count);

/// Short names of the stages, in FrameStage order ("ui", "3d view", ...).
const char* frame_stage_name(FrameStage s);

class FrameProfile {
 public:
  using Clock = std::chrono::steady_clock;

  /// Adds the time from construction to destruction to a stage (glFinish() first when syncing).
  class Scope {
   public:
    Scope(FrameProfile& p, FrameStage s) : p_(p), s_(s), start_(Clock::now()) {}
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    FrameProfile& p_;
    FrameStage s_;
    Clock::time_point start_;
  };

  explicit FrameProfile(bool sync = false) : sync_(sync) {}

  bool sync() const { return sync_; }
  /// Starts a frame (the host, first thing; the wait between frames is not counted).
  void begin_frame();
  /// What GuiApp::frame() took in all: UiBuild gets it less the stages timed inside it.
  void set_ui_total(double ms) { ui_total_ms_ = ms; }
  /// Ends the frame (the host, after the present): Other gets what no stage took.
  void end_frame();
  /// Adds milliseconds to a stage of the current frame.
  void add(FrameStage s, double ms) { current_[index(s)] += ms; }

  /// The mean milliseconds per stage over the frames of the last whole second (or all frames
  /// so far, before the first second is out).
  const std::array<double, kFrameStages>& mean_ms() const { return mean_; }
  /// The same over every frame since the start.
  std::array<double, kFrameStages> overall_mean_ms() const;
  long frames() const { return frames_; }
  /// "ui 1.2, 3d view 3.4, ..., present 0.9 ms" from mean_ms() (or overall_mean_ms()).
  std::string summary(bool overall) const;

 private:
  static std::size_t index(FrameStage s) { return static_cast<std::size_t>(s); }

  bool sync_;
  Clock::time_point frame_start_{};
  double ui_total_ms_ = 0.0;
  std::array<double, kFrameStages> current_{};
  std::array<double, kFrameStages> window_sum_{}, mean_{}, total_{};
  long window_frames_ = 0, frames_ = 0;
  bool first_second_out_ = false;
  Clock::time_point window_start_{};
};

}  // namespace sar::gui
