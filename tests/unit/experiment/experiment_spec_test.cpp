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
  EXPECT_EQ(first.max_steps, 300);
  EXPECT_DOUBLE_EQ(first.train_config.learning.gamma, 0.3);
  const PlannedRun& high = runs[2];
  EXPECT_EQ(high.condition->name, "high");
  EXPECT_EQ(high.eval_config.kinect_rgb.level, "high");
  EXPECT_DOUBLE_EQ(high.eval_config.detection.miss_rate, 0.25);
  EXPECT_EQ(high.train_config.kinect_rgb.level, "clean") << "conditions apply to evaluation only";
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
  ASSERT_EQ(spec.worlds.size(), 3U);
  EXPECT_EQ(spec.worlds[0].name(), "large_example");
  EXPECT_EQ(spec.worlds[2].name(), "small_example");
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

}  // namespace
}  // namespace sar::experiment
