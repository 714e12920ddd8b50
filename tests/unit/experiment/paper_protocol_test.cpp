// One run of the paper's protocol per arm, in geometric mode.
#include "engine/experiment/paper_protocol.h"

#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/world/world_loader.h"

namespace sar::experiment {
namespace {

struct PaperProtocol : ::testing::Test {
  world::World world =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml");
  Config config;
  sensors::GeometricSensors sensors{world, sensors::CameraModel::from_config(config.kinect), config,
                                    1};
};

TEST_F(PaperProtocol, TheArmsAreThePapersThreeTrainingLengthsTheBaselinesAndTheBlindAblation) {
  std::vector<std::string> names;
  for (const Arm& a : paper_arms()) names.push_back(a.name);
  EXPECT_EQ(names, (std::vector<std::string>{"rl-250", "rl-500", "rl-1000", "random", "frontier",
                                             "rl-1000-blind"}));
  EXPECT_EQ(arm_named("rl-500").train_steps, 500);
  EXPECT_TRUE(arm_named("rl-1000-blind").blind);
  EXPECT_EQ(arm_named("rl-1000-blind").train_steps, 1000);
  EXPECT_FALSE(arm_named("rl-1000").blind);
  EXPECT_THROW(arm_named("rl-2000"), Error);
}

TEST_F(PaperProtocol, FrontierRunStopsWhenTheRoomIsExploredAndKeepsConsistentCurves) {
  long last_done = 0, last_total = 0;
  const RunResult r =
      run_arm(world, config, sensors, arm_named("frontier"), 3, 1000, [&](long done, long total) {
        EXPECT_GE(done, last_done);
        last_done = done;
        last_total = total;
      });
  EXPECT_GT(r.steps_to_explore, 0);
  EXPECT_LT(r.steps, 1000) << "the frontier agent runs out of frontiers long before the limit";
  EXPECT_EQ(static_cast<long>(r.coverage_curve.size()), r.steps);
  EXPECT_EQ(r.trail.size(), static_cast<std::size_t>(r.steps) + 1);
  EXPECT_DOUBLE_EQ(r.coverage_curve.back(), r.coverage);
  EXPECT_GE(r.coverage, config.episode.coverage_complete);
  for (std::size_t i = 1; i < r.coverage_curve.size(); ++i)
    EXPECT_GE(r.coverage_curve[i], r.coverage_curve[i - 1]);
  EXPECT_FALSE(r.learning_during_eval);
  EXPECT_EQ(last_done, last_total);
  EXPECT_GT(r.costmap.known_cells(), 0);
}

TEST_F(PaperProtocol, RlRunTrainsFirstAndIsReproducible) {
  const RunResult a = run_arm(world, config, sensors, {"rl-short", "rl", 60}, 5, 40);
  sensors::GeometricSensors again(world, sensors::CameraModel::from_config(config.kinect), config,
                                  1);
  const RunResult b = run_arm(world, config, again, {"rl-short", "rl", 60}, 5, 40);
  EXPECT_EQ(a.train_steps, 60);
  EXPECT_EQ(a.steps, 40);
  EXPECT_TRUE(a.learning_during_eval);
  EXPECT_EQ(a.coverage_curve, b.coverage_curve);
  EXPECT_EQ(a.pairs_curve, b.pairs_curve);
  const RunResult c = run_arm(world, config, again, {"rl-short", "rl", 60}, 6, 40);
  EXPECT_NE(a.coverage_curve, c.coverage_curve) << "another seed should give another run";
}

TEST_F(PaperProtocol, AcrossWorldsEachEvaluationStartsFromTheSameTrainedNetwork) {
  // Trained in the paper's room, evaluated in the office and then in the room: the room's
  // result is what evaluating in the room alone gives, so the office's evaluation (which learns
  // online) did not carry into it.
  const world::World office =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/office.yaml");
  sensors::GeometricSensors office_sensors{office, sensors::CameraModel::from_config(config.kinect),
                                           config, 1};
  const Arm arm{"rl-short", "rl", 60};
  const WorldSensors room{&world, &sensors}, in_office{&office, &office_sensors};
  const std::vector<WorldSensors> eval = {in_office, room};
  const std::vector<RunResult> across = run_arm_across({&room, 1}, eval, config, arm, 5, 40);
  ASSERT_EQ(across.size(), 2U);
  EXPECT_EQ(across[0].world, "office");
  EXPECT_EQ(across[1].world, "paper_room");
  sensors::GeometricSensors again(world, sensors::CameraModel::from_config(config.kinect), config,
                                  1);
  const RunResult alone = run_arm(world, config, again, arm, 5, 40);
  EXPECT_EQ(across[1].coverage_curve, alone.coverage_curve);
  EXPECT_EQ(across[1].trail.back().x, alone.trail.back().x);
  EXPECT_EQ(across[0].valid_pairs, office.valid_pair_count());
}

TEST_F(PaperProtocol, TheGeneralisationArmsAreTheTwoTrainingsAndTheBaselines) {
  std::vector<std::string> names;
  for (const Arm& a : generalisation_arms(2000)) names.push_back(a.name);
  EXPECT_EQ(names, (std::vector<std::string>{"rl-paper", "rl-mix", "random", "frontier"}));
  EXPECT_EQ(generalisation_arms(2000)[1].train_steps, 2000);
  EXPECT_EQ(arm_named("rl-mix").policy, "rl");
  EXPECT_THROW(run_arm_across({}, {}, config, arm_named("rl-mix"), 1, 10), LogicError)
      << "an arm that trains needs a world to train in";
}

// The victim output is trained as the classifier the paper describes: after 500 geometric
// training steps it judges the pairs it sees by the world's ground truth (two worlds, seeds
// outside the 1-10 the README's results use).
TEST(PaperProtocolOutcome, AfterFiveHundredStepsTheVictimOutputRecallsTheValidPairs) {
  const Config config;
  ClassifierCounts pooled;
  for (const char* name : {"paper_room", "two_rooms"}) {
    const world::World w =
        world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/" + name + ".yaml");
    for (std::uint64_t seed : {21, 22}) {
      sensors::GeometricSensors s(w, sensors::CameraModel::from_config(config.kinect), config,
                                  seed);
      const RunResult r = run_arm(w, config, s, arm_named("rl-500"), seed, 400);
      ASSERT_TRUE(r.classifier);
      EXPECT_GT(r.victims.classifier().sightings(), 20) << name << " seed " << seed;
      pooled += r.victims.classifier();
    }
  }
  ASSERT_TRUE(pooled.recall() && pooled.precision());
  std::cout << "victim output over " << pooled.sightings() << " sightings: precision "
            << *pooled.precision() << ", recall " << *pooled.recall() << "\n";
  EXPECT_GE(*pooled.recall(), 0.9);
  EXPECT_GE(*pooled.precision(), 0.9);
}

// The blind ablation sees no tag: its tag inputs stay 0 and it is paid no victim reward, but the
// pairs it finds are counted by the same rule.
TEST_F(PaperProtocol, TheBlindArmSeesNoTagAndIsPaidNoVictimRewardButItsPairsCount) {
  const Config blind = arm_config(config, arm_named("rl-1000-blind"));
  EXPECT_EQ(blind.learning.tag_inputs, "none");
  EXPECT_EQ(blind.rewards.victim, 0.0);
  EXPECT_EQ(arm_config(config, arm_named("rl-1000")).learning.tag_inputs, "onehot");
  EXPECT_EQ(arm_config(config, arm_named("rl-1000")).rewards.victim, config.rewards.victim);
  const RunResult r = run_arm(world, config, sensors, arm_named("rl-1000-blind"), 4, 200);
  EXPECT_EQ(r.train_steps, 1000);
  EXPECT_GE(r.victims.pairs_found(), 1);
  EXPECT_EQ(r.pairs_curve.back(), r.victims.pairs_found());
}

}  // namespace
}  // namespace sar::experiment
