#include "engine/experiment/experiment_spec.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "engine/config/config_hash.h"
#include "engine/config/config_loader.h"
#include "engine/core/error.h"
#include "engine/core/fnv1a.h"
#include "engine/core/yaml_reader.h"
#include "engine/world/world_generator.h"

namespace sar::experiment {
namespace {

namespace fs = std::filesystem;

/// A path as written, taken from the spec's directory when relative.
std::string resolve_path(const std::string& p, const std::string& source) {
  const fs::path path(p);
  if (path.is_absolute()) return path.lexically_normal().string();
  return (fs::path(source).parent_path() / path).lexically_normal().string();
}

/// A glob of '*' and '?' in the file name only, as a regex.
std::regex glob_regex(const std::string& pattern) {
  std::string r;
  for (const char ch : pattern) {
    if (ch == '*')
      r += "[^/]*";
    else if (ch == '?')
      r += "[^/]";
    else if (std::string(".^$|()[]{}+\\").find(ch) != std::string::npos)
      r += std::string("\\") + ch;
    else
      r += ch;
  }
  return std::regex(r);
}

/// The overrides of a mapping applied to config, each checked where it stands.
std::vector<std::pair<std::string, std::string>> read_overrides(const YamlValue& map,
                                                                Config& config) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [path, value] : map.entries()) {
    apply_config_override(config, path, value);
    out.emplace_back(path, value.flow_text());
  }
  return out;
}

}  // namespace

std::string WorldRef::key() const {
  if (!generated()) return "file:" + file;
  return "generate:" + set + ":" + std::to_string(seed) + ":v" +
         std::to_string(world::kGeneratorVersion);
}

std::string WorldRef::name() const {
  if (!generated()) return fs::path(file).stem().string();
  return fs::path(set).stem().string() + "_" + std::to_string(seed);
}

std::string PlannedRun::id() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

ExperimentSpec parse_experiment_spec(const std::string& text, const std::string& source,
                                     const SpecDefaults& defaults) {
  const YamlValue root = parse_yaml(text, source);
  root.expect_keys(
      {"name", "config", "sensors", "seeds", "max_steps", "arms", "worlds", "conditions"});
  ExperimentSpec spec;
  spec.source = source;
  spec.name = root.at("name").as_string();
  if (spec.name.empty() || spec.name.find_first_of("/\\ ") != std::string::npos)
    root.at("name").fail("'" + spec.name + "' must be a non-empty word (it names the outputs)");
  spec.config_path = defaults.config;
  if (const auto c = root.find("config")) spec.config_path = resolve_path(c->as_string(), source);
  Config base;
  try {
    base = load_config(spec.config_path);
  } catch (const InputError& e) {
    (root.find("config") ? *root.find("config") : root).fail(e.what());
  }
  root.read("sensors", spec.sensors);
  if (spec.sensors != "rendered" && spec.sensors != "geometric")
    root.at("sensors").fail("'" + spec.sensors + "' is not one of rendered, geometric");
  if (const auto m = root.find("max_steps")) spec.max_steps = m->as_int(Range::closed(1, 1000000));

  const YamlValue seeds = root.at("seeds");
  if (seeds.is_sequence()) {
    for (const YamlValue& s : seeds.items()) {
      const auto v = static_cast<std::uint64_t>(s.as_int(Range::closed(0, 2000000000)));
      if (std::find(spec.seeds.begin(), spec.seeds.end(), v) != spec.seeds.end())
        s.fail("seed " + std::to_string(v) + " is listed twice");
      spec.seeds.push_back(v);
    }
  } else {
    seeds.expect_keys({"first", "count"});
    const int first = seeds.at("first").as_int(Range::closed(0, 2000000000));
    const int count = seeds.at("count").as_int(Range::closed(1, 100000));
    for (int i = 0; i < count; ++i) spec.seeds.push_back(static_cast<std::uint64_t>(first + i));
  }
  if (spec.seeds.empty()) seeds.fail("lists no seed");

  for (const YamlValue& a : root.at("arms").items()) {
    a.expect_keys({"name", "policy", "train_steps", "overrides"});
    SpecArm arm;
    arm.name = a.at("name").as_string();
    for (const SpecArm& other : spec.arms)
      if (other.name == arm.name) a.at("name").fail("two arms are called '" + arm.name + "'");
    arm.policy = a.at("policy").as_string();
    if (arm.policy != "rl" && arm.policy != "random" && arm.policy != "frontier" &&
        arm.policy != "tabular")
      a.at("policy").fail("'" + arm.policy + "' is not one of rl, random, frontier, tabular");
    if (const auto t = a.find("train_steps")) {
      arm.train_steps = t->as_int(Range::closed(0, 100000000));
      if (arm.train_steps > 0 && arm.policy != "rl" && arm.policy != "tabular")
        t->fail("the " + arm.policy + " policy does not train");
    }
    Config c = base;
    if (const auto o = a.find("overrides")) arm.overrides = read_overrides(*o, c);
    spec.arms.push_back(arm);
  }
  if (spec.arms.empty()) root.at("arms").fail("lists no arm");

  for (const YamlValue& w : root.at("worlds").items()) {
    if (!w.is_map()) {
      const std::string file = resolve_path(w.as_string(), source);
      if (!fs::is_regular_file(file)) w.fail("no world file " + file);
      spec.worlds.push_back({file, "", 0});
      continue;
    }
    if (w.find("glob")) {
      w.expect_keys({"glob"});
      const std::string pattern = resolve_path(w.at("glob").as_string(), source);
      const fs::path dir = fs::path(pattern).parent_path();
      const std::regex re = glob_regex(fs::path(pattern).filename().string());
      std::vector<std::string> files;
      std::error_code ec;
      for (const auto& entry : fs::directory_iterator(dir, ec))
        if (entry.is_regular_file() && std::regex_match(entry.path().filename().string(), re))
          files.push_back(entry.path().lexically_normal().string());
      if (files.empty()) w.at("glob").fail("'" + pattern + "' matches no file");
      std::sort(files.begin(), files.end());
      for (const std::string& f : files) spec.worlds.push_back({f, "", 0});
      continue;
    }
    w.expect_keys({"generate", "seeds"});
    std::string set = w.at("generate").as_string();
    if (set.find('/') != std::string::npos || set.find('.') != std::string::npos)
      set = resolve_path(set, source);
    else
      set =
          (fs::path(base.source).parent_path().parent_path() / "worlds" / "sets" / (set + ".yaml"))
              .lexically_normal()
              .string();
    if (!fs::is_regular_file(set)) w.at("generate").fail("no world set file " + set);
    const std::vector<double> range = w.at("seeds").as_numbers(2, Range::closed(0, 2e9));
    if (range[1] < range[0] || range[1] - range[0] > 100000)
      w.at("seeds").fail("expected [FIRST, LAST] with FIRST <= LAST");
    for (auto s = static_cast<std::uint64_t>(range[0]); s <= static_cast<std::uint64_t>(range[1]);
         ++s)
      spec.worlds.push_back({"", set, s});
  }
  if (spec.worlds.empty()) root.at("worlds").fail("lists no world");
  for (std::size_t i = 0; i < spec.worlds.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (spec.worlds[i].key() == spec.worlds[k].key())
        root.at("worlds").fail("the world " + spec.worlds[i].name() + " is listed twice");

  if (const auto cs = root.find("conditions")) {
    for (const YamlValue& c : cs->items()) {
      c.expect_keys({"name", "overrides"});
      SpecCondition k;
      k.name = c.at("name").as_string();
      for (const SpecCondition& other : spec.conditions)
        if (other.name == k.name) c.at("name").fail("two conditions are called '" + k.name + "'");
      Config probe = base;
      if (const auto o = c.find("overrides")) k.overrides = read_overrides(*o, probe);
      spec.conditions.push_back(k);
    }
  }
  if (spec.conditions.empty()) spec.conditions.push_back({"base", {}});
  return spec;
}

ExperimentSpec load_experiment_spec(const std::string& path, const SpecDefaults& defaults) {
  return parse_experiment_spec(read_text_file(path, "experiment spec"), path, defaults);
}

std::vector<PlannedRun> plan_runs(const ExperimentSpec& spec) {
  const Config base = load_config(spec.config_path);
  const auto apply = [&](Config& c, const std::vector<std::pair<std::string, std::string>>& o) {
    for (const auto& [path, text] : o)
      apply_config_override(c, path, parse_yaml("v: " + text, spec.source).at("v"));
  };
  std::vector<PlannedRun> runs;
  for (const SpecArm& arm : spec.arms) {
    Config train = base;
    apply(train, arm.overrides);
    check_config_relations(train, spec.source + ": arm " + arm.name);
    for (const WorldRef& world : spec.worlds)
      for (const SpecCondition& condition : spec.conditions) {
        Config eval = train;
        apply(eval, condition.overrides);
        check_config_relations(eval, spec.source + ": condition " + condition.name);
        for (const std::uint64_t seed : spec.seeds) {
          PlannedRun r;
          r.arm = &arm;
          r.world = &world;
          r.condition = &condition;
          r.seed = seed;
          r.train_config = train;
          r.eval_config = eval;
          r.max_steps = spec.max_steps > 0 ? spec.max_steps : eval.episode.eval_max_steps;
          r.key = "policy=" + arm.policy + "\ntrain_steps=" + std::to_string(arm.train_steps) +
                  "\nworld=" + world.key() + "\nseed=" + std::to_string(seed) +
                  "\nsensors=" + spec.sensors + "\nmax_steps=" + std::to_string(r.max_steps) +
                  "\n[train]\n" + canonical_text(train) + "[eval]\n" + canonical_text(eval);
          r.hash = fnv1a64(r.key);
          runs.push_back(std::move(r));
        }
      }
  }
  return runs;
}

}  // namespace sar::experiment
