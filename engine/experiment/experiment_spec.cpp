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

std::uint64_t content_hash(const std::string& path) {
  return fnv1a64(read_text_file(path, "world"));
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

/// A list of worlds: files, {glob: PATTERN}, {generate: SET, seeds: [FIRST, LAST]}.
std::vector<WorldRef> read_worlds(const YamlValue& list, const std::string& source,
                                  const SpecDefaults& defaults) {
  std::vector<WorldRef> worlds;
  for (const YamlValue& w : list.items()) {
    if (!w.is_map()) {
      const std::string file = resolve_path(w.as_string(), source);
      if (!fs::is_regular_file(file)) w.fail("no world file " + file);
      worlds.push_back({file, "", 0, content_hash(file)});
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
      for (const std::string& f : files) worlds.push_back({f, "", 0, content_hash(f)});
      continue;
    }
    w.expect_keys({"generate", "seeds"});
    std::string set = w.at("generate").as_string();
    if (set.find('/') != std::string::npos || set.find('.') != std::string::npos)
      set = resolve_path(set, source);
    else
      set = (fs::path(defaults.sets_dir) / (set + ".yaml")).lexically_normal().string();
    if (!fs::is_regular_file(set)) w.at("generate").fail("no world set file " + set);
    try {
      world::load_world_set(set);
    } catch (const InputError& e) {
      w.at("generate").fail(e.what());
    }
    const std::vector<double> range = w.at("seeds").as_numbers(2, Range::closed(0, 2e9));
    if (range[1] < range[0] || range[1] - range[0] > 100000)
      w.at("seeds").fail("expected [FIRST, LAST] with FIRST <= LAST");
    const std::uint64_t content = content_hash(set);
    for (auto s = static_cast<std::uint64_t>(range[0]); s <= static_cast<std::uint64_t>(range[1]);
         ++s)
      worlds.push_back({"", set, s, content});
  }
  if (worlds.empty()) list.fail("lists no world");
  for (std::size_t i = 0; i < worlds.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (worlds[i].name() == worlds[k].name())
        list.fail(worlds[i].key() == worlds[k].key()
                      ? "the world " + worlds[i].name() + " is listed twice"
                      : "two worlds are called " + worlds[i].name() + " (" + worlds[k].file + ", " +
                            worlds[i].file + "): the outputs name worlds by file stem");
  return worlds;
}

}  // namespace

std::string WorldRef::key() const {
  if (!generated()) return "file:" + name() + ":" + hex(content);
  return "generate:" + fs::path(set).stem().string() + ":" + hex(content) + ":" +
         std::to_string(seed) + ":v" + std::to_string(world::kGeneratorVersion);
}

std::string WorldRef::name() const {
  if (!generated()) return fs::path(file).stem().string();
  return fs::path(set).stem().string() + "_" + std::to_string(seed);
}

std::string PlannedRun::id() const { return hex(hash); }

ExperimentSpec parse_experiment_spec(const std::string& text, const std::string& source,
                                     const SpecDefaults& defaults) {
  const YamlValue root = parse_yaml(text, source);
  root.expect_keys({"name", "config", "sensors", "seeds", "max_steps", "arms", "worlds",
                    "conditions", "figures"});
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
    a.expect_keys({"name", "policy", "train_steps", "overrides", "train_worlds"});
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
    if (const auto t = a.find("train_worlds")) {
      if (arm.train_steps == 0) t->fail("arm '" + arm.name + "' does not train (train_steps: 0)");
      arm.train_worlds = read_worlds(*t, source, defaults);
    }
    spec.arms.push_back(arm);
  }
  if (spec.arms.empty()) root.at("arms").fail("lists no arm");

  spec.worlds = read_worlds(root.at("worlds"), source, defaults);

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
  if (const auto f = root.find("figures")) {
    spec.figures.clear();
    for (const YamlValue& v : f->items()) {
      const std::string name = v.as_string();
      if (name != "exploration" && name != "victims")
        v.fail("'" + name + "' is not one of exploration, victims");
      if (std::find(spec.figures.begin(), spec.figures.end(), name) != spec.figures.end())
        v.fail("the figure " + name + " is listed twice");
      spec.figures.push_back(name);
    }
  }
  return spec;
}

ExperimentSpec load_experiment_spec(const std::string& path, const SpecDefaults& defaults) {
  return parse_experiment_spec(read_text_file(path, "experiment spec"), path, defaults);
}

std::string PlannedRun::label() const {
  return arm->name + " " + world->name() + " " + condition->name + " seed " + std::to_string(seed);
}

namespace {

/// Applies overrides (key path, value text) to a config.
void apply_overrides(Config& c, const std::vector<std::pair<std::string, std::string>>& o,
                     const std::string& source) {
  for (const auto& [path, text] : o)
    apply_config_override(c, path, parse_yaml("v: " + text, source).at("v"));
}

/// The run of arm, world, condition and seed, given the arm's training config.
PlannedRun make_run(const ExperimentSpec& spec, const SpecArm& arm, const Config& train,
                    std::size_t w, std::size_t c, std::size_t s) {
  const WorldRef& world = spec.worlds[w];
  const SpecCondition& condition = spec.conditions[c];
  PlannedRun r;
  r.index = ((static_cast<std::size_t>(&arm - spec.arms.data()) * spec.worlds.size() + w) *
                 spec.conditions.size() +
             c) *
                spec.seeds.size() +
            s;
  r.arm = &arm;
  r.world = &world;
  r.condition = &condition;
  r.seed = spec.seeds[s];
  r.train_config = train;
  r.eval_config = train;
  apply_overrides(r.eval_config, condition.overrides, spec.source);
  check_config_relations(r.eval_config, spec.source + ": condition " + condition.name);
  r.max_steps = spec.max_steps > 0 ? spec.max_steps : r.eval_config.episode.eval_max_steps;
  std::string key = "policy=" + arm.policy + "\ntrain_steps=" + std::to_string(arm.train_steps);
  if (!arm.train_worlds.empty()) {
    key += "\ntrain_worlds=";
    for (std::size_t i = 0; i < arm.train_worlds.size(); ++i) {
      if (i > 0) key += ' ';
      key += arm.train_worlds[i].key();
    }
  }
  key += "\nworld=" + world.key() + "\nseed=" + std::to_string(r.seed) +
         "\nsensors=" + spec.sensors + "\nmax_steps=" + std::to_string(r.max_steps) +
         "\n[train]\n" + canonical_text(train) + "[eval]\n" + canonical_text(r.eval_config);
  r.key = std::move(key);
  r.hash = fnv1a64(r.key);
  return r;
}

/// The base config with an arm's overrides, checked.
Config arm_training_config(const ExperimentSpec& spec, const Config& base, const SpecArm& arm) {
  Config train = base;
  apply_overrides(train, arm.overrides, spec.source);
  check_config_relations(train, spec.source + ": arm " + arm.name);
  return train;
}

}  // namespace

std::size_t run_count(const ExperimentSpec& spec) {
  return spec.arms.size() * spec.worlds.size() * spec.conditions.size() * spec.seeds.size();
}

std::vector<PlannedRun> plan_runs(const ExperimentSpec& spec) {
  const Config base = load_config(spec.config_path);
  std::vector<PlannedRun> runs;
  for (const SpecArm& arm : spec.arms) {
    const Config train = arm_training_config(spec, base, arm);
    for (std::size_t w = 0; w < spec.worlds.size(); ++w)
      for (std::size_t c = 0; c < spec.conditions.size(); ++c)
        for (std::size_t s = 0; s < spec.seeds.size(); ++s)
          runs.push_back(make_run(spec, arm, train, w, c, s));
  }
  return runs;
}

PlannedRun plan_run(const ExperimentSpec& spec, std::size_t index) {
  if (index >= run_count(spec))
    throw InputError(spec.source + ": has " + std::to_string(run_count(spec)) + " runs, no run " +
                     std::to_string(index));
  const std::size_t s = index % spec.seeds.size();
  index /= spec.seeds.size();
  const std::size_t c = index % spec.conditions.size();
  index /= spec.conditions.size();
  const std::size_t w = index % spec.worlds.size();
  const SpecArm& arm = spec.arms[index / spec.worlds.size()];
  return make_run(spec, arm, arm_training_config(spec, load_config(spec.config_path), arm), w, c,
                  s);
}

}  // namespace sar::experiment
