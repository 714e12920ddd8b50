// `sar sense --json` and `sar drive --json` print the objects of docs/architecture.md §12.
#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace sar::test {
namespace {

struct SarRun {
  int status = -1;
  std::string out;
};

/// Runs sar with arguments (stderr discarded), capturing stdout and the exit status.
SarRun run_sar(const std::string& args) {
  SarRun r;
  const std::string cmd = std::string(SAR_BINARY) + " " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

void expect_sense_shape(const nlohmann::json& j) {
  for (const char* k : {"x", "y", "yaw"}) EXPECT_TRUE(j["pose"][k].is_number()) << k;
  for (const char* k : {"left", "front", "right"}) EXPECT_TRUE(j["bumps"][k].is_boolean()) << k;
  const auto& scan = j["scan"];
  for (const char* k : {"angle_min", "angle_max", "angle_increment", "range_min", "range_max"})
    EXPECT_TRUE(scan[k].is_number()) << k;
  ASSERT_TRUE(scan["ranges"].is_array());
  EXPECT_EQ(scan["ranges"].size(), 640u);
  for (const auto& r : scan["ranges"]) EXPECT_TRUE(r.is_number() || r.is_null());
  EXPECT_LT(scan["angle_min"].get<double>(), 0.0);
  ASSERT_TRUE(j["sectors"].is_array());
  EXPECT_EQ(j["sectors"].size(), 11u);
  ASSERT_TRUE(j["tags"].is_array());
  ASSERT_TRUE(j["pairs"].is_array());
}

TEST(CliSense, JsonHasTheContractShapeInBothBackends) {
  for (const char* backend : {"geometric", "rendered"}) {
    // Facing pair 0 on the north wall from 1.7 m: both tags in view, a valid pair.
    const SarRun r = run_sar(std::string("sense --pose -2,3.3,1.5708 --json --sensors ") + backend);
    ASSERT_EQ(r.status, 0) << backend;
    const auto j = nlohmann::json::parse(r.out);
    expect_sense_shape(j);
    ASSERT_EQ(j["tags"].size(), 2u) << backend;
    EXPECT_EQ(j["tags"][0]["id"], 0);
    EXPECT_EQ(j["tags"][0]["role"], "feature");
    EXPECT_EQ(j["tags"][1]["role"], "target");
    EXPECT_EQ(j["tags"][0]["corners_px"].size(), 4u);
    EXPECT_NEAR(j["tags"][0]["distance"].get<double>(), 1.83, 0.05) << backend;
    ASSERT_EQ(j["pairs"].size(), 1u);
    EXPECT_EQ(j["pairs"][0]["pair"], 0);
    EXPECT_EQ(j["pairs"][0]["valid"], true);
    // Straight ahead the wall is 1.787 m from the optical centre.
    EXPECT_NEAR(j["scan"]["ranges"][320].get<double>(), 1.787, 0.01) << backend;
  }
}

TEST(CliSense, NoReturnIsNullInJson) {
  // Facing the room's longest diagonal from a corner: the far corner is beyond 5 m.
  const SarRun r = run_sar("sense --pose -4.5,-4.5,0.785 --json --sensors geometric");
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["scan"]["ranges"][320].is_null());
}

TEST(CliDrive, JsonReportsEveryActionAndTheFinalPose) {
  const SarRun r = run_sar("drive --pose -3,-3,0 --actions F,L90,F --json --sensors geometric");
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["actions"].size(), 3u);
  EXPECT_EQ(j["actions"][0]["action"], "F");
  EXPECT_EQ(j["actions"][1]["action"], "L90");
  EXPECT_NEAR(j["actions"][0]["distance"].get<double>(), 0.5, 0.02);
  EXPECT_NEAR(j["actions"][1]["turned"].get<double>(), 1.5708, 0.035);
  EXPECT_FALSE(j["actions"][2]["bumped"]["front"].get<bool>());
  EXPECT_NEAR(j["pose"]["x"].get<double>(), -2.5, 0.03);
  EXPECT_NEAR(j["pose"]["y"].get<double>(), -2.5, 0.03);
  EXPECT_NEAR(j["pose"]["yaw"].get<double>(), 1.5708, 0.035);
  for (const char* k : {"left", "front", "right"}) EXPECT_TRUE(j["bumps"][k].is_boolean());
}

TEST(CliDrive, DrivingIntoTheWallReportsTheBump) {
  const SarRun r = run_sar("drive --pose 4.4,0,0 --actions F,F --json --sensors geometric");
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["actions"][0]["bumped"]["front"].get<bool>());
  EXPECT_LT(j["pose"]["x"].get<double>(), 5.0 - 0.176 + 0.01);
}

}  // namespace
}  // namespace sar::test
