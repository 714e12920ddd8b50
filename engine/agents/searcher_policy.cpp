#include "engine/agents/searcher_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/binary_io.h"
#include "engine/core/error.h"
#include "engine/learning/boltzmann.h"

namespace sar::agents {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kArrived = 0.25;   // m of path left: the robot stands on the goal
constexpr double kProgress = 0.05;  // m: a path this much shorter than before is progress
constexpr double kAimRadius = 0.3;  // m: a goal lives while a frontier cell lies this near its aim
constexpr double kApproachRadius = 1.0;   // m: how far from a frontier cell its goal may lie
constexpr double kRetryArea = 0.25;       // m^2 of newly searched area that clears the blacklist
constexpr double kPairWorldRadius = 2.0;  // m: "near" where the world gives no victim radius
constexpr int kLooks = 6;                 // L60 turns: a full circle
constexpr int kMaxTries = 64;             // goals tried in one step before giving up for the step
// Cells left to search near a feature below which it counts as searched: fewer than a small
// victim tag's width (0.1 m, 2 cells at 5 cm) leaves nowhere for one to be.
constexpr std::size_t kMinUnsearched = 2;

Eigen::Vector2d direction(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }

// The episode memory's fields (episode_memory): cells as i32 x, y; vectors as u64 count then
// f64 each; flags as one byte.
void write_cell(BinaryWriter& out, const Eigen::Vector2i& c) {
  out.i32(c.x());
  out.i32(c.y());
}

void write_vector(BinaryWriter& out, const Eigen::VectorXd& v) {
  out.u(static_cast<std::uint64_t>(v.size()), 8);
  for (Eigen::Index i = 0; i < v.size(); ++i) out.f64(v[i]);
}

void write_cells(BinaryWriter& out, const std::vector<Eigen::Vector2i>& cells) {
  out.u(cells.size(), 8);
  for (const Eigen::Vector2i& c : cells) write_cell(out, c);
}

/// Reads what the writers above wrote, checking it against the map and the candidates' width.
class MemoryReader {
 public:
  MemoryReader(const std::string& bytes, const std::string& where,
               const mapping::GridGeometry& grid)
      : in_(bytes, 0, bytes.size(), where, "searcher memory"), grid_(grid) {}

  BinaryReader& in() { return in_; }
  [[noreturn]] void fail(const std::string& why) const { in_.fail(why); }

  bool flag(const char* field) {
    const std::uint64_t v = in_.u(1, field);
    if (v > 1) fail(std::string("'") + field + "' is " + std::to_string(v) + ", not 0 or 1");
    return v == 1;
  }
  int count(const char* field) {
    const std::int64_t v = in_.i32(field);
    if (v < 0) fail(std::string("'") + field + "' is negative");
    return static_cast<int>(v);
  }
  double finite(const char* field) {
    const double v = in_.f64(field);
    if (!std::isfinite(v)) fail(std::string("'") + field + "' is not a finite number");
    return v;
  }
  /// A cell of the map; with none_allowed, also (-1, -1).
  Eigen::Vector2i cell(const char* field, bool none_allowed = false) {
    const int x = in_.i32(field), y = in_.i32(field);
    if (!grid_.contains(x, y) && !(none_allowed && x == -1 && y == -1))
      fail(std::string("'") + field + "' (" + std::to_string(x) + ", " + std::to_string(y) +
           ") is not a cell of the map");
    return {x, y};
  }
  std::vector<Eigen::Vector2i> cells(const char* field) {
    std::vector<Eigen::Vector2i> v(in_.count(field, 8));
    for (Eigen::Vector2i& c : v) c = cell(field);
    return v;
  }
  /// A vector of `size` finite numbers.
  Eigen::VectorXd vector(const char* field, Eigen::Index size) {
    const std::uint64_t n = in_.count(field, 8);
    if (n != static_cast<std::uint64_t>(size))
      fail(std::string("'") + field + "' has " + std::to_string(n) + " entries, not " +
           std::to_string(size));
    Eigen::VectorXd v(size);
    for (Eigen::Index i = 0; i < size; ++i) v[i] = finite(field);
    return v;
  }

 private:
  BinaryReader in_;
  mapping::GridGeometry grid_;
};

int growth_cells(const mapping::Costmap& map) {
  return static_cast<int>(std::ceil(kRetryArea / (map.resolution() * map.resolution())));
}

}  // namespace

SearcherPolicy::SearcherPolicy(learning::GoalLearner* learner, const world::World& world,
                               const Config& config, Mode mode, bool learn)
    : learner_(learner),
      world_(world),
      config_(config),
      mode_(mode),
      learn_(learn && mode == Mode::Learned && learner != nullptr),
      search_world_(world.has_victim_tags()),
      radius_(world.victim_radius > 0.0 ? world.victim_radius : kPairWorldRadius),
      driver_(config),
      finder_(mapping::FrontierParams{config.frontier.min_cluster_size,
                                      config.robot.radius + config.frontier.inflation_margin +
                                          config.frontier.clearance_distance}),
      explore_finder_(finder_.params()) {
  if (mode == Mode::Learned && learner == nullptr)
    throw LogicError("searcher: the learned searcher needs its network (GoalLearner)");
  if (learner != nullptr && learner->inputs() != kInputs)
    throw LogicError("searcher: the network has " + std::to_string(learner->inputs()) +
                     " inputs, the candidates " + std::to_string(kInputs));
}

double SearcherPolicy::search_range() const {
  return search_world_ ? config_.frontier.search_range : 0.0;
}

std::optional<Judgements> SearcherPolicy::feature_judgements() const {
  if (mode_ != Mode::Learned) return std::nullopt;
  return judgements_;
}

void SearcherPolicy::reset_episode() {
  // The option in progress ends with the episode: learned as final when the episode ended with
  // every victim found or the searcher's own stop, dropped when it was cut short (no value of
  // what would have followed is known).
  const bool complete = found_ > 0 && found_ >= world_.valid_pair_count();
  if (learn_ && complete) {
    if (goal_) end_option(OptionEnd::Victim);
    if (pending_) {
      pending_->terminal = true;
      learner_->update(*pending_);
    }
  }
  pending_.reset();
  goal_.reset();
  driver_.reset();
  features_.clear();
  victims_seen_.clear();
  victim_ids_.clear();
  candidates_.clear();
  chosen_ = -1;
  path_.clear();
  blacklist_.clear();
  known_at_clear_ = -1;
  look_turns_left_ = 0;
  looked_ = false;
  done_ = false;
  steps_ = 0;
  found_ = 0;
  judgements_ = {};
  option_ends_ = {};
}

bool SearcherPolicy::still_to_search(const Eigen::Vector2i& aim) const {
  const mapping::Costmap& map = *map_;
  const mapping::Costmap& seen = *seen_;
  if (map.at(aim.x(), aim.y()) == mapping::Costmap::kFree &&
      seen.at(aim.x(), aim.y()) == mapping::Costmap::kUnknown)
    return true;
  return finder_.frontier_near(aim, kAimRadius) ||
         (search_world_ && explore_finder_.frontier_near(aim, kAimRadius));
}

bool SearcherPolicy::blacklisted(const Eigen::Vector2i& goal) const {
  const double r = config_.frontier.blacklist_radius / config_.mapping.resolution;
  for (const Eigen::Vector2i& b : blacklist_)
    if ((b - goal).cast<double>().norm() <= r) return true;
  return false;
}

void SearcherPolicy::remember(const sensors::Observation& obs) {
  for (const sensors::TagDetection& d : obs.tags) {
    const world::TagKind kind = world::tag_kind(d.id);
    if (kind == world::TagKind::PairTag) continue;
    // Where the frame that saw it put it; from the step's end pose when that is not known.
    const Eigen::Vector2d at =
        d.floor_position.allFinite()
            ? d.floor_position
            : Eigen::Vector2d(obs.pose.position() +
                              d.distance * direction(obs.pose.yaw + d.bearing));
    if (kind == world::TagKind::Victim) {
      if (std::find(victim_ids_.begin(), victim_ids_.end(), d.id) == victim_ids_.end()) {
        victim_ids_.push_back(d.id);
        victims_seen_.push_back(at);
      }
      continue;
    }
    if (features_.count(d.id) != 0) continue;
    Feature f;
    f.id = d.id;
    f.feature_class = world::feature_class_of(d.id);
    f.position = at;
    if (mode_ == Mode::Oracle)
      f.probability = world::kFeatureClasses[f.feature_class].predictive ? 1.0 : 0.0;
    else
      f.probability = learner_->victim_probability(f.feature_class);
    // The classifier is judged, and in training taught, on the ground truth of a genuine sighting.
    const world::Tag* tag = d.genuine ? world_.find_tag(d.id) : nullptr;
    if (tag != nullptr) {
      const bool truth = world_.victims_near(*tag, radius_) > 0;
      const bool said = f.probability > 0.5;
      (said ? (truth ? judgements_.true_positives : judgements_.false_positives)
            : (truth ? judgements_.false_negatives : judgements_.true_negatives))++;
      if (learn_ && training_) learner_->learn_victim(f.feature_class, truth);
    }
    features_.emplace(d.id, f);
  }
}

std::vector<std::pair<double, Eigen::Vector2i>> SearcherPolicy::unsearched_near(
    const Feature& f, std::size_t enough) const {
  const mapping::Costmap& map = *map_;
  const mapping::Costmap& seen = *seen_;
  std::vector<std::pair<double, Eigen::Vector2i>> out;
  const mapping::GridGeometry& g = map.geometry();
  const auto centre = g.world_to_cell(f.position);
  if (centre) {
    const int r = static_cast<int>(std::ceil(radius_ / g.resolution));
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const int x = centre->x() + dx, y = centre->y() + dy;
        if (!g.contains(x, y) || map.at(x, y) != mapping::Costmap::kFree ||
            seen.at(x, y) != mapping::Costmap::kUnknown)
          continue;
        const double d = (map.cell_to_world(x, y) - f.position).norm();
        if (d <= radius_) out.emplace_back(d, Eigen::Vector2i(x, y));
        if (out.size() >= enough) return out;
      }
  }
  // The frontiers within the radius: of the searched area, and of the map (what lies beyond).
  for (const mapping::FrontierFinder* finder : {&finder_, &explore_finder_}) {
    if (finder == &explore_finder_ && !search_world_) continue;
    for (const Eigen::Vector2i& c : finder->cells()) {
      const double d = (map.cell_to_world(c.x(), c.y()) - f.position).norm();
      if (d <= radius_) out.emplace_back(d, c);
      if (out.size() >= enough) return out;
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.first < b.first ||
           (a.first == b.first && (a.second.y() < b.second.y() ||
                                   (a.second.y() == b.second.y() && a.second.x() < b.second.x())));
  });
  return out;
}

void SearcherPolicy::resolve_features() {
  for (auto& [id, f] : features_) {
    if (f.resolved) continue;
    bool victim = false;
    for (const Eigen::Vector2d& v : victims_seen_)
      if ((v - f.position).norm() <= radius_) victim = true;
    f.resolved = victim || unsearched_near(f, kMinUnsearched).size() < kMinUnsearched;
    // Outside training the classifier learns from what the search found there: a victim seen
    // near the feature, or its surroundings searched without one.
    if (f.resolved && learn_ && !training_ && f.feature_class >= 0)
      learner_->learn_victim(f.feature_class, victim);
  }
}

void SearcherPolicy::end_option(OptionEnd why) {
  if (goal_) ++option_ends_[static_cast<std::size_t>(why)];
  if (goal_ && learn_)
    pending_ = learning::OptionTransition{goal_->inputs, option_reward_, option_steps_, {}, false};
  goal_.reset();
  driver_.release();
}

std::optional<SearcherPolicy::OptionEnd> SearcherPolicy::option_over() {
  if (found_ > option_found_) return OptionEnd::Victim;
  if (option_steps_ >= config_.searcher.option_steps) return OptionEnd::Long;
  if (bumps_ >= config_.frontier.bump_limit) {
    blacklist_.push_back(goal_->goal);
    return OptionEnd::GivenUp;
  }
  if (goal_->kind == Candidate::Kind::FeatureView) {
    // Lives while its feature is unresolved and its aim is still to be searched.
    const auto it = features_.find(goal_->feature);
    if (it == features_.end() || it->second.resolved || !still_to_search(goal_->aim))
      return OptionEnd::Searched;
    return std::nullopt;
  }
  const mapping::FrontierFinder& finder =
      goal_->kind == Candidate::Kind::Explore ? explore_finder_ : finder_;
  if (!finder.frontier_near(goal_->aim, kAimRadius)) return OptionEnd::Searched;
  return std::nullopt;
}

std::optional<std::pair<Eigen::Vector2i, Eigen::Vector2i>> SearcherPolicy::goal_near(
    const mapping::Costmap& map, const Eigen::Vector2i& cell, double radius) const {
  const mapping::PathPlanner& planner = driver_.planner();
  const mapping::GridGeometry& g = map.geometry();
  const int r = static_cast<int>(std::ceil(radius / g.resolution));
  std::optional<std::pair<Eigen::Vector2i, Eigen::Vector2i>> best;
  int best_d2 = r * r + 1;
  double best_cost = kInf;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const int d2 = dx * dx + dy * dy;
      if (d2 > best_d2 || !g.contains(cell.x() + dx, cell.y() + dy)) continue;
      const Eigen::Vector2i c(cell.x() + dx, cell.y() + dy);
      const double cost = planner.cost_to(c);
      if (!std::isfinite(cost) || !planner.traversable(map, c.x(), c.y())) continue;
      if (d2 < best_d2 || cost < best_cost) {
        best = std::make_pair(c, cell);
        best_d2 = d2;
        best_cost = cost;
      }
    }
  return best;
}

std::optional<SearcherPolicy::Candidate> SearcherPolicy::view_of(const mapping::Costmap& map,
                                                                 const Feature& f) const {
  // What is left to search within the radius of the feature, nearest first: the first place
  // whose goal is not given up on.
  constexpr std::size_t kTries = 8;
  const std::vector<std::pair<double, Eigen::Vector2i>> near = unsearched_near(f);
  const std::size_t step = std::max<std::size_t>(1, near.size() / kTries);
  for (std::size_t i = 0; i < near.size(); i += step) {
    const auto goal = goal_near(map, near[i].second, kApproachRadius);
    if (!goal || blacklisted(goal->first)) continue;
    Candidate c;
    c.kind = Candidate::Kind::FeatureView;
    c.goal = goal->first;
    c.aim = goal->second;
    c.feature = f.id;
    c.cost = driver_.planner().cost_to(c.goal);
    return c;
  }
  return std::nullopt;
}

void SearcherPolicy::fill_inputs(Candidate& c, const Pose2& pose,
                                 const mapping::Costmap& map) const {
  Eigen::VectorXd& x = c.inputs;
  x = Eigen::VectorXd::Zero(kInputs);
  x[10] = static_cast<double>(steps_) / 1000.0;
  x[11] = found_ / 5.0;
  if (c.kind == Candidate::Kind::Stop) {
    x[9] = 1.0;
    return;
  }
  const double res = map.resolution();
  x[0] = c.cost / 10.0;
  const mapping::FrontierFinder& finder =
      c.kind == Candidate::Kind::Explore ? explore_finder_ : finder_;
  const int cluster = finder.cluster_at(c.aim.x(), c.aim.y());
  if (cluster >= 0)
    x[1] = std::min(finder.frontiers()[static_cast<std::size_t>(cluster)].size * res / 5.0, 2.0);
  x[12] = c.kind == Candidate::Kind::Explore ? 1.0 : 0.0;
  x[2] = c.kind == Candidate::Kind::FeatureView ? 1.0 : 0.0;
  const Eigen::Vector2d at = map.cell_to_world(c.goal.x(), c.goal.y());
  if (!config_.searcher.blind) {
    std::array<int, world::kFeatureClassCount> counts{};
    double p = 0.0;
    for (const auto& [id, f] : features_) {
      if (f.resolved || f.feature_class < 0 || (f.position - at).norm() > radius_) continue;
      ++counts[static_cast<std::size_t>(f.feature_class)];
      p = std::max(p, f.probability);
    }
    for (int k = 0; k < world::kFeatureClassCount; ++k)
      x[3 + k] = std::min(counts[static_cast<std::size_t>(k)], 2) / 2.0;
    x[7] = p;
  }
  const Eigen::Vector2d to = at - pose.position();
  x[8] = std::abs(wrap_angle(std::atan2(to.y(), to.x()) - pose.yaw)) / kPi;
}

std::vector<SearcherPolicy::Candidate> SearcherPolicy::clusters_of(
    const mapping::FrontierFinder& finder, Candidate::Kind kind,
    const mapping::Costmap& map) const {
  const mapping::PathPlanner& planner = driver_.planner();
  std::vector<Candidate> clusters;
  const std::vector<Eigen::Vector2i>& cells = finder.cells();
  // Approached (the reachable cell nearest the cluster) only when no cluster's own goal can be
  // reached, and only on the searched area.
  for (const bool approaching : {false, true}) {
    if (approaching && kind == Candidate::Kind::Explore) break;
    for (const mapping::Frontier& f : finder.frontiers()) {
      const bool reachable = f.has_goal && std::isfinite(planner.cost_to(f.goal));
      Candidate c;
      c.kind = kind;
      if (!approaching && reachable) {
        c.goal = f.goal;
        // The cluster's cell nearest its goal: the goal lives while the frontier there does.
        double best = kInf;
        for (int i = f.first; i < f.first + f.size; ++i) {
          const double d = (cells[static_cast<std::size_t>(i)] - f.goal).cast<double>().norm();
          if (d < best) {
            best = d;
            c.aim = cells[static_cast<std::size_t>(i)];
          }
        }
      } else if (approaching && !reachable) {
        std::optional<std::pair<Eigen::Vector2i, Eigen::Vector2i>> near;
        for (int i = f.first; i < f.first + f.size && !near; i += std::max(1, f.size / 8))
          near = goal_near(map, cells[static_cast<std::size_t>(i)], kApproachRadius);
        if (!near) continue;
        c.goal = near->first;
        c.aim = near->second;
      } else {
        continue;
      }
      if (blacklisted(c.goal)) continue;
      c.cost = planner.cost_to(c.goal);
      clusters.push_back(std::move(c));
    }
    if (!clusters.empty()) break;
  }
  std::sort(clusters.begin(), clusters.end(),
            [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  if (clusters.size() > static_cast<std::size_t>(config_.searcher.max_candidates))
    clusters.resize(static_cast<std::size_t>(config_.searcher.max_candidates));
  return clusters;
}

void SearcherPolicy::build_candidates(const mapping::Costmap& map, const Eigen::Vector2i& robot,
                                      const Pose2& pose) {
  driver_.planner().sweep(map, robot);
  candidates_ = clusters_of(finder_, Candidate::Kind::Frontier, map);
  chosen_ = -1;
  if (search_world_)
    for (Candidate& c : clusters_of(explore_finder_, Candidate::Kind::Explore, map))
      candidates_.push_back(std::move(c));
  for (const auto& [id, f] : features_) {
    if (f.resolved) continue;
    if (std::optional<Candidate> v = view_of(map, f)) candidates_.push_back(std::move(*v));
  }
  if (!candidates_.empty() && mode_ == Mode::Learned && config_.episode.victims == "unknown") {
    Candidate stop;
    stop.kind = Candidate::Kind::Stop;
    candidates_.push_back(stop);
  }
  for (Candidate& c : candidates_) fill_inputs(c, pose, map);
}

int SearcherPolicy::decide(std::mt19937_64& rng, double tau) {
  const int n = static_cast<int>(candidates_.size());
  if (mode_ == Mode::Oracle) {
    // The nearest view of an unresolved predictive feature; else the nearest exploration
    // frontier; else the nearest frontier of the searched area.
    auto tier = [](const Candidate& c) {
      if (c.kind == Candidate::Kind::FeatureView)
        return world::kFeatureClasses[world::feature_class_of(c.feature)].predictive ? 0 : 3;
      return c.kind == Candidate::Kind::Explore ? 1 : 2;
    };
    int best = 0;
    for (int i = 0; i < n; ++i) {
      Candidate& c = candidates_[static_cast<std::size_t>(i)];
      c.value = -c.cost;
      const Candidate& b = candidates_[static_cast<std::size_t>(best)];
      if (tier(c) < tier(b) || (tier(c) == tier(b) && c.cost < b.cost)) best = i;
    }
    return best;
  }
  std::vector<double> q(static_cast<std::size_t>(n)), w(static_cast<std::size_t>(n), 1.0);
  for (int i = 0; i < n; ++i) {
    Candidate& c = candidates_[static_cast<std::size_t>(i)];
    c.value = learner_->q(c.inputs);
    q[static_cast<std::size_t>(i)] = c.value;
  }
  return learning::boltzmann_select(q.data(), w.data(), n, tau * config_.searcher.tau_scale, rng);
}

Choice SearcherPolicy::choose(const PolicyInput& input, std::mt19937_64& rng) {
  if (!input.costmap)
    throw LogicError("searcher: the episode gave it no costmap (PolicyInput::costmap)");
  const mapping::Costmap& map = *input.costmap;
  if (search_world_ && !input.searched)
    throw LogicError("searcher: the episode gave it no searched area");
  const mapping::Costmap& seen = search_world_ ? *input.searched : map;
  const Pose2& pose = input.obs.pose;
  if (driver_.prepare(map, input.obs) && goal_) ++bumps_;
  mapping::PathPlanner& planner = driver_.planner();
  const auto robot = map.world_to_cell(pose.position());
  if (!robot) throw LogicError("searcher: the robot is off the map");
  remember(input.obs);
  const auto traversable = [&](int x, int y) { return planner.traversable(map, x, y); };
  finder_.find(seen, traversable);
  if (search_world_) explore_finder_.find(map, traversable);
  map_ = &map;
  seen_ = &seen;
  resolve_features();

  Choice choice;
  choice.q = kNaN;
  choice.victim_output = kNaN;
  path_.clear();
  face_turn_.reset();
  if (goal_)
    if (const std::optional<OptionEnd> why = option_over()) end_option(*why);
  for (int tries = 0; tries < kMaxTries && !done_; ++tries) {
    if (!goal_) {
      build_candidates(map, *robot, pose);
      if (pending_) {
        pending_->next.resize(kInputs, static_cast<Eigen::Index>(candidates_.size()));
        for (std::size_t i = 0; i < candidates_.size(); ++i)
          pending_->next.col(static_cast<Eigen::Index>(i)) = candidates_[i].inputs;
        learner_->update(*pending_);
        pending_.reset();
      }
      if (candidates_.empty()) {
        if (!blacklist_.empty() &&
            (known_at_clear_ < 0 || seen.known_cells() >= known_at_clear_ + growth_cells(seen))) {
          known_at_clear_ = seen.known_cells();
          blacklist_.clear();
          continue;
        }
        break;
      }
      chosen_ = decide(rng, input.tau);
      const Candidate& c = candidates_[static_cast<std::size_t>(chosen_)];
      choice.q = c.value;
      if (c.kind == Candidate::Kind::Stop) {
        done_ = true;
        if (learn_) learner_->update({c.inputs, 0.0, 0, {}, true});
        break;
      }
      goal_ = c;
      option_found_ = found_;
      option_steps_ = 0;
      option_reward_ = 0.0;
      option_discount_ = 1.0;
      last_cost_ = kInf;
      stalled_ = 0;
      bumps_ = 0;
      faced_aim_ = false;
      driver_.release();
    }
    const std::optional<mapping::Path> p = planner.plan(map, *robot, goal_->goal);
    if (p && p->length < kArrived && !faced_aim_) {
      // Arrived with the frontier still there: face it before giving it up (a face seen
      // side-on is not searched).
      const Eigen::Vector2d to =
          map.cell_to_world(goal_->aim.x(), goal_->aim.y()) - pose.position();
      const double error = wrap_angle(std::atan2(to.y(), to.x()) - pose.yaw);
      faced_aim_ = true;
      if (std::abs(error) > kPi / 6 && to.norm() > 1e-6) {
        face_turn_ = nearest_turn(error);
        break;
      }
    }
    if (!p || p->length < kArrived) {
      // Unreachable, or reached with its frontier still there: not worth going to again.
      const bool give_up = !p || still_to_search(goal_->aim);
      if (give_up) blacklist_.push_back(goal_->goal);
      end_option(give_up ? OptionEnd::GivenUp : OptionEnd::Reached);
      continue;
    }
    if (p->cost < last_cost_ - kProgress) {
      stalled_ = 0;
    } else if (++stalled_ >= config_.frontier.no_progress_steps) {
      blacklist_.push_back(goal_->goal);
      end_option(OptionEnd::GivenUp);
      continue;
    }
    last_cost_ = p->cost;
    path_ = p->cells;
    break;
  }
  if (face_turn_) {
    choice.action = *face_turn_;
  } else if (!path_.empty()) {
    look_turns_left_ = 0;  // a goal appeared during the look
    choice.action = driver_.steer(map, pose, path_);
  } else {
    // Nothing to go to: a look around (a full turn in place) first, then done.
    if (!done_) {
      if (look_turns_left_ > 0) {
        --look_turns_left_;
      } else if (!looked_) {
        looked_ = true;
        look_turns_left_ = kLooks - 1;
      } else {
        done_ = true;
      }
    }
    choice.action = sim::Action::L60;
  }
  if (!path_.empty()) looked_ = false;  // a later dead end looks around again
  choice.output = static_cast<int>(choice.action);
  return choice;
}

void SearcherPolicy::learn(const Transition& t) {
  ++steps_;
  found_ += t.new_victims;
  if (!goal_) return;
  const SearcherConfig& s = config_.searcher;
  option_reward_ += option_discount_ * (s.victim_reward * t.new_victims - s.step_cost);
  option_discount_ *= s.gamma;
  ++option_steps_;
}

namespace {

void write_candidate(BinaryWriter& out, const SearcherPolicy::Candidate& c) {
  out.u(static_cast<std::uint64_t>(c.kind), 1);
  write_cell(out, c.goal);
  write_cell(out, c.aim);
  out.i32(c.feature);
  out.f64(c.cost);
  write_vector(out, c.inputs);
  out.f64(c.value);
}

SearcherPolicy::Candidate read_candidate(MemoryReader& r) {
  using Kind = SearcherPolicy::Candidate::Kind;
  SearcherPolicy::Candidate c;
  const std::uint64_t kind = r.in().u(1, "candidate kind");
  if (kind > static_cast<std::uint64_t>(Kind::Explore))
    r.fail("candidate kind " + std::to_string(kind) + " is none of the four");
  c.kind = static_cast<Kind>(kind);
  const bool stop = c.kind == Kind::Stop;
  c.goal = r.cell("candidate goal", stop);
  c.aim = r.cell("candidate aim", stop);
  c.feature = r.in().i32("candidate feature");
  if (c.kind == Kind::FeatureView ? world::tag_kind(c.feature) != world::TagKind::Feature
                                  : c.feature != -1)
    r.fail("candidate feature " + std::to_string(c.feature) + " does not fit its kind");
  c.cost = r.finite("candidate cost");
  c.inputs = r.vector("candidate inputs", SearcherPolicy::kInputs);
  c.value = r.finite("candidate value");
  return c;
}

}  // namespace

std::string SearcherPolicy::episode_memory() const {
  BinaryWriter out;
  out.u(features_.size(), 8);
  for (const auto& [id, f] : features_) {
    out.i32(f.id);
    out.f64(f.position.x());
    out.f64(f.position.y());
    out.f64(f.probability);
    out.u(f.resolved ? 1 : 0, 1);
  }
  out.u(victim_ids_.size(), 8);
  for (std::size_t i = 0; i < victim_ids_.size(); ++i) {
    out.i32(victim_ids_[i]);
    out.f64(victims_seen_[i].x());
    out.f64(victims_seen_[i].y());
  }
  out.u(candidates_.size(), 8);
  for (const Candidate& c : candidates_) write_candidate(out, c);
  out.i32(chosen_);
  out.u(goal_ ? 1 : 0, 1);
  if (goal_) write_candidate(out, *goal_);
  write_cells(out, path_);
  write_cells(out, blacklist_);
  out.i32(known_at_clear_);
  out.i32(look_turns_left_);
  out.u(looked_ ? 1 : 0, 1);
  out.u(done_ ? 1 : 0, 1);
  out.u(static_cast<std::uint64_t>(steps_), 8);
  out.i32(found_);
  out.i32(option_found_);
  out.i32(option_steps_);
  out.f64(option_reward_);
  out.f64(option_discount_);
  out.f64(last_cost_);
  out.i32(stalled_);
  out.i32(bumps_);
  out.u(faced_aim_ ? 1 : 0, 1);
  out.u(pending_ ? 1 : 0, 1);
  if (pending_) learning::write_option(out, *pending_);
  for (const int n : {judgements_.true_positives, judgements_.false_positives,
                      judgements_.false_negatives, judgements_.true_negatives})
    out.i32(n);
  for (const int n : option_ends_) out.i32(n);
  const GoalDriver::Memory driver = driver_.memory();
  out.u(driver.commit_forward ? 1 : 0, 1);
  out.u(driver.commit_tight ? 1 : 0, 1);
  out.ints(driver.obstacles);
  return std::move(out.bytes());
}

void SearcherPolicy::restore_episode_memory(const std::string& bytes, const mapping::Costmap& map,
                                            const std::string& where) {
  if (bytes.empty()) {
    reset_episode();
    return;
  }
  // Read into locals, then take them all: bytes that do not fit change nothing.
  MemoryReader r(bytes, where, map.geometry());
  BinaryReader& in = r.in();
  std::map<int, Feature> features;
  for (std::uint64_t n = in.count("features", 29), k = 0; k < n; ++k) {
    Feature f;
    f.id = in.i32("feature id");
    if (world::tag_kind(f.id) != world::TagKind::Feature)
      r.fail("feature " + std::to_string(f.id) + " is not a feature tag's id");
    f.feature_class = world::feature_class_of(f.id);
    f.position.x() = r.finite("feature position");
    f.position.y() = r.finite("feature position");
    f.probability = r.finite("feature probability");
    if (f.probability < 0.0 || f.probability > 1.0)
      r.fail("feature " + std::to_string(f.id) + "'s probability is outside [0, 1]");
    f.resolved = r.flag("feature resolved");
    if (!features.emplace(f.id, f).second)
      r.fail("feature " + std::to_string(f.id) + " is there twice");
  }
  std::vector<int> victim_ids;
  std::vector<Eigen::Vector2d> victims_seen;
  for (std::uint64_t n = in.count("victims", 20), k = 0; k < n; ++k) {
    const int id = in.i32("victim id");
    if (world::tag_kind(id) != world::TagKind::Victim ||
        std::find(victim_ids.begin(), victim_ids.end(), id) != victim_ids.end())
      r.fail("victim " + std::to_string(id) + " is not a victim tag's id, or is there twice");
    victim_ids.push_back(id);
    const double x = r.finite("victim position");  // read in order: x, then y
    const double y = r.finite("victim position");
    victims_seen.emplace_back(x, y);
  }
  std::vector<Candidate> candidates(in.count("candidates", 33));
  for (Candidate& c : candidates) c = read_candidate(r);
  const int chosen = in.i32("chosen");
  if (chosen < -1 || chosen >= static_cast<int>(candidates.size()))
    r.fail("chosen candidate " + std::to_string(chosen) + " is not one of the " +
           std::to_string(candidates.size()));
  std::optional<Candidate> goal;
  if (r.flag("goal")) {
    goal = read_candidate(r);
    if (goal->kind == Candidate::Kind::Stop) r.fail("the goal is the stop choice");
  }
  std::vector<Eigen::Vector2i> path = r.cells("path");
  std::vector<Eigen::Vector2i> blacklist = r.cells("blacklist");
  const int known_at_clear = in.i32("known at clear");
  if (known_at_clear < -1) r.fail("'known at clear' is below -1");
  const int look_turns_left = r.count("look turns left");
  if (look_turns_left >= kLooks) r.fail("more look turns left than a look has");
  const bool looked = r.flag("looked");
  const bool done = r.flag("done");
  const std::uint64_t steps = in.u(8, "steps");
  if (steps > (std::uint64_t{1} << 62)) r.fail("'steps' is beyond what a run counts");
  const int found = r.count("found");
  const int option_found = r.count("option found");
  const int option_steps = r.count("option steps");
  const double option_reward = r.finite("option reward");
  const double option_discount = r.finite("option discount");
  const double last_cost = in.f64("last cost");
  if (std::isnan(last_cost)) r.fail("'last cost' is not a number");
  const int stalled = r.count("stalled");
  const int bumps = r.count("bumps");
  const bool faced_aim = r.flag("faced aim");
  std::optional<learning::OptionTransition> pending;
  if (r.flag("pending")) pending = learning::read_option(in, kInputs);
  Judgements judgements;
  for (int* n : {&judgements.true_positives, &judgements.false_positives,
                 &judgements.false_negatives, &judgements.true_negatives})
    *n = r.count("judgements");
  std::array<int, 5> option_ends{};
  for (int& n : option_ends) n = r.count("option ends");
  GoalDriver::Memory driver;
  driver.commit_forward = r.flag("commit forward");
  driver.commit_tight = r.flag("commit tight");
  driver.obstacles = in.ints("obstacles");
  if (in.left() != 0) r.fail(std::to_string(in.left()) + " unexpected bytes after the last field");
  // The driver checks its obstacles before it changes.
  if (!driver_.restore(driver, map))
    r.fail("an obstacle is not a cell of the map, or the obstacles are not in ascending order");

  features_ = std::move(features);
  victim_ids_ = std::move(victim_ids);
  victims_seen_ = std::move(victims_seen);
  candidates_ = std::move(candidates);
  chosen_ = chosen;
  goal_ = std::move(goal);
  path_ = std::move(path);
  blacklist_ = std::move(blacklist);
  known_at_clear_ = known_at_clear;
  look_turns_left_ = look_turns_left;
  looked_ = looked;
  done_ = done;
  steps_ = static_cast<long>(steps);
  found_ = found;
  option_found_ = option_found;
  option_steps_ = option_steps;
  option_reward_ = option_reward;
  option_discount_ = option_discount;
  last_cost_ = last_cost;
  stalled_ = stalled;
  bumps_ = bumps;
  faced_aim_ = faced_aim;
  face_turn_.reset();
  pending_ = std::move(pending);
  judgements_ = judgements;
  option_ends_ = option_ends;
  map_ = nullptr;
  seen_ = nullptr;
}

}  // namespace sar::agents
