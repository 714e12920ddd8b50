#include "app/gui/frame_profile.h"

#include <cstdio>

#include "render/gl.h"

namespace sar::gui {

const char* frame_stage_name(FrameStage s) {
  switch (s) {
    case FrameStage::UiBuild:
      return "ui";
    case FrameStage::View3D:
      return "3d view";
    case FrameStage::KinectPreview:
      return "kinect";
    case FrameStage::PanelTextures:
      return "textures";
    case FrameStage::Render:
      return "render";
    case FrameStage::Present:
      return "present";
    case FrameStage::Other:
      return "other";
    case FrameStage::Count:
      break;
  }
  return "?";
}

FrameProfile::Scope::~Scope() {
  // UiBuild is CPU work: nothing of it is waited for.
  if (p_.sync_ && s_ != FrameStage::UiBuild) glFinish();
  p_.add(s_, std::chrono::duration<double, std::milli>(Clock::now() - start_).count());
}

void FrameProfile::begin_frame() {
  current_.fill(0.0);
  ui_total_ms_ = 0.0;
  frame_start_ = Clock::now();
  if (frames_ == 0) window_start_ = frame_start_;
}

void FrameProfile::end_frame() {
  double inside = 0.0;
  for (const FrameStage s :
       {FrameStage::View3D, FrameStage::KinectPreview, FrameStage::PanelTextures})
    inside += current_[index(s)];
  current_[index(FrameStage::UiBuild)] += ui_total_ms_ > inside ? ui_total_ms_ - inside : 0.0;
  double staged = 0.0;
  for (const double ms : current_) staged += ms;
  const double whole =
      std::chrono::duration<double, std::milli>(Clock::now() - frame_start_).count();
  current_[index(FrameStage::Other)] += whole > staged ? whole - staged : 0.0;
  for (std::size_t i = 0; i < kFrameStages; ++i) {
    window_sum_[i] += current_[i];
    total_[i] += current_[i];
  }
  ++window_frames_;
  ++frames_;
  const Clock::time_point now = Clock::now();
  const bool second_out = now - window_start_ >= std::chrono::seconds(1);
  if (second_out || !first_second_out_) {
    for (std::size_t i = 0; i < kFrameStages; ++i)
      mean_[i] = window_sum_[i] / static_cast<double>(window_frames_);
  }
  if (second_out) {
    first_second_out_ = true;
    window_sum_.fill(0.0);
    window_frames_ = 0;
    window_start_ = now;
  }
}

std::array<double, kFrameStages> FrameProfile::overall_mean_ms() const {
  std::array<double, kFrameStages> m{};
  if (frames_ > 0)
    for (std::size_t i = 0; i < kFrameStages; ++i) m[i] = total_[i] / static_cast<double>(frames_);
  return m;
}

std::string FrameProfile::summary(bool overall) const {
  const std::array<double, kFrameStages> m = overall ? overall_mean_ms() : mean_;
  std::string out;
  double sum = 0.0;
  char part[48];
  for (std::size_t i = 0; i < kFrameStages; ++i) {
    std::snprintf(part, sizeof part, "%s%s %.2f", i == 0 ? "" : ", ",
                  frame_stage_name(static_cast<FrameStage>(i)), m[i]);
    out += part;
    sum += m[i];
  }
  std::snprintf(part, sizeof part, " ms (sum %.2f ms%s)", sum, sync_ ? ", synced" : "");
  return out + part;
}

}  // namespace sar::gui
