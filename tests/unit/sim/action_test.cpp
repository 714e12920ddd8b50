// The discrete actions: names both ways, each action's target, and the Q-network's output order.
#include "engine/sim/action.h"

#include <gtest/gtest.h>

#include "engine/core/pose2.h"

namespace sar::sim {
namespace {

constexpr Action kAll[] = {Action::Forward, Action::R60, Action::R30, Action::R15, Action::L15,
                           Action::L30,     Action::L60, Action::L90, Action::R90};

TEST(Action, EveryNameParsesBackToItsAction) {
  for (const Action a : kAll) {
    const auto parsed = parse_action(action_name(a));
    ASSERT_TRUE(parsed.has_value()) << action_name(a);
    EXPECT_EQ(*parsed, a) << action_name(a);
  }
  EXPECT_STREQ(action_name(Action::Forward), "F");
  EXPECT_STREQ(action_name(Action::L90), "L90");
}

TEST(Action, UnknownNamesParseToNothing) {
  for (const char* name : {"", "f", "L45", "R", "Forward", "l15", " F"})
    EXPECT_FALSE(parse_action(name).has_value()) << "'" << name << "'";
}

TEST(Action, ForwardDrivesItsDistanceAndTurnsTurnOnTheSpotLeftPositive) {
  const ActionTarget f = action_target(Action::Forward, 0.5);
  EXPECT_EQ(f.distance, 0.5);
  EXPECT_EQ(f.angle, 0.0);
  EXPECT_EQ(action_target(Action::Forward, 0.3).distance, 0.3);
  struct Turn {
    Action a;
    double degrees;
  };
  for (const Turn& t : {Turn{Action::L15, 15}, Turn{Action::L30, 30}, Turn{Action::L60, 60},
                        Turn{Action::L90, 90}, Turn{Action::R15, -15}, Turn{Action::R30, -30},
                        Turn{Action::R60, -60}, Turn{Action::R90, -90}}) {
    const ActionTarget target = action_target(t.a, 0.5);
    EXPECT_EQ(target.distance, 0.0) << action_name(t.a);
    EXPECT_NEAR(target.angle, t.degrees * kPi / 180.0, 1e-15) << action_name(t.a);
  }
}

TEST(Action, NetworkOutputsAreForwardThenTurnsFromRightSixtyToLeftSixty) {
  const Action expected[] = {Action::Forward, Action::R60, Action::R30, Action::R15,
                             Action::L15,     Action::L30, Action::L60};
  for (int i = 0; i < 7; ++i) EXPECT_EQ(network_action(i), expected[i]) << "output " << i;
  // Turns in increasing angle, so neighbouring outputs are neighbouring motions.
  for (int i = 2; i < 7; ++i)
    EXPECT_GT(action_target(network_action(i), 0.5).angle,
              action_target(network_action(i - 1), 0.5).angle);
}

}  // namespace
}  // namespace sar::sim
