#include "app/report/axis_ticks.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace sar::report {
namespace {

TEST(AxisTicks, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  const AxisTicks t = nice_ticks(0, 1000, 8);
  EXPECT_DOUBLE_EQ(t.step, 200);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"0", "200", "400", "600", "800", "1000"}));
}

TEST(AxisTicks, TicksStayInsideAPaddedRangeWithFixedDecimals) {
  const AxisTicks t = nice_ticks(-0.05, 1.05, 7);
  EXPECT_DOUBLE_EQ(t.step, 0.2);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
}

TEST(AxisTicks, NeverMoreThanAskedFor) {
  for (int max = 2; max < 12; ++max) {
    const AxisTicks t = nice_ticks(-3.7, 41.2, max);
    EXPECT_LE(static_cast<int>(t.values.size()), max) << max;
    EXPECT_GE(t.values.size(), 1u);
    for (const double v : t.values) {
      EXPECT_GE(v, -3.7);
      EXPECT_LE(v, 41.2);
    }
  }
}

TEST(AxisTicks, ZeroIsNeverNegative) {
  const AxisTicks t = nice_ticks(-0.5, 0.5, 3);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"-0.5", "0.0", "0.5"}));
}

}  // namespace
}  // namespace sar::report
