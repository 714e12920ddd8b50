// ExperimentSpec: a spec file resolves into its runs (arms x worlds x conditions x seeds) with
// the configs each trains and is evaluated under; a run's key changes exactly when something
// that decides its result changes; malformed specs are located errors.
#include "engine/experiment/experiment_spec.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/core/fnv1a.h"

namespace sar::experiment {
namespace {

const std::string kAssets = std::string(SAR_SOURCE_DIR) + "/assets";
const std::string kConfig = kAssets + "/config/paper.yaml";
/// Specs are parsed as if they sat in assets/experiments/.
const std::string kSource = kAssets + "/experiments/test.yaml";

ExperimentSpec parse(const std::string& text) {
  return parse_experiment_spec(text, kSource, {kConfig, kAssets + "/worlds/sets"});
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    const std::string m = e.what();
    return m.substr(m.find("test.yaml"));
  }
  return "no error";
}

const char* kSpec = R"(name: small
sensors: geometric
seeds: {first: 5, count: 2}
max_steps: 300
arms:
  - {name: rl-200, policy: rl, train_steps: 200, overrides: {learning.gamma: 0.3}}
  - {name: frontier, policy: frontier}
worlds:
  - ../worlds/paper_room.yaml
  - {generate: small, seeds: [2000, 2001]}
conditions:
  - {name: clean}
  - {name: high, overrides: {kinect.rgb.level: high, detection.miss_rate: 0.25}}
)";

TEST(ExperimentSpec, ResolvesIntoArmsTimesWorldsTimesConditionsTimesSeeds) {
  const ExperimentSpec spec = parse(kSpec);
  ASSERT_EQ(spec.worlds.size(), 3U);
  EXPECT_EQ(spec.worlds[0].name(), "paper_room");
  EXPECT_EQ(spec.worlds[2].name(), "small_2001");
  const std::vector<PlannedRun> runs = plan_runs(spec);
  ASSERT_EQ(runs.size(), 2U * 3U * 2U * 2U);
  const PlannedRun& first = runs.front();
  EXPECT_EQ(first.arm->name, "rl-200");
  EXPECT_EQ(first.seed, 5U);
  EXPECT_EQ(first.max_steps(), 300);
  EXPECT_DOUBLE_EQ(first.train_config().learning.gamma, 0.3);
  const PlannedRun& high = runs[2];
  EXPECT_EQ(high.condition->name, "high");
  EXPECT_EQ(high.eval_config().kinect_rgb.level, "high");
  EXPECT_DOUBLE_EQ(high.eval_config().detection.miss_rate, 0.25);
  EXPECT_EQ(high.train_config().kinect_rgb.level, "clean") << "conditions apply to evaluation only";
  std::set<std::uint64_t> hashes;
  for (const PlannedRun& r : runs) hashes.insert(r.hash);
  EXPECT_EQ(hashes.size(), runs.size()) << "every run has its own key";
}

/// The ids of a spec's runs.
std::set<std::string> ids(const std::string& text) {
  const ExperimentSpec spec = parse(text);
  std::set<std::string> out;
  for (const PlannedRun& r : plan_runs(spec)) out.insert(r.id());
  return out;
}

TEST(ExperimentSpec, EditingTheSpecChangesTheKeysOfExactlyTheRunsItChanges) {
  const std::set<std::string> before = ids(kSpec);
  // The frontier arm gains an override: only its 12 runs change.
  std::string edited = kSpec;
  edited.replace(edited.find("{name: frontier, policy: frontier}"),
                 std::string("{name: frontier, policy: frontier}").size(),
                 "{name: frontier, policy: frontier, overrides: {frontier.lookahead: 1.5}}");
  const std::set<std::string> after = ids(edited);
  std::set<std::string> kept;
  for (const std::string& id : after)
    if (before.count(id)) kept.insert(id);
  EXPECT_EQ(kept.size(), 12U);
  // Renaming an arm changes no result, and neither does reordering the seeds' list.
  std::string renamed = kSpec;
  renamed.replace(renamed.find("rl-200"), 6, "rl-two");
  EXPECT_EQ(ids(renamed), before);
  std::string more = kSpec;
  more.replace(more.find("count: 2"), 8, "count: 3");
  const std::set<std::string> grown = ids(more);
  EXPECT_EQ(grown.size(), before.size() + 12U);
  for (const std::string& id : before)
    EXPECT_TRUE(grown.count(id)) << "an added seed keeps the rest";
}

TEST(ExperimentSpec, AGlobNamesEveryMatchingWorldInOrder) {
  const ExperimentSpec spec = parse(R"(name: g
seeds: [1]
arms: [{name: random, policy: random}]
worlds: [{glob: "../worlds/generated/*_example.yaml"}]
)");
  ASSERT_EQ(spec.worlds.size(), 4U);
  EXPECT_EQ(spec.worlds[0].name(), "large_example");
  EXPECT_EQ(spec.worlds[2].name(), "search_medium_example");
  EXPECT_EQ(spec.worlds[3].name(), "small_example");
}

TEST(ExperimentSpec, MalformedSpecsAreLocatedErrors) {
  const std::string head = "name: x\nseeds: [1]\narms: [{name: r, policy: random}]\n";
  EXPECT_EQ(error_of(head + "worlds: [../worlds/nosuch.yaml]\n"),
            "test.yaml:4: worlds[0]: no world file " + kAssets + "/worlds/nosuch.yaml");
  EXPECT_EQ(error_of(head + "worlds: [{glob: \"../worlds/*.nope\"}]\n"),
            "test.yaml:4: worlds[0].glob: '" + kAssets + "/worlds/*.nope' matches no file");
  EXPECT_EQ(error_of("name: x\nseeds: [1]\narms:\n  - {name: r, policy: random, train_steps: 5}\n"
                     "worlds: [../worlds/paper_room.yaml]\n"),
            "test.yaml:4: arms[0].train_steps: the random policy does not train");
  const std::string error = error_of(
      "name: x\nseeds: [1]\narms:\n  - {name: r, policy: rl, overrides: {learning.gama: 0.3}}\n"
      "worlds: [../worlds/paper_room.yaml]\n");
  EXPECT_NE(error.find("test.yaml:4: "), std::string::npos) << error;
  EXPECT_NE(error.find("'learning.gama' is not a config field (learning has: hidden"),
            std::string::npos)
      << error;
  EXPECT_NE(error_of(head + "worlds: [../worlds/paper_room.yaml]\nconditions:\n"
                            "  - {name: a, overrides: {detection.miss_rate: 2}}\n")
                .find("test.yaml:6: "),
            std::string::npos);
  EXPECT_EQ(error_of("name: x\nseeds: [1, 1]\narms: [{name: r, policy: random}]\nworlds: "
                     "[../worlds/paper_room.yaml]\n"),
            "test.yaml:2: seeds[1]: seed 1 is listed twice");
  EXPECT_EQ(error_of(head + "worlds: [../worlds/paper_room.yaml, ../worlds/paper_room.yaml]\n"),
            "test.yaml:4: worlds: the world paper_room is listed twice");
}

TEST(ExperimentSpec, AnArmTrainsInWorldsOfItsOwnAndTheyAreInItsKey) {
  const char* text = R"(name: t
seeds: [1, 2]
arms:
  - {name: rl-mix, policy: rl, train_steps: 100, train_worlds: [{generate: small, seeds: [1000, 1001]}]}
  - {name: frontier, policy: frontier}
worlds: [../worlds/paper_room.yaml, ../worlds/two_rooms.yaml]
)";
  const ExperimentSpec spec = parse(text);
  ASSERT_EQ(spec.arms[0].train_worlds.size(), 2U);
  EXPECT_EQ(spec.arms[0].train_worlds[1].name(), "small_1001");
  EXPECT_TRUE(spec.arms[1].train_worlds.empty());
  const std::vector<PlannedRun> runs = plan_runs(spec);
  EXPECT_NE(runs[0].key().find("train_worlds=generate:small:"), std::string::npos) << runs[0].key();
  // Another training world changes the trained arm's 4 runs and no other.
  std::string edited = text;
  edited.replace(edited.find("[1000, 1001]"), 12, "[1000, 1002]");
  const std::set<std::string> before = ids(text), after = ids(edited);
  std::set<std::string> kept;
  for (const std::string& id : after)
    if (before.count(id)) kept.insert(id);
  EXPECT_EQ(kept.size(), 4U);
  EXPECT_EQ(error_of("name: x\nseeds: [1]\narms:\n  - {name: f, policy: frontier, train_worlds: "
                     "[../worlds/paper_room.yaml]}\nworlds: [../worlds/paper_room.yaml]\n"),
            "test.yaml:4: arms[0].train_worlds: arm 'f' does not train (train_steps: 0)");
}

TEST(ExperimentSpec, OneRunPlannedAloneIsThatRunOfTheWholePlan) {
  const ExperimentSpec spec = parse(kSpec);
  const std::vector<PlannedRun> runs = plan_runs(spec);
  ASSERT_EQ(run_count(spec), runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const PlannedRun one = plan_run(spec, i);
    EXPECT_EQ(runs[i].index, i);
    EXPECT_EQ(one.index, i);
    EXPECT_EQ(one.key(), runs[i].key());
    EXPECT_EQ(one.label(), runs[i].label());
  }
  EXPECT_THROW(plan_run(spec, runs.size()), InputError);
}

TEST(ExperimentSpec, AWorldsKeyIsItsContentsNotWhereItsFileLies) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "sar_spec_key_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "a");
  fs::copy_file(kAssets + "/worlds/paper_room.yaml", dir / "a" / "paper_room.yaml");
  const std::string text =
      "name: k\nseeds: [1]\narms: [{name: r, policy: random}]\n"
      "worlds: [a/paper_room.yaml]\n";
  auto key_of = [&](const std::string& source) {
    const ExperimentSpec spec =
        parse_experiment_spec(text, source, {kConfig, kAssets + "/worlds/sets"});
    return plan_runs(spec).front().key();
  };
  const std::string here = key_of((dir / "spec.yaml").string());
  // The same spec and world elsewhere (a moved checkout, another mount point): the same key.
  fs::create_directories(dir / "moved" / "a");
  fs::copy_file(dir / "a" / "paper_room.yaml", dir / "moved" / "a" / "paper_room.yaml");
  EXPECT_EQ(key_of((dir / "moved" / "spec.yaml").string()), here);
  // An edited world: another key.
  std::ofstream(dir / "moved" / "a" / "paper_room.yaml", std::ios::app) << "# edited\n";
  EXPECT_NE(key_of((dir / "moved" / "spec.yaml").string()), here);
  // Two different worlds of one name would be one column value in the outputs: refused.
  const std::string clash =
      "name: k\nseeds: [1]\narms: [{name: r, policy: random}]\n"
      "worlds: [a/paper_room.yaml, moved/a/paper_room.yaml]\n";
  try {
    parse_experiment_spec(clash, (dir / "spec.yaml").string(), {kConfig, kAssets + "/worlds/sets"});
    ADD_FAILURE() << "two worlds called paper_room were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two worlds are called paper_room"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

TEST(ExperimentSpec, FiguresAreExplorationAndVictimsUnlessTheSpecSaysWhich) {
  const std::string head =
      "name: x\nseeds: [1]\narms: [{name: r, policy: random}]\nworlds: "
      "[../worlds/paper_room.yaml]\n";
  EXPECT_EQ(parse(head).figures, (std::vector<std::string>{"exploration", "victims"}));
  EXPECT_EQ(parse(head + "figures: [victims]\n").figures, std::vector<std::string>{"victims"});
  EXPECT_EQ(error_of(head + "figures: [heatmap]\n"),
            "test.yaml:5: figures[0]: 'heatmap' is not one of exploration, victims");
}

TEST(ExperimentSpec, ARelationBetweenOverriddenFieldsIsCheckedWhenPlanned) {
  const ExperimentSpec spec = parse(R"(name: r
seeds: [1]
arms: [{name: rl, policy: rl, overrides: {kinect.depth_min: 6}}]
worlds: [../worlds/paper_room.yaml]
)");
  try {
    plan_runs(spec);
    FAIL() << "depth_min above depth_max was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("arm rl: kinect.depth_min (6) must be < kinect.depth_max"),
              std::string::npos)
        << e.what();
  }
}

TEST(ExperimentSpec, ARunsHashIsTheHashOfItsKeyWhichTheRunsOfAGroupShare) {
  const ExperimentSpec spec = parse(kSpec);
  const std::vector<PlannedRun> runs = plan_runs(spec);
  for (const PlannedRun& r : runs) {
    EXPECT_EQ(r.hash, fnv1a64(r.key())) << r.label();
    EXPECT_NE(r.key().find("\nseed=" + std::to_string(r.seed) + "\n"), std::string::npos);
  }
  // The runs of one arm and condition share one group (configs and key parts planned once).
  EXPECT_EQ(runs[0].group, runs[1].group) << "two seeds";
  EXPECT_EQ(runs[0].group, runs[4].group) << "another world";
  EXPECT_NE(runs[0].group, runs[2].group) << "another condition";
}

TEST(ExperimentSpec, FnvOfAConcatenationContinuesFromTheFirstPart) {
  EXPECT_EQ(fnv1a64("world=a\nseed=1", fnv1a64("policy=rl")), fnv1a64("policy=rlworld=a\nseed=1"));
}

TEST(ExperimentSpec, AHundredThousandSeedsPlanAsOneGroupPerArm) {
  const ExperimentSpec spec = parse(R"(name: many
sensors: geometric
seeds: {first: 1, count: 100000}
arms:
  - {name: frontier, policy: frontier}
worlds:
  - ../worlds/paper_room.yaml
)");
  const std::vector<PlannedRun> runs = plan_runs(spec);
  ASSERT_EQ(runs.size(), 100000U);
  EXPECT_EQ(runs.front().group, runs.back().group);
  EXPECT_EQ(runs.back().seed, 100000U);
}

TEST(ExperimentSpec, MoreRunsThanThePlanLimitAreRefusedBeforePlanning) {
  std::string arms;
  for (int i = 0; i < 11; ++i) arms += "  - {name: f" + std::to_string(i) + ", policy: frontier}\n";
  const ExperimentSpec spec = parse(
      "name: many\nsensors: geometric\nseeds: {first: 1, count: "
      "100000}\narms:\n" +
      arms + "worlds:\n  - ../worlds/paper_room.yaml\n");
  try {
    plan_runs(spec);
    FAIL() << "planned";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is 1,100,000 runs; one spec plans at most 1,000,000"),
              std::string::npos)
        << e.what();
  }
}

TEST(ExperimentSpec, AMalformedWorldFileIsRefusedWhereTheSpecNamesIt) {
  const std::string dir = testing::TempDir() + "/spec_bad_world";
  std::filesystem::create_directories(dir);
  const std::string world = dir + "/broken.yaml";
  std::ofstream(world) << "name: broken\nwalls: [}\n";
  try {
    parse(
        "name: w\nsensors: geometric\nseeds: [1]\narms:\n  - {name: f, policy: frontier}\n"
        "worlds:\n  - ../worlds/paper_room.yaml\n  - " +
        world + "\n");
    FAIL() << "parsed";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.yaml:8: worlds[1]: "), std::string::npos) << m;
    EXPECT_NE(m.find("broken.yaml:2: YAML error"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace sar::experiment
