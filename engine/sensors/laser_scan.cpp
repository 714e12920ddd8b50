#include "engine/sensors/laser_scan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace sar::sensors {

ScanGeometry::ScanGeometry(const CameraModel& camera, const ScanConfig& scan)
    : camera_(camera), config_(scan), width_(camera.intrinsics.width) {
  const Intrinsics& k = camera.intrinsics;
  // depthimage_to_laserscan: offset = (int)(cy - scan_height / 2), rows offset .. offset + h - 1.
  rows_ = std::min(scan.scan_height, k.height);
  first_row_ = std::clamp(static_cast<int>(k.cy - rows_ / 2.0), 0, k.height - rows_);
  bearings_.resize(static_cast<std::size_t>(width_));
  for (int i = 0; i < width_; ++i)
    bearings_[static_cast<std::size_t>(i)] = -std::atan((column(i) - k.cx) / k.fx);
}

void ScanGeometry::init(LaserScan& scan) const {
  scan.angle_min = bearings_.front();
  scan.angle_max = bearings_.back();
  scan.angle_increment = width_ > 1 ? (scan.angle_max - scan.angle_min) / (width_ - 1) : 0.0;
  scan.range_min = config_.range_min;
  scan.range_max = config_.range_max;
  scan.bearings = bearings_;
  scan.ranges.assign(static_cast<std::size_t>(width_), std::numeric_limits<float>::infinity());
}

void ScanGeometry::from_depth(const RgbdFrame& frame, LaserScan& scan) const {
  if (scan.ranges.size() != static_cast<std::size_t>(width_)) init(scan);
  const Intrinsics& k = camera_.intrinsics;
  const double lo = config_.range_min, hi = config_.range_max;
  for (int i = 0; i < width_; ++i) {
    const int u = column(i);
    const double slope = (u - k.cx) / k.fx;  // x / z
    const double stretch = std::sqrt(1.0 + slope * slope);
    double best = std::numeric_limits<double>::infinity();
    bool near = false;
    for (int v = first_row_; v < first_row_ + rows_; ++v) {
      const float z = frame.depth_at(u, v);
      if (std::isnan(z)) continue;
      const double r = static_cast<double>(z) * stretch;  // -inf stays -inf
      if (r < lo)
        near = true;
      else if (r <= hi && r < best)
        best = r;
    }
    if (near && std::isinf(best)) best = -std::numeric_limits<double>::infinity();
    scan.ranges[static_cast<std::size_t>(i)] = static_cast<float>(best);
  }
}

void sector_means(const LaserScan& scan, int sectors, std::vector<double>& out) {
  out.assign(static_cast<std::size_t>(sectors), 0.0);
  // Beam counts per sector: on the stack for any sensible sector count (the paper's is 11).
  constexpr int kStackSectors = 64;
  std::array<int, kStackSectors> stack_counts{};
  std::vector<int> heap_counts;
  if (sectors > kStackSectors) heap_counts.assign(static_cast<std::size_t>(sectors), 0);
  int* const counts = sectors > kStackSectors ? heap_counts.data() : stack_counts.data();
  const double lo = scan.bearings.front(), span = scan.bearings.back() - lo;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const float r = scan.ranges[i];
    if (!std::isfinite(r) && !(r < 0.0f)) continue;  // +inf, NaN: no return
    const double t = span > 0.0 ? (scan.bearings[i] - lo) / span : 0.0;
    const int s = std::clamp(static_cast<int>(t * sectors), 0, sectors - 1);
    out[static_cast<std::size_t>(s)] += std::isfinite(r) ? static_cast<double>(r) : scan.range_min;
    ++counts[static_cast<std::size_t>(s)];
  }
  for (int s = 0; s < sectors; ++s) {
    const auto i = static_cast<std::size_t>(s);
    out[i] = counts[i] > 0 ? out[i] / counts[i] : scan.range_max;
  }
}

}  // namespace sar::sensors
