// The episode snapshot's bytes: an exact round trip, and a clear error for every kind of bad data.
#include "engine/experiment/episode_snapshot.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/error_message.h"

namespace sar::experiment {
namespace {

EpisodeSnapshot sample() {
  EpisodeSnapshot e;
  e.episode = 3;
  e.sensors = "geometric";
  e.robot.q = {7.5, -4.0, std::nextafter(-4.0, 0.0)};  // an unwrapped yaw
  e.robot.u = {-0.0, 1e-300, -0.25};
  e.robot.time = 1234.5;
  e.robot.command.ramp_to(1234.5, 1234.52, 0.3, -0.1);
  e.robot.step_size = 0.0137;
  e.noise = "noise state 1 2 3";
  e.cells = std::string("\xff\x00\xfe\xff", 4);
  e.grid.state.exploring[7] = 0.125;
  e.grid.state.sensing[15] = 1.0;
  e.grid.state.exploring_unknown_area = 3.5;
  e.grid.state.sensing_unknown_area = 17.25;
  e.grid.exploring_decrease = 0.5;
  e.grid.sensing_increase = -0.75;
  e.discovered = {4, 0};
  sensors::Observation& o = e.observation;
  o.pose = Pose2{-4.0, -4.0, 0.785};
  o.bumps.left = o.bumps.right = true;
  o.scan.angle_min = -0.5;
  o.scan.angle_max = 0.5;
  o.scan.angle_increment = 0.001;
  o.scan.range_min = 0.45;
  o.scan.range_max = 5.0;
  o.scan.ranges = {1.25F, std::numeric_limits<float>::infinity(),
                   -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(),
                   std::nextafter(2.0F, 3.0F)};
  o.scan.bearings = {0.5, 0.25, 0.0, -0.25, -0.5};
  o.sectors = {1.0, 2.0, 3.0};
  o.tags.resize(2);
  o.tags[0].id = 7;
  o.tags[0].pair = 3;
  o.tags[0].role = world::TagRole::Target;
  o.tags[0].corners_px[2] = {10.5, 20.25};
  o.tags[0].position_optical = {0.1, -0.2, 2.5};
  o.tags[0].decision_margin = 80.0;
  o.tags[0].hamming = 1;
  o.tags[1].id = 12;
  o.pairs = {3};
  o.frames = 4;
  e.steps = 57;
  e.searched = std::string("\x00\xff\xfe\x00", 4);
  e.policy = std::string("memory\0", 7);
  return e;
}

std::string decode_error(const std::string& bytes) {
  return test::error_message_of([&] { decode_episode(bytes, "run.ckpt"); }, "a bad episode");
}

TEST(EpisodeSnapshot, RoundTripIsBitwiseExact) {
  const std::string bytes = encode_episode(sample());
  const EpisodeSnapshot r = decode_episode(bytes, "run.ckpt");
  EXPECT_EQ(encode_episode(r), bytes);
  EXPECT_EQ(r.robot.q, sample().robot.q);
  EXPECT_TRUE(std::signbit(r.robot.u[0]));
  EXPECT_EQ(r.robot.command.t1, 1234.52);
  EXPECT_EQ(r.cells, sample().cells);
  EXPECT_EQ(r.sensors, "geometric");
  EXPECT_EQ(r.discovered, (std::vector<int>{4, 0}));
  ASSERT_EQ(r.observation.scan.ranges.size(), 5u);
  EXPECT_TRUE(std::isnan(r.observation.scan.ranges[3]));
  EXPECT_EQ(r.observation.scan.ranges[2], -std::numeric_limits<float>::infinity());
  EXPECT_EQ(r.observation.scan.ranges[4], std::nextafter(2.0F, 3.0F));
  EXPECT_EQ(r.observation.tags[0].role, world::TagRole::Target);
  EXPECT_EQ(r.observation.tags[0].corners_px[2], Eigen::Vector2d(10.5, 20.25));
  EXPECT_TRUE(r.observation.bumps.left && r.observation.bumps.right && !r.observation.bumps.front);
  EXPECT_EQ(r.observation.frames, 4);
  EXPECT_EQ(r.steps, 57U);
  EXPECT_EQ(r.searched, sample().searched);
  EXPECT_EQ(r.policy, sample().policy);
}

TEST(EpisodeSnapshot, EveryTruncationIsAnErrorNamingTheFile) {
  const std::string bytes = encode_episode(sample());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::string message = decode_error(bytes.substr(0, n));
    ASSERT_EQ(message.rfind("run.ckpt: corrupt episode: ", 0), 0U) << n << ": " << message;
  }
}

TEST(EpisodeSnapshot, TrailingBytesAreAnError) {
  EXPECT_EQ(decode_error(encode_episode(sample()) + "xy"),
            "run.ckpt: corrupt episode: 2 unexpected bytes after the last field");
}

TEST(EpisodeSnapshot, FieldsOutOfRangeAreErrors) {
  EpisodeSnapshot e = sample();
  e.observation.scan.bearings.pop_back();
  EXPECT_EQ(decode_error(encode_episode(e)),
            "run.ckpt: corrupt episode: 5 scan ranges but 4 bearings");
  e = sample();
  e.observation.tags[1].role = static_cast<world::TagRole>(5);
  EXPECT_EQ(decode_error(encode_episode(e)), "run.ckpt: corrupt episode: tag role 5 out of range");
  e = sample();
  e.observation.pose.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(decode_error(encode_episode(e)),
            "run.ckpt: corrupt episode: the observation's pose is not finite");
  e = sample();
  e.observation.frames = -1;
  EXPECT_EQ(decode_error(encode_episode(e)), "run.ckpt: corrupt episode: a negative frame count");
}

TEST(EpisodeSnapshot, ACountLongerThanTheDataIsRejectedBeforeAllocating) {
  std::string bytes = encode_episode(sample());
  const std::size_t noise_at = 4 + 8 + 9 + 8 * 14;  // episode, sensors "geometric", robot
  for (int i = 0; i < 8; ++i) bytes[noise_at + i] = static_cast<char>(0xFF);
  const std::string message = decode_error(bytes);
  EXPECT_NE(message.find("'sensor noise' claims 18446744073709551615 entries"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace sar::experiment
