#pragma once
/// ExperimentSpec: an experiment as a file — arms, worlds, conditions, seeds, sensors
/// and step limits in YAML, read with located errors like the world and config loaders, and
/// resolved into the list of runs it stands for, each with a key (the canonical text of
/// everything that decides its result) and that key's hash, under which its result is stored.
///
/// ```yaml
/// name: noise_small            # names the outputs
/// config: ../config/paper.yaml # base config, relative to this file (default: the paper's)
/// sensors: geometric           # rendered | geometric
/// seeds: {first: 201, count: 6}  # or a list: [1, 2, 3]
/// max_steps: 1000              # evaluation step limit (default: the config's)
/// arms:                        # policy rl | random | frontier | tabular
///   - {name: rl-1000, policy: rl, train_steps: 1000, overrides: {learning.gamma: 0.15}}
///   - {name: rl-mix, policy: rl, train_steps: 3000,   # trains in these, not in the run's world
///      train_worlds: [{generate: small, seeds: [1000, 1003]}]}
///   - {name: random, policy: random}
/// worlds:                      # files (relative to this file), globs, generated worlds
///   - ../worlds/paper_room.yaml
///   - {glob: "../worlds/generated/*.yaml"}
///   - {generate: small, seeds: [2000, 2004]}   # a world set's name or file, seeds first..last
/// conditions:                  # evaluation-time overrides (default: one, "base")
///   - {name: clean}
///   - {name: high, overrides: {kinect.rgb.level: high}}
/// figures: [exploration, victims]   # per condition, one series per arm (default: both)
/// ```
///
/// A run is (arm, world, condition, seed): the arm trains `train_steps` in the world (or in its
/// `train_worlds`, episodes cycling through them) under the base config with the arm's overrides,
/// then is evaluated in the world under the condition's overrides on top. Editing the spec
/// changes the key of exactly the runs it affects.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/config/config.h"

namespace sar::experiment {

/// One world a spec names.
struct WorldRef {
  std::string file;        ///< the world file (a generated world's: empty)
  std::string set;         ///< a generated world's set file, else empty
  std::uint64_t seed = 0;  ///< a generated world's seed
  /// FNV-1a of the world file's (or the set file's) bytes when the spec was read.
  std::uint64_t content = 0;
  bool generated() const { return !set.empty(); }
  /// What decides the world, wherever its file lies: "file:<name>:<content hash>" or
  /// "generate:<set name>:<set content hash>:<seed>:v<generator version>". Moving the
  /// repository keeps it; editing the file changes it.
  std::string key() const;
  /// A short name for outputs: the file's stem, or "<set stem>_<seed>".
  std::string name() const;
};

/// One arm of a spec.
struct SpecArm {
  std::string name;
  std::string policy;                                          ///< rl, random, frontier, tabular
  long train_steps = 0;                                        ///< rl and tabular only
  std::vector<std::pair<std::string, std::string>> overrides;  ///< key path, value text
  /// The worlds it trains in; empty: the run's own world.
  std::vector<WorldRef> train_worlds;
};

/// One evaluation condition.
struct SpecCondition {
  std::string name;
  std::vector<std::pair<std::string, std::string>> overrides;
};

/// A parsed spec.
struct ExperimentSpec {
  std::string source;  ///< the file it was read from
  std::string name;
  std::string config_path;
  std::string sensors = "geometric";
  std::vector<std::uint64_t> seeds;
  long max_steps = 0;  ///< 0: the config's eval_max_steps
  std::vector<SpecArm> arms;
  std::vector<WorldRef> worlds;
  std::vector<SpecCondition> conditions;
  std::vector<std::string> figures = {"exploration", "victims"};
};

/// What the runs of one arm and condition share: their configs and the parts of their keys that
/// do not depend on the world and seed (planned once, not once per run).
struct PlannedGroup {
  Config train_config;  ///< base + the arm's overrides
  Config eval_config;   ///< train_config + the condition's overrides
  long max_steps = 0;
  std::string key_head;  ///< "policy=...\ntrain_steps=...[\ntrain_worlds=...]"
  std::string key_tail;  ///< "\nsensors=...\nmax_steps=...\n[train]\n...[eval]\n..."
  std::string sensors;   ///< the spec's backend
};

/// One run the spec stands for, resolved.
struct PlannedRun {
  std::size_t index = 0;  ///< its place in plan_runs() order
  const SpecArm* arm = nullptr;
  const WorldRef* world = nullptr;
  const SpecCondition* condition = nullptr;
  std::uint64_t seed = 0;
  std::shared_ptr<const PlannedGroup> group;
  std::uint64_t hash = 0;  ///< FNV-1a of key()
  const Config& train_config() const { return group->train_config; }
  const Config& eval_config() const { return group->eval_config; }
  long max_steps() const { return group->max_steps; }
  /// The canonical text of everything that decides the result (made when asked: a plan of many
  /// runs holds only their hashes).
  std::string key() const;
  /// The hash as 16 hex digits: the run's file stem.
  std::string id() const;
  /// Steps it takes at most (training and evaluation): what "longest first" orders by.
  long cost() const { return arm->train_steps + group->max_steps; }
  /// "arm world condition seed", for messages.
  std::string label() const;
  /// The canonical text of what decides the agent it trains — policy, training steps and worlds,
  /// seed, sensors and the training config — for an arm that trains in train_worlds of its own
  /// (its agent is then the same whatever world it is evaluated in); "" otherwise.
  std::string training_key() const;
  /// The FNV-1a of training_key() as 16 hex digits ("" when there is none): the stored agent's
  /// file stem.
  std::string training_id() const;
};

/// Where a spec's defaults live: the config it uses when it names none, and the directory of the
/// world sets it may name (small, medium, large), e.g. assets/worlds/sets.
struct SpecDefaults {
  std::string config;
  std::string sets_dir;
};

/// Parses spec text; relative paths are taken from `source`'s directory. Throws
/// sar::InputError "<source>:<line>: ..." for anything malformed (unknown keys, duplicate
/// names, a missing file, a glob that matches nothing, an override of no config field).
ExperimentSpec parse_experiment_spec(const std::string& text, const std::string& source,
                                     const SpecDefaults& defaults);
/// Reads and parses a spec file.
ExperimentSpec load_experiment_spec(const std::string& path, const SpecDefaults& defaults);
/// Every run, in the order arms x worlds x conditions x seeds. The spec must outlive the result.
/// Linear in the runs: configs and key parts are made once per arm and condition. Throws
/// sar::InputError when the spec stands for more than kMaxPlannedRuns runs.
std::vector<PlannedRun> plan_runs(const ExperimentSpec& spec);
/// Only the run at `index` of plan_runs() order (a worker's, without planning the others);
/// throws sar::InputError when the spec has fewer runs.
PlannedRun plan_run(const ExperimentSpec& spec, std::size_t index);
/// The number of runs of plan_runs().
std::size_t run_count(const ExperimentSpec& spec);

}  // namespace sar::experiment
