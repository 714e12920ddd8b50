#include "app/cli/json_output.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "engine/core/error.h"

namespace sar::cli {

using nlohmann::json;

namespace {

/// A float as the double of its shortest decimal form (2.1f -> 2.1, not 2.0999999046),
/// and non-finite values as null.
json float_json(float v) {
  if (!std::isfinite(v)) return nullptr;
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  double d = 0.0;
  std::from_chars(buf, end, d);
  return d;
}

}  // namespace

json to_json(const Pose2& p) { return {{"x", p.x}, {"y", p.y}, {"yaw", p.yaw}}; }

json to_json(const sim::Bumps& b) {
  return {{"left", b.left}, {"front", b.front}, {"right", b.right}};
}

json to_json(const sensors::LaserScan& s) {
  json ranges = json::array();
  for (float r : s.ranges) ranges.push_back(float_json(r));
  return {{"angle_min", s.angle_min},
          {"angle_max", s.angle_max},
          {"angle_increment", s.angle_increment},
          {"range_min", s.range_min},
          {"range_max", s.range_max},
          {"ranges", ranges}};
}

json tags_json(const std::vector<sensors::TagDetection>& tags) {
  json out = json::array();
  for (const auto& t : tags) {
    json corners = json::array();
    for (const auto& c : t.corners_px) corners.push_back({c.x(), c.y()});
    out.push_back({{"id", t.id},
                   {"pair", t.pair},
                   {"role", world::role_name(t.role)},
                   {"center_px", {t.center_px.x(), t.center_px.y()}},
                   {"corners_px", corners},
                   {"distance", t.distance},
                   {"bearing", t.bearing}});
  }
  return out;
}

json pairs_json(const std::vector<int>& pairs, const world::World& world) {
  json out = json::array();
  for (int p : pairs)
    out.push_back({{"pair", p}, {"valid", world.pairs[static_cast<std::size_t>(p)].valid}});
  return out;
}

experiment::ClassifierCounts classifier_counts_of(const json& c) {
  experiment::ClassifierCounts n;
  n.true_positives = c.at("true_positives").get<int>();
  n.false_positives = c.at("false_positives").get<int>();
  n.false_negatives = c.at("false_negatives").get<int>();
  n.true_negatives = c.at("true_negatives").get<int>();
  return n;
}

void add_victims_json(json& out, const experiment::VictimTally& victims, bool classifier) {
  auto step = [](long s) { return s >= 0 ? json(s) : json(nullptr); };
  auto maybe = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  out["pairs_found"] = victims.pairs_found();
  out["victim_reports"] = victims.victim_reports();
  out["false_reports"] = victims.false_reports();
  if (classifier) {
    const experiment::ClassifierCounts& c = victims.classifier();
    out["victims_confirmed"] = victims.victims_confirmed();
    out["classifier"] = {
        {"sightings", c.sightings()},           {"true_positives", c.true_positives},
        {"false_positives", c.false_positives}, {"false_negatives", c.false_negatives},
        {"true_negatives", c.true_negatives},   {"precision", maybe(c.precision())},
        {"recall", maybe(c.recall())}};
  } else {
    out["victims_confirmed"] = nullptr;
    out["classifier"] = nullptr;
  }
  json pairs = json::array();
  for (const experiment::PairRecord& p : victims.pairs())
    pairs.push_back({{"pair", p.pair},
                     {"valid", p.valid},
                     {"found", p.found},
                     {"first_seen", step(p.first_seen)},
                     {"sightings", p.sightings},
                     {"judged", classifier ? json(p.judged) : json(nullptr)},
                     {"confirmed_at", classifier ? step(p.confirmed_at) : json(nullptr)}});
  out["pairs"] = std::move(pairs);
  if (victims.world().victim_radius > 0.0) {
    json leads = json::array();
    for (const experiment::VictimLead& l : victims.leads())
      leads.push_back({{"victim", l.victim},
                       {"feature", l.feature},
                       {"feature_seen", step(l.feature_seen)},
                       {"victim_seen", step(l.victim_seen)}});
    out["leads"] = std::move(leads);
  }
}

json to_json(const sim::ActionResult& r) {
  return {{"action", sim::action_name(r.action)},
          {"distance", r.distance},
          {"turned", r.turned},
          {"sim_time", r.sim_time},
          {"bumped", to_json(r.bumped)},
          {"timed_out", r.timed_out}};
}

nlohmann::json run_result_json(const experiment::RunResult& r, const std::string& sensors,
                               long max_steps) {
  nlohmann::json trail = nlohmann::json::array();
  for (const Pose2& p : r.trail) trail.push_back({p.x, p.y, p.yaw});
  nlohmann::json j = {{"arm", r.arm},
                      {"world", r.world},
                      {"seed", r.seed},
                      {"sensors", sensors},
                      {"train_steps", r.train_steps},
                      {"steps", r.steps},
                      {"max_steps", max_steps},
                      {"steps_to_explore", r.steps_to_explore},
                      {"steps_to_all_pairs", r.steps_to_all_pairs},
                      {"coverage", r.coverage},
                      {"valid_pairs", r.valid_pairs},
                      {"bumped_steps", r.bumped_steps},
                      {"physics_resets", r.physics_resets},
                      {"learning_during_eval", r.learning_during_eval},
                      {"coverage_curve", r.coverage_curve},
                      {"pairs_curve", r.pairs_curve},
                      {"trail", trail},
                      {"stopped", r.stopped},
                      {"steps_after_last_victim", r.steps_after_last_victim()},
                      {"victims_missed_by_stopping", r.victims_missed_by_stopping()}};
  add_victims_json(j, r.victims, r.classifier);
  if (r.feature_judgements) {
    const agents::Judgements& f = *r.feature_judgements;
    j["feature_classifier"] = {{"true_positives", f.true_positives},
                               {"false_positives", f.false_positives},
                               {"false_negatives", f.false_negatives},
                               {"true_negatives", f.true_negatives}};
  } else {
    j["feature_classifier"] = nullptr;
  }
  return j;
}

nlohmann::json read_run_result(const std::string& path) {
  std::ifstream in(path);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw RuntimeFailure(path + ": unreadable run result: " + e.what());
  }
  return j;
}

std::string steps_cell(const nlohmann::json& result, const char* key) {
  const long v = result.at(key).get<long>();
  return v >= 0 ? std::to_string(v) : std::string();
}

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string fixed_or_blank(const std::optional<double>& v, int digits) {
  return v ? fixed(*v, digits) : std::string();
}

std::string fixed_or_blank(double v, int digits) {
  return std::isnan(v) ? std::string() : fixed(v, digits);
}

}  // namespace sar::cli
