#include "engine/sensors/detection_faults.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/counter_rng.h"
#include "engine/core/error.h"
#include "engine/sensors/tag_detector.h"

namespace sar::sensors {
namespace {

/// tag36h11 has 587 codes.
constexpr int kTag36h11Codes = 587;

// Draw numbers within a frame: one per purpose, then per detection.
constexpr std::uint64_t kDropoutDraw = 0, kFalseDraw = 1, kFalseId = 2, kFalseU = 3, kFalseV = 4,
                        kFalseRange = 5, kPerTag = 16;

void set_pair(TagDetection& d, const world::World& world) {
  const world::Tag* t = world.find_tag(d.id);
  d.pair = t != nullptr ? t->pair : -1;
  d.role = t != nullptr ? t->role : world::TagRole::Feature;
}

}  // namespace

DetectionFaults::DetectionFaults(const DetectionConfig& config, const world::World& world,
                                 const CameraModel& camera, std::uint64_t seed)
    : config_(config),
      world_(&world),
      camera_(camera),
      seed_(splitmix64(seed ^ 0xFA017FA017ull)),
      active_(config.miss_rate > 0 || config.false_positive_rate > 0 ||
              config.misclassification_rate > 0 || config.dropout_rate > 0 ||
              config.confirm_frames > 1),
      streak_(world.pairs.size(), 0) {}

double DetectionFaults::uniform(std::uint64_t n, std::uint64_t k) const {
  return counter_uniform(seed_, n * 0x100000001B3ull + k);
}

void DetectionFaults::finish(SensorFrame& frame) {
  std::vector<TagDetection>& tags = frame.tags;
  if (!active_) {
    pairs_in_view(tags, *world_, frame.pairs);
    frame.genuine_pairs = frame.pairs;
    return;
  }
  const std::uint64_t n = frame_++;
  ++counts_.frames;
  // 1. Dropouts.
  bool dropped = false;
  if (dropout_left_ > 0) {
    --dropout_left_;
    dropped = true;
  } else {
    ++counts_.eligible;
    if (config_.dropout_rate > 0 && uniform(n, kDropoutDraw) < config_.dropout_rate) {
      ++counts_.dropouts;
      dropout_left_ = config_.dropout_frames - 1;
      dropped = true;
    }
  }
  if (dropped) {
    ++counts_.dropout_frames;
    tags.clear();
  }
  // 2. Misses and 3. misclassification, each detection by its own draws (keyed by its true id).
  const std::size_t world_tags = world_->tags.size();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < tags.size(); ++i) {
    TagDetection d = tags[i];
    const auto key = kPerTag + 4 * static_cast<std::uint64_t>(d.id);
    ++counts_.detections;
    if (config_.miss_rate > 0 && uniform(n, key) < config_.miss_rate) {
      ++counts_.missed;
      continue;
    }
    ++counts_.classified;
    if (config_.misclassification_rate > 0 && world_tags > 1 &&
        uniform(n, key + 1) < config_.misclassification_rate) {
      // Another world tag, uniformly: skip over the tag's own place in the list.
      auto own =
          static_cast<std::size_t>(std::find_if(world_->tags.begin(), world_->tags.end(),
                                                [&](const world::Tag& t) { return t.id == d.id; }) -
                                   world_->tags.begin());
      auto pick =
          static_cast<std::size_t>(uniform(n, key + 2) * static_cast<double>(world_tags - 1));
      pick = std::min(pick, world_tags - 2);
      if (own < world_tags && pick >= own) ++pick;
      d.id = world_->tags[pick].id;
      d.genuine = false;
      set_pair(d, *world_);
      ++counts_.misclassified;
    }
    tags[kept++] = d;
  }
  tags.resize(kept);
  // 4. A false positive.
  if (!dropped && config_.false_positive_rate > 0 &&
      uniform(n, kFalseDraw) < config_.false_positive_rate) {
    ++counts_.false_positives;
    int id = -1;
    if (config_.false_positive_ids == "world") {
      if (world_tags > 0) {
        const auto pick = std::min(
            world_tags - 1,
            static_cast<std::size_t>(uniform(n, kFalseId) * static_cast<double>(world_tags)));
        id = world_->tags[pick].id;
      }
    } else {
      const int any =
          std::min(kTag36h11Codes - 1, static_cast<int>(uniform(n, kFalseId) * kTag36h11Codes));
      if (world_->find_tag(any) != nullptr) id = any;
    }
    if (id >= 0) {
      ++counts_.false_kept;
      const Intrinsics& in = camera_.intrinsics;
      TagDetection d;
      d.id = id;
      set_pair(d, *world_);
      d.genuine = false;
      d.center_px = {uniform(n, kFalseU) * (in.width - 1), uniform(n, kFalseV) * (in.height - 1)};
      const double range = 1.0 + 4.0 * uniform(n, kFalseRange);
      const Eigen::Vector3d ray((d.center_px.x() - in.cx) / in.fx,
                                (d.center_px.y() - in.cy) / in.fy, 1.0);
      d.position_optical = range * ray.normalized();
      d.distance = range;
      d.bearing = std::atan2(-d.position_optical.x(), d.position_optical.z());
      const double half = 4.0;  // a small quad around the point, apriltag's corner order
      d.corners_px = {Eigen::Vector2d(d.center_px.x() - half, d.center_px.y() + half),
                      Eigen::Vector2d(d.center_px.x() + half, d.center_px.y() + half),
                      Eigen::Vector2d(d.center_px.x() + half, d.center_px.y() - half),
                      Eigen::Vector2d(d.center_px.x() - half, d.center_px.y() - half)};
      d.decision_margin = std::nan("");
      tags.push_back(d);
    }
  }
  std::stable_sort(tags.begin(), tags.end(),
                   [](const TagDetection& a, const TagDetection& b) { return a.id < b.id; });
  // 5. Pairs, genuine pairs, and the confirmation.
  pairs_in_view(tags, *world_, frame.pairs);
  frame.genuine_pairs.clear();
  const auto genuine = [&](int id) {
    return std::any_of(tags.begin(), tags.end(),
                       [id](const TagDetection& d) { return d.id == id && d.genuine; });
  };
  std::vector<int> in_view(world_->pairs.size(), 0);
  for (const int p : frame.pairs) in_view[static_cast<std::size_t>(p)] = 1;
  for (std::size_t p = 0; p < streak_.size(); ++p) streak_[p] = in_view[p] ? streak_[p] + 1 : 0;
  std::size_t out = 0;
  for (const int p : frame.pairs) {
    if (streak_[static_cast<std::size_t>(p)] < config_.confirm_frames) {
      ++counts_.pairs_held_back;
      continue;
    }
    frame.pairs[out++] = p;
    const world::TagPair& pr = world_->pairs[static_cast<std::size_t>(p)];
    if (genuine(pr.feature_id) && genuine(pr.target_id)) frame.genuine_pairs.push_back(p);
  }
  frame.pairs.resize(out);
}

std::string DetectionFaults::state() const {
  std::ostringstream s;
  s << seed_ << ' ' << frame_ << ' ' << dropout_left_;
  for (const int k : streak_) s << ' ' << k;
  return s.str();
}

void DetectionFaults::restore(const std::string& state) {
  std::istringstream in(state);
  std::uint64_t seed = 0, frame = 0;
  int left = 0;
  std::vector<int> streak(streak_.size(), 0);
  in >> seed >> frame >> left;
  for (int& k : streak) in >> k;
  std::string rest;
  if (in.fail() || (in >> rest) || left < 0)
    throw InputError("detection faults: '" + state + "' is not a fault state of this world");
  seed_ = seed;
  frame_ = frame;
  dropout_left_ = left;
  streak_ = streak;
}

std::string SensorStreams::join() const {
  std::string out = noise;
  if (!camera.empty()) out += "\ncamera " + camera;
  if (!faults.empty()) out += "\nfaults " + faults;
  return out;
}

SensorStreams SensorStreams::split(const std::string& text) {
  SensorStreams s;
  std::istringstream in(text);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (first) {
      s.noise = line;
      first = false;
      continue;
    }
    if (line.rfind("camera ", 0) == 0)
      s.camera = line.substr(7);
    else if (line.rfind("faults ", 0) == 0)
      s.faults = line.substr(7);
    else
      throw InputError("sensors: unknown random stream '" + line + "'");
  }
  return s;
}

}  // namespace sar::sensors
