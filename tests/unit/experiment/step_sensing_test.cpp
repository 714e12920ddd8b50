// The act-and-sense stage: Simbody executes an action while the Kinect takes a frame every sensor
// period and at the end; the frames are kept in order for the stages after it.
#include "engine/experiment/step_sensing.h"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/sensors/geometric_sensors.h"
#include "tests/unit/experiment/episode_fixture.h"

namespace sar::experiment {
namespace {

struct Sensing : ::testing::Test {
  Config config;
  sim::Robot robot{test::paper_room(), config};
  sensors::GeometricSensors sensors{test::paper_room(),
                                    sensors::CameraModel::from_config(config.kinect), config, 1};
  StepSensing sensing{robot, sensors, config};
  sensors::Observation obs;
  void SetUp() override { robot.reset(test::paper_room().start); }
};

TEST_F(Sensing, AForwardActionTakesAFrameEverySensorPeriodAndOneAtItsEnd) {
  const sim::ActionResult r = sensing.step(sim::Action::Forward, obs);
  // 0.5 m at 0.3 m/s takes about 1.7 s: frames at 0.6 s, 1.2 s and the end.
  const int expected = static_cast<int>(std::floor(r.sim_time / config.sim.sensor_period)) + 1;
  EXPECT_EQ(obs.frames, expected) << "action took " << r.sim_time << " s";
  ASSERT_EQ(static_cast<int>(sensing.frames().size()), obs.frames);
  // In order along the path, the last one where the base ended.
  const Pose2 start = test::paper_room().start;
  double last = -1.0;
  for (const sensors::SensorFrame& f : sensing.frames()) {
    const double d = std::hypot(f.pose.x - start.x, f.pose.y - start.y);
    EXPECT_GT(d, last);
    last = d;
  }
  EXPECT_EQ(sensing.frames().back().pose.x, obs.pose.x);
  EXPECT_EQ(obs.scan.ranges, sensing.frames().back().scan.ranges)
      << "the observation's scan is the last frame's";
  EXPECT_EQ(obs.sectors.size(), static_cast<std::size_t>(config.scan.sectors));
}

TEST_F(Sensing, ObserveTakesOneFrameWhereTheRobotStands) {
  sensing.step(sim::Action::Forward, obs);
  sensing.observe(obs);
  EXPECT_EQ(obs.frames, 1);
  ASSERT_EQ(sensing.frames().size(), 1U);
  EXPECT_EQ(sensing.frames()[0].pose.x, robot.pose().x);
}

TEST_F(Sensing, TheTagsOfEveryFrameAreMergedAndSortedById) {
  // Turning on the spot sweeps the room: tags come into view in different frames.
  for (int i = 0; i < 6; ++i) {
    sensing.step(sim::Action::L60, obs);
    for (std::size_t k = 1; k < obs.tags.size(); ++k) EXPECT_LT(obs.tags[k - 1].id, obs.tags[k].id);
    for (const sensors::SensorFrame& f : sensing.frames())
      for (const sensors::TagDetection& t : f.tags) {
        bool merged = false;
        for (const sensors::TagDetection& o : obs.tags) merged = merged || o.id == t.id;
        EXPECT_TRUE(merged) << "tag " << t.id << " of a frame is missing from the observation";
      }
  }
}

}  // namespace
}  // namespace sar::experiment
