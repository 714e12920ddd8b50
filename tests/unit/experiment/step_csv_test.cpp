// The per-step CSV: one fixed-format row per record, an empty field for a value the policy does
// not have, and the file in place only once it is complete.
#include "engine/experiment/step_csv.h"

#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "engine/core/unfinished_outputs.h"
#include "engine/core/yaml_reader.h"

namespace sar::experiment {
namespace {

std::string temp(const std::string& name) {
  return (std::filesystem::path(testing::TempDir()) / name).string();
}

TEST(StepCsv, WritesTheHeaderAndOneFixedFormatRowPerStep) {
  const std::string path = temp("steps.csv");
  std::filesystem::remove(path);  // left by an earlier run
  {
    StepCsv csv(path);
    StepRecord r;
    r.step = 3;
    r.episode = 1;
    r.choice.action = sim::Action::L30;
    r.choice.q = 0.25;
    r.choice.victim_output = 0.5;
    r.tau = 0.8;
    r.reward.collision = -0.5;
    r.coverage = 0.125;
    r.pairs_found = 2;
    r.pairs_in_view = {0, 7};
    r.pose = {1.0, -2.0, 0.5};
    r.bumps.front = true;
    r.frames = 3;
    csv.write(r);
    EXPECT_FALSE(std::filesystem::exists(path)) << "the file appears only once it is complete";
    csv.close();
  }
  EXPECT_EQ(read_text_file(path),
            std::string(StepCsv::header()) +
                "\n3,1,L30,0.800000,-0.500000,0.000000,0.000000,-0.500000,0.250000,0.500000,"
                "0.125000,2,0;7,1.0000,-2.0000,0.5000,0,1,0,3\n");
}

TEST(StepCsv, ARunThatEndsBeforeCloseLeavesTheOldFileAndKeepsItsRowsAsPartial) {
  const std::string path = temp("kept.csv");
  std::filesystem::remove(path + ".partial");
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("the user's data\n", f);
    std::fclose(f);
  }
  try {
    StepCsv csv(path);
    StepRecord r;
    r.step = 1;
    csv.write(r);
    throw std::runtime_error("the run failed at step 1");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_text_file(path), "the user's data\n");
  const std::string kept = read_text_file(path + ".partial");
  EXPECT_EQ(kept.substr(0, kept.find('\n')), StepCsv::header());
  EXPECT_EQ(kept.substr(kept.find('\n') + 1, 2), "1,") << "the row written is kept";
  clear_unfinished_outputs();
}

TEST(StepCsv, AValueThePolicyDoesNotHaveIsAnEmptyField) {
  const std::string path = temp("frontier.csv");
  {
    StepCsv csv(path);
    StepRecord r;  // a choice without values: q and victim output are NaN
    csv.write(r);
    csv.close();
  }
  const std::string text = read_text_file(path);
  EXPECT_NE(text.find(",0.000000,,,0.000000,"), std::string::npos) << text;
}

}  // namespace
}  // namespace sar::experiment
