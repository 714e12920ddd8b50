#include "engine/sensors/camera_effects.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include "engine/core/counter_rng.h"
#include "engine/core/error.h"

namespace sar::sensors {
namespace {

/// A uniform in (0, 1) from 53 bits (never 0: its log is taken).
double unit(std::uint64_t bits) { return unit_interval(bits) + 0x1.0p-54; }

/// A standard normal from two independent words (Box-Muller).
double normal(std::uint64_t a, std::uint64_t b) {
  return std::sqrt(-2.0 * std::log(unit(a))) * std::cos(2.0 * std::numbers::pi * unit(b));
}

struct Preset {
  std::string_view level;
  RgbEffects effects;
};
constexpr Preset kPresets[] = {
    {"clean", {false, 0.0, 0.0, 0.0, 0.0}},
    {"low", {true, 1.5, 0.05, 0.005, 0.05}},
    {"medium", {true, 4.0, 0.2, 0.015, 0.15}},
    {"high", {true, 8.0, 0.5, 0.033, 0.3}},
};

}  // namespace

RgbEffects resolve_rgb_effects(const KinectRgbConfig& c) {
  const Preset* preset = nullptr;
  for (const Preset& p : kPresets)
    if (p.level == c.level) preset = &p;
  if (preset == nullptr)
    throw InputError("kinect.rgb.level: '" + c.level + "' is not one of clean, low, medium, high");
  RgbEffects e = preset->effects;
  if (c.shading >= 0) e.shading = c.shading > 0.5;
  if (c.read_noise >= 0) e.read_noise = c.read_noise;
  if (c.shot_noise >= 0) e.shot_noise = c.shot_noise;
  if (c.exposure_time >= 0) e.exposure_time = c.exposure_time;
  if (c.exposure_jitter >= 0) e.exposure_jitter = c.exposure_jitter;
  return e;
}

void rgb_to_grey(const std::vector<std::uint8_t>& rgb, std::vector<std::uint8_t>& grey) {
  grey.resize(rgb.size() / 3);
  const std::uint8_t* src = rgb.data();
  for (std::uint8_t& g : grey) {
    g = grey_of(src[0], src[1], src[2]);
    src += 3;
  }
}

CameraEffects::CameraEffects(const RgbEffects& effects, const CameraModel& camera,
                             std::uint64_t seed)
    : effects_(effects), camera_(camera), seed_(splitmix64(seed ^ 0xC0FFEE5EEDull)) {}

double CameraEffects::gain(std::uint64_t frame) const {
  if (effects_.exposure_jitter <= 0) return 1.0;
  const std::uint64_t k = splitmix64(seed_ ^ splitmix64(frame));
  return std::exp(effects_.exposure_jitter * normal(splitmix64(k), splitmix64(k + 1)));
}

void CameraEffects::restore(const std::string& state) {
  if (!parse_counter_state(state, seed_, frames_))
    throw InputError("camera effects: '" + state + "' is not a camera state");
}

void CameraEffects::blur(RgbdFrame& frame, const Motion& motion) {
  const double t = effects_.exposure_time;
  if (t <= 0 || (motion.forward == 0 && motion.yaw_rate == 0)) return;
  const Intrinsics& in = camera_.intrinsics;
  const int w = frame.width, h = frame.height;
  // The optical flow over the exposure, per pixel: the base's yaw turns the camera about its
  // vertical axis (and, mounted off the axis, moves it sideways); driving moves it along z.
  const double omega_t = motion.yaw_rate * t;
  const double side_t = -camera_.mount.x() * motion.yaw_rate * t;  // m to the right
  const double forward_t = motion.forward * t;
  scratch_.resize(frame.rgb.size());
  for (int v = 0; v < h; ++v) {
    const double y = (v - in.cy) / in.fy;
    for (int u = 0; u < w; ++u) {
      const double x = (u - in.cx) / in.fx;
      double z = static_cast<double>(frame.depth[static_cast<std::size_t>(v) * w + u]);
      if (std::isnan(z)) z = std::numeric_limits<double>::infinity();
      if (z < camera_.depth_min) z = camera_.depth_min;
      const double inv_z = std::isfinite(z) ? 1.0 / z : 0.0;
      const double du = in.fx * ((1 + x * x) * omega_t + (x * forward_t - side_t) * inv_z);
      const double dv = in.fy * (x * y * omega_t + y * forward_t * inv_z);
      const int samples = 1 + static_cast<int>(std::ceil(std::max(std::abs(du), std::abs(dv))));
      int sum[3] = {0, 0, 0};
      for (int k = 0; k < samples; ++k) {
        const double f = samples == 1 ? 0.0 : static_cast<double>(k) / (samples - 1) - 0.5;
        const int su = std::clamp(static_cast<int>(std::lround(u + f * du)), 0, w - 1);
        const int sv = std::clamp(static_cast<int>(std::lround(v + f * dv)), 0, h - 1);
        const std::uint8_t* p = frame.rgb.data() + (static_cast<std::size_t>(sv) * w + su) * 3;
        sum[0] += p[0];
        sum[1] += p[1];
        sum[2] += p[2];
      }
      std::uint8_t* o = scratch_.data() + (static_cast<std::size_t>(v) * w + u) * 3;
      for (int c = 0; c < 3; ++c)
        o[c] = static_cast<std::uint8_t>((sum[c] + samples / 2) / samples);
    }
  }
  frame.rgb.swap(scratch_);
}

void CameraEffects::apply(RgbdFrame& frame, const Motion& motion) {
  const std::uint64_t n = frames_++;
  blur(frame, motion);
  const double g = gain(n);
  const double read2 = effects_.read_noise * effects_.read_noise;
  const double shot = effects_.shot_noise;
  const bool noisy = read2 > 0 || shot > 0;
  const std::uint64_t key = splitmix64(seed_ ^ splitmix64(n) ^ 0x5EED0F5EEDull);
  const std::size_t pixels = frame.rgb.size() / 3;
  std::uint8_t* p = frame.rgb.data();
  for (std::size_t i = 0; i < pixels; ++i, p += 3) {
    double noise = 0.0;
    double sigma_shot = 0.0;
    if (noisy) {
      const std::uint64_t a = splitmix64(key + 2 * i), b = splitmix64(key + 2 * i + 1);
      noise = normal(a, b);
      // The luminance's shot noise, shared by the channels.
      const double lum = g * (0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]);
      sigma_shot = std::sqrt(shot * lum + read2);
    }
    for (int c = 0; c < 3; ++c) {
      const double s = g * p[c] + sigma_shot * noise;
      p[c] = static_cast<std::uint8_t>(std::clamp(std::lround(s), 0L, 255L));
    }
  }
  rgb_to_grey(frame.rgb, frame.grey);
}

}  // namespace sar::sensors
