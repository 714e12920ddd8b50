// `sar bench --json` prints one object: both backends' rates and breakdowns and the
// machine. Only the shape and the bookkeeping are checked, never a speed.
#include <array>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace sar::test {
namespace {

/// Runs sar with arguments (stderr discarded); stdout, or "" when it failed.
std::string run_sar(const std::string& args, int& status) {
  const std::string cmd = std::string(SAR_BINARY) + " " + args + " 2>/dev/null";
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return out;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int st = pclose(p);
  status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

void expect_breakdown(const nlohmann::json& b, bool rendered) {
  double sum = 0.0;
  for (const char* k :
       {"physics", "render_readback", "tag_detection", "scan_costmap", "learning", "other"}) {
    ASSERT_TRUE(b[k].is_number()) << k;
    EXPECT_GE(b[k].get<double>(), 0.0) << k;
    sum += b[k].get<double>();
  }
  EXPECT_NEAR(b["total"].get<double>(), sum, 1e-9);
  EXPECT_GT(b["physics"].get<double>(), 0.0);
  if (rendered) {
    EXPECT_GT(b["render_readback"].get<double>(), 0.0);
    EXPECT_GT(b["tag_detection"].get<double>(), 0.0);
  } else {
    EXPECT_EQ(b["render_readback"].get<double>(), 0.0);
  }
}

TEST(CliBench, JsonHasBothBackendsTheFloorAndTheMachine) {
  int status = -1;
  const std::string out = run_sar("bench --steps 3 --json", status);
  ASSERT_EQ(status, 0);
  const nlohmann::json j = nlohmann::json::parse(out);
  const auto& r = j["rendered"];
  for (const char* k : {"steps_per_s", "floor_steps_per_s", "overlapped_floor_steps_per_s",
                        "frames_per_step", "sim_speed"})
    ASSERT_TRUE(r[k].is_number()) << k;
  EXPECT_GT(r["floor_steps_per_s"].get<double>(), 0.0);
  EXPECT_GE(r["frames_per_step"].get<double>(), 1.0);  // at least the frame at the end of an action
  expect_breakdown(r["breakdown_ms"], true);
  const auto& g = j["geometric"];
  ASSERT_TRUE(g["steps_per_s"].is_number());
  EXPECT_FALSE(g.contains("floor_steps_per_s"));
  expect_breakdown(g["breakdown_ms"], false);
  for (const char* k : {"cpu", "gl_renderer", "build_type", "compiler"})
    EXPECT_TRUE(j["machine"][k].is_string()) << k;
  EXPECT_GE(j["machine"]["cores"].get<int>(), 1);
}

}  // namespace
}  // namespace sar::test
