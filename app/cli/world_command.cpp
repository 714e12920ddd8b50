// sar world generate: one world from the generator (engine/world/world_generator.h) to YAML.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/world/world_generator.h"
#include "engine/world/world_loader.h"

namespace sar::cli {
namespace {

struct GenerateOptions {
  std::string set = "small";
  std::uint64_t seed = 1;
  std::string size, rooms, boxes, name;
  int pairs = -1, valid = -1;
  std::string out;
};

/// A non-negative integer, all of text.
int parse_count(const std::string& text, const std::string& flag, const std::string& what) {
  std::size_t used = 0;
  int v = -1;
  try {
    v = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || v < 0)
    throw InputError(flag + ": '" + text + "' is not " + what);
  return v;
}

/// "MIN" or "MIN-MAX".
void parse_range(const std::string& text, const std::string& flag, int& lo, int& hi) {
  const std::string what = "MIN or MIN-MAX (non-negative integers)";
  const std::size_t dash = text.find('-');
  if (dash == std::string::npos) {
    lo = hi = parse_count(text, flag, what);
  } else {
    lo = parse_count(text.substr(0, dash), flag, what);
    hi = parse_count(text.substr(dash + 1), flag, what);
    if (hi < lo) throw InputError(flag + ": '" + text + "': MAX is below MIN");
  }
}

/// "WxH" in metres.
void parse_size(const std::string& text, double& w, double& h) {
  const std::size_t x = text.find('x');
  bool ok = x != std::string::npos;
  if (ok) {
    try {
      std::size_t a = 0, b = 0;
      const std::string ws = text.substr(0, x), hs = text.substr(x + 1);
      w = std::stod(ws, &a);
      h = std::stod(hs, &b);
      ok = a == ws.size() && b == hs.size() && std::isfinite(w) && std::isfinite(h) && w > 0 &&
           h > 0;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok) throw InputError("--size: '" + text + "' is not WxH (two positive numbers, metres)");
}

void run_generate(const GenerateOptions& o) {
  world::GeneratorParams p = world::load_generator_params(app::world_set_path(o.set));
  p.source = o.set;
  if (!o.size.empty()) parse_size(o.size, p.width, p.height);
  if (!o.rooms.empty()) parse_range(o.rooms, "--rooms", p.rooms_min, p.rooms_max);
  if (!o.boxes.empty()) parse_range(o.boxes, "--boxes", p.boxes_min, p.boxes_max);
  if (o.pairs >= 0) p.pairs = o.pairs;
  if (o.valid >= 0) p.valid_pairs = o.valid;
  if (!o.name.empty()) p.name = o.name;
  if (p.valid_pairs > p.pairs)
    throw InputError("--valid: " + std::to_string(p.valid_pairs) + " is more than the " +
                     std::to_string(p.pairs) + " pairs");
  world::validate_generator_params(p, "sar world generate");
  check_distinct_outputs({{"--out", o.out}}, {{"--set", app::world_set_path(o.set)}});
  ensure_writable_file(o.out, "--out");
  const world::GeneratedWorld g = world::generate(p, o.seed);
  // Read back as the loader will read the file, before the file replaces anything.
  const world::World w = world::parse_world(g.yaml, o.out);
  write_file_atomic(o.out, g.yaml);
  const std::string tags =
      w.has_victim_tags()
          ? std::to_string(w.valid_pair_count()) + " victim tags, " +
                std::to_string(std::count_if(
                    w.tags.begin(), w.tags.end(),
                    [](const world::Tag& t) { return t.kind == world::TagKind::Feature; })) +
                " features"
          : std::to_string(w.pairs.size()) + " pairs, " + std::to_string(w.valid_pair_count()) +
                " valid";
  std::cerr << one_line("wrote " + o.out + " (" + w.name + ", " + std::to_string(g.rooms) +
                        " rooms, " + tags + ")")
            << "\n";
}

}  // namespace

void add_world_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("world", "Generate worlds");
  cmd->require_subcommand(1);
  auto o = std::make_shared<GenerateOptions>();
  CLI::App* gen = cmd->add_subcommand(
      "generate", "Generate a world of rooms, doors, boxes and tag pairs from a seed");
  gen->add_option("--set", o->set,
                  "World set: small, medium, large, search_small, search_medium, search_large, "
                  "search_control_medium (assets/worlds/sets/) or a set file")
      ->capture_default_str();
  gen->add_option("--seed", o->seed, "Seed (same parameters and seed: the same file)")->required();
  gen->add_option("--size", o->size, "Override the inner size WxH, metres (e.g. 12x8)");
  gen->add_option("--rooms", o->rooms, "Override the room count MIN[-MAX]");
  gen->add_option("--boxes", o->boxes, "Override the boxes per room MIN[-MAX]");
  gen->add_option("--pairs", o->pairs, "Override the number of tag pairs (1-10)")
      ->check(CLI::Range(0, 1000));
  gen->add_option("--valid", o->valid, "Override the number of valid pairs")
      ->check(CLI::Range(0, 1000));
  gen->add_option("--name", o->name, "Override the name (the world is called NAME_SEED)");
  gen->add_option("--out", o->out, "Output world YAML")->required();
  gen->callback([o] { run_generate(*o); });
}

}  // namespace sar::cli
