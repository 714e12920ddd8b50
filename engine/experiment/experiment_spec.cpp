#include "engine/experiment/experiment_spec.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <unordered_map>
#include <unordered_set>

#include "engine/config/config_hash.h"
#include "engine/config/config_loader.h"
#include "engine/core/error.h"
#include "engine/core/fnv1a.h"
#include "engine/core/resource_limits.h"
#include "engine/core/yaml_reader.h"
#include "engine/experiment/agent_factory.h"
#include "engine/experiment/run_footprint.h"
#include "engine/world/world_generator.h"
#include "engine/world/world_loader.h"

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

/// Loads a world file the way its runs will (with the base config's robot), so that a malformed
/// or oversized world fails when the spec is read, located at the item that names it.
void check_world_file(const YamlValue& item, const std::string& file, const Config& base) {
  try {
    check_run_fits(world::load_world(file, base.robot.radius), base);
  } catch (const InputError& e) {
    item.fail(e.what());
  }
}

/// A list of worlds: files, {glob: PATTERN}, {generate: SET, seeds: [FIRST, LAST]}.
std::vector<WorldRef> read_worlds(const YamlValue& list, const std::string& source,
                                  const SpecDefaults& defaults, const Config& base) {
  std::vector<WorldRef> worlds;
  for (const YamlValue& w : list.items()) {
    if (!w.is_map()) {
      const std::string file = resolve_path(w.as_string(), source);
      if (!fs::is_regular_file(file)) w.fail("no world file " + file);
      check_world_file(w, file, base);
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
      for (const std::string& f : files) {
        check_world_file(w.at("glob"), f, base);
        worlds.push_back({f, "", 0, content_hash(f)});
      }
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
  std::unordered_map<std::string, std::size_t> by_name;
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    const auto [at, fresh] = by_name.emplace(worlds[i].name(), i);
    if (fresh) continue;
    const WorldRef& other = worlds[at->second];
    list.fail(worlds[i].key() == other.key()
                  ? "the world " + worlds[i].name() + " is listed twice"
                  : "two worlds are called " + worlds[i].name() + " (" + other.file + ", " +
                        worlds[i].file + "): the outputs name worlds by file stem");
  }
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

std::string PlannedRun::training_key() const {
  if (arm->train_steps == 0 || arm->train_worlds.empty()) return "";
  return group->key_head + "\nseed=" + std::to_string(seed) + "\nsensors=" + group->sensors +
         "\n[train]\n" + canonical_text(group->train_config);
}

std::string PlannedRun::training_id() const {
  const std::string key = training_key();
  return key.empty() ? "" : hex(fnv1a64(key));
}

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
    std::unordered_set<std::uint64_t> listed;
    for (const YamlValue& s : seeds.items()) {
      const auto v = static_cast<std::uint64_t>(s.as_int(Range::closed(0, 2000000000)));
      if (!listed.insert(v).second) s.fail("seed " + std::to_string(v) + " is listed twice");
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
    const std::vector<std::string>& policies = policy_names();
    if (std::find(policies.begin(), policies.end(), arm.policy) == policies.end()) {
      std::string known;
      for (const std::string& n : policies) known += (known.empty() ? "" : ", ") + n;
      a.at("policy").fail("'" + arm.policy + "' is not one of " + known);
    }
    if (const auto t = a.find("train_steps")) {
      arm.train_steps = t->as_int(Range::closed(0, 100000000));
      if (arm.train_steps > 0 && arm.policy != "rl" && arm.policy != "tabular" &&
          arm.policy != "searcher")
        t->fail("the " + arm.policy + " policy does not train");
    }
    Config c = base;
    if (const auto o = a.find("overrides")) arm.overrides = read_overrides(*o, c);
    if (const auto t = a.find("train_worlds")) {
      if (arm.train_steps == 0) t->fail("arm '" + arm.name + "' does not train (train_steps: 0)");
      arm.train_worlds = read_worlds(*t, source, defaults, base);
    }
    spec.arms.push_back(arm);
  }
  if (spec.arms.empty()) root.at("arms").fail("lists no arm");

  spec.worlds = read_worlds(root.at("worlds"), source, defaults, base);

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

/// What the runs of arm and condition share, given the arm's training config and its canonical
/// text.
std::shared_ptr<const PlannedGroup> plan_group(const ExperimentSpec& spec, const SpecArm& arm,
                                               const Config& train, const std::string& train_text,
                                               const SpecCondition& condition) {
  auto g = std::make_shared<PlannedGroup>();
  g->train_config = train;
  g->eval_config = train;
  apply_overrides(g->eval_config, condition.overrides, spec.source);
  check_config_relations(g->eval_config, spec.source + ": condition " + condition.name);
  g->max_steps = spec.max_steps > 0 ? spec.max_steps : g->eval_config.episode.eval_max_steps;
  g->key_head = "policy=" + arm.policy + "\ntrain_steps=" + std::to_string(arm.train_steps);
  if (!arm.train_worlds.empty()) {
    g->key_head += "\ntrain_worlds=";
    for (std::size_t i = 0; i < arm.train_worlds.size(); ++i) {
      if (i > 0) g->key_head += ' ';
      g->key_head += arm.train_worlds[i].key();
    }
  }
  g->sensors = spec.sensors;
  g->key_tail = "\nsensors=" + spec.sensors + "\nmax_steps=" + std::to_string(g->max_steps) +
                "\n[train]\n" + train_text + "[eval]\n" + canonical_text(g->eval_config);
  return g;
}

/// The middle of a run's key: its world and seed.
std::string key_middle(const std::string& world_key, std::uint64_t seed) {
  return "\nworld=" + world_key + "\nseed=" + std::to_string(seed);
}

/// The run of arm, world, condition and seed in its group.
PlannedRun make_run(const ExperimentSpec& spec, const SpecArm& arm,
                    std::shared_ptr<const PlannedGroup> group, std::size_t w,
                    const std::string& world_key, std::size_t c, std::size_t s) {
  PlannedRun r;
  r.index = ((static_cast<std::size_t>(&arm - spec.arms.data()) * spec.worlds.size() + w) *
                 spec.conditions.size() +
             c) *
                spec.seeds.size() +
            s;
  r.arm = &arm;
  r.world = &spec.worlds[w];
  r.condition = &spec.conditions[c];
  r.seed = spec.seeds[s];
  r.hash =
      fnv1a64(group->key_tail, fnv1a64(key_middle(world_key, r.seed), fnv1a64(group->key_head)));
  r.group = std::move(group);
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
  if (run_count(spec) > static_cast<std::size_t>(kMaxPlannedRuns))
    throw InputError(spec.source + ": " + std::to_string(spec.arms.size()) + " arms x " +
                     std::to_string(spec.worlds.size()) + " worlds x " +
                     std::to_string(spec.conditions.size()) + " conditions x " +
                     std::to_string(spec.seeds.size()) + " seeds is " +
                     with_commas(static_cast<std::int64_t>(run_count(spec))) +
                     " runs; one spec plans at most " + with_commas(kMaxPlannedRuns));
  const Config base = load_config(spec.config_path);
  std::vector<std::string> world_keys;
  for (const WorldRef& w : spec.worlds) world_keys.push_back(w.key());
  std::vector<PlannedRun> runs;
  runs.reserve(run_count(spec));
  for (const SpecArm& arm : spec.arms) {
    const Config train = arm_training_config(spec, base, arm);
    const std::string train_text = canonical_text(train);
    std::vector<std::shared_ptr<const PlannedGroup>> groups;
    for (const SpecCondition& condition : spec.conditions)
      groups.push_back(plan_group(spec, arm, train, train_text, condition));
    for (std::size_t w = 0; w < spec.worlds.size(); ++w)
      for (std::size_t c = 0; c < spec.conditions.size(); ++c)
        for (std::size_t s = 0; s < spec.seeds.size(); ++s)
          runs.push_back(make_run(spec, arm, groups[c], w, world_keys[w], c, s));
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
  const Config train = arm_training_config(spec, load_config(spec.config_path), arm);
  return make_run(spec, arm,
                  plan_group(spec, arm, train, canonical_text(train), spec.conditions[c]), w,
                  spec.worlds[w].key(), c, s);
}

std::string PlannedRun::key() const {
  return group->key_head + key_middle(world->key(), seed) + group->key_tail;
}

}  // namespace sar::experiment
