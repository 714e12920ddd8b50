#include "engine/sensors/detection_rates.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <tuple>

#include "engine/core/error.h"
#include "engine/core/yaml_reader.h"

namespace sar::sensors {
namespace {

constexpr const char* kHeader = "level,motion,distance_m,angle_deg,tag_size_m,trials,detected,rate";

/// The cell below x in g and the weight of the one above (clamped to the grid).
std::pair<std::size_t, double> bracket(const std::vector<double>& g, double x) {
  if (g.size() == 1 || x <= g.front()) return {0, 0.0};
  if (x >= g.back()) return {g.size() - 2, 1.0};
  const std::size_t hi =
      static_cast<std::size_t>(std::upper_bound(g.begin(), g.end(), x) - g.begin());
  const std::size_t lo = hi - 1;
  return {lo, (x - g[lo]) / (g[hi] - g[lo])};
}

}  // namespace

MotionKind motion_kind(const Motion& m) {
  if (std::abs(m.yaw_rate) >= 0.2) return MotionKind::Turn;
  if (std::abs(m.forward) >= 0.05) return MotionKind::Forward;
  return MotionKind::Still;
}

const char* motion_kind_name(MotionKind k) {
  switch (k) {
    case MotionKind::Still:
      return "still";
    case MotionKind::Forward:
      return "forward";
    case MotionKind::Turn:
      return "turn";
  }
  return "?";
}

DetectionRates::DetectionRates(std::vector<RateCell> cells, double tag_size,
                               const std::string& source)
    : cells_(std::move(cells)), tag_size_(tag_size), source_(source) {
  const std::string where = source.empty() ? "detection rates" : source;
  if (cells_.empty()) throw InputError(where + ": no cells");
  if (!(tag_size > 0)) throw InputError(where + ": the tag size must be positive");
  for (const RateCell& c : cells_) {
    if (std::find(levels_.begin(), levels_.end(), c.level) == levels_.end())
      levels_.push_back(c.level);
    if (std::find(distances_.begin(), distances_.end(), c.distance) == distances_.end())
      distances_.push_back(c.distance);
    if (std::find(angles_.begin(), angles_.end(), c.angle_deg) == angles_.end())
      angles_.push_back(c.angle_deg);
  }
  std::sort(distances_.begin(), distances_.end());
  std::sort(angles_.begin(), angles_.end());
  const auto level_index = [&](const std::string& l) {
    return static_cast<std::size_t>(std::find(levels_.begin(), levels_.end(), l) - levels_.begin());
  };
  std::sort(cells_.begin(), cells_.end(), [&](const RateCell& a, const RateCell& b) {
    return std::make_tuple(level_index(a.level), static_cast<int>(a.motion), a.distance,
                           a.angle_deg) < std::make_tuple(level_index(b.level),
                                                          static_cast<int>(b.motion), b.distance,
                                                          b.angle_deg);
  });
  const std::size_t expect = levels_.size() * 3 * distances_.size() * angles_.size();
  if (cells_.size() != expect)
    throw InputError(where + ": " + std::to_string(cells_.size()) + " cells, but " +
                     std::to_string(levels_.size()) + " levels x 3 motions x " +
                     std::to_string(distances_.size()) + " distances x " +
                     std::to_string(angles_.size()) + " angles make " + std::to_string(expect) +
                     " (each once)");
  for (std::size_t l = 0; l < levels_.size(); ++l)
    for (int m = 0; m < 3; ++m)
      for (std::size_t i = 0; i < distances_.size(); ++i)
        for (std::size_t j = 0; j < angles_.size(); ++j) {
          const RateCell& c = at(l, static_cast<MotionKind>(m), i, j);
          if (c.level != levels_[l] || static_cast<int>(c.motion) != m ||
              c.distance != distances_[i] || c.angle_deg != angles_[j])
            throw InputError(where + ": the cell " + levels_[l] + "," +
                             motion_kind_name(static_cast<MotionKind>(m)) + "," +
                             format_number(distances_[i]) + "," + format_number(angles_[j]) +
                             " is missing or repeated");
        }
}

const RateCell& DetectionRates::at(std::size_t level, MotionKind motion, std::size_t i,
                                   std::size_t j) const {
  const std::size_t per_motion = distances_.size() * angles_.size();
  return cells_[(level * 3 + static_cast<std::size_t>(motion)) * per_motion + i * angles_.size() +
                j];
}

bool DetectionRates::has_level(const std::string& level) const {
  return std::find(levels_.begin(), levels_.end(), level) != levels_.end();
}

double DetectionRates::rate(const std::string& level, MotionKind motion, double distance,
                            double angle, double size) const {
  const auto l =
      static_cast<std::size_t>(std::find(levels_.begin(), levels_.end(), level) - levels_.begin());
  if (l == levels_.size())
    throw InputError((source_.empty() ? "detection rates" : source_) + ": no level '" + level +
                     "' was measured");
  const double d = distance * tag_size_ / size;
  const double a = std::abs(angle) * 180.0 / std::numbers::pi;
  const auto [i, wi] = bracket(distances_, d);
  const auto [j, wj] = bracket(angles_, a);
  const std::size_t i1 = std::min(i + 1, distances_.size() - 1);
  const std::size_t j1 = std::min(j + 1, angles_.size() - 1);
  const double r00 = at(l, motion, i, j).rate(), r01 = at(l, motion, i, j1).rate();
  const double r10 = at(l, motion, i1, j).rate(), r11 = at(l, motion, i1, j1).rate();
  return (1 - wi) * ((1 - wj) * r00 + wj * r01) + wi * ((1 - wj) * r10 + wj * r11);
}

std::string DetectionRates::to_csv() const {
  std::ostringstream out;
  out << kHeader << "\n";
  for (const RateCell& c : cells_)
    out << c.level << "," << motion_kind_name(c.motion) << "," << format_number(c.distance) << ","
        << format_number(c.angle_deg) << "," << format_number(tag_size_) << "," << c.trials << ","
        << c.detected << "," << format_number(c.rate()) << "\n";
  return out.str();
}

DetectionRates DetectionRates::parse(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  std::vector<RateCell> cells;
  double size = -1;
  const auto fail = [&](const std::string& why) { throw input_error(source, number, why); };
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number == 1) {
      if (line != kHeader) fail("the header must be " + std::string(kHeader));
      continue;
    }
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) f.push_back(cell);
    if (f.size() != 8) fail("expected 8 columns, got " + std::to_string(f.size()));
    RateCell c;
    c.level = f[0];
    if (f[1] == "still")
      c.motion = MotionKind::Still;
    else if (f[1] == "forward")
      c.motion = MotionKind::Forward;
    else if (f[1] == "turn")
      c.motion = MotionKind::Turn;
    else
      fail("motion '" + f[1] + "' is not one of still, forward, turn");
    const auto number_at = [&](std::size_t k, const char* what) {
      try {
        std::size_t used = 0;
        const double v = std::stod(f[k], &used);
        if (used != f[k].size() || !std::isfinite(v)) throw std::invalid_argument(what);
        return v;
      } catch (const std::exception&) {
        fail(std::string(what) + " '" + f[k] + "' is not a number");
      }
      return 0.0;
    };
    c.distance = number_at(2, "distance_m");
    c.angle_deg = number_at(3, "angle_deg");
    const double s = number_at(4, "tag_size_m");
    const double trials = number_at(5, "trials"), detected = number_at(6, "detected");
    if (c.distance <= 0 || c.angle_deg < 0 || c.angle_deg > 90)
      fail("distance must be positive and the angle within [0, 90] degrees");
    if (trials < 1 || detected < 0 || detected > trials || trials != std::floor(trials) ||
        detected != std::floor(detected))
      fail("trials and detected must be counts, detected <= trials");
    if (size >= 0 && s != size) fail("every row must name the same tag_size_m");
    size = s;
    c.trials = static_cast<int>(trials);
    c.detected = static_cast<int>(detected);
    cells.push_back(c);
  }
  if (number == 0) fail("empty file");
  try {
    return DetectionRates(std::move(cells), size, source);
  } catch (const InputError& e) {
    throw InputError(e.what());
  }
}

DetectionRates DetectionRates::load(const std::string& path) {
  return parse(read_text_file(path, "detection rates"), path);
}

}  // namespace sar::sensors
