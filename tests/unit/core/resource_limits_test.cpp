// The sizes sar refuses up front: counting cells and parameters without overflowing, and the
// numbers as the messages print them.
#include "engine/core/resource_limits.h"

#include <limits>

#include <gtest/gtest.h>

namespace sar {
namespace {

TEST(ResourceLimits, GridCellsCountAsTheMapsDoAndNeverOverflow) {
  EXPECT_EQ(grid_cells_for(10.4, 10.4, 0.05), 208 * 208);
  EXPECT_EQ(grid_cells_for(0.01, 0.01, 0.05), 1) << "at least one cell each way";
  EXPECT_EQ(grid_cells_for(10.0, 10.0, 0.05), 200 * 200) << "an exact multiple is not rounded up";
  EXPECT_EQ(grid_cells_for(1000.4, 1000.4, 0.05), std::int64_t{20008} * 20008);
  EXPECT_EQ(grid_cells_for(1e300, 1e300, 1e-300), -1);
  EXPECT_EQ(grid_cells_for(10.0, 10.0, 0.0), -1);
}

TEST(ResourceLimits, NetworkParametersCountWeightsAndBiases) {
  EXPECT_EQ(network_parameters_for({52, 26, 8}), 53 * 26 + 27 * 8);
  EXPECT_EQ(network_parameters_for({52}), -1);
  EXPECT_EQ(network_parameters_for({52, 0, 8}), -1);
  std::vector<int> huge(100000, 2000000000);
  EXPECT_EQ(network_parameters_for(huge), -1) << "overflow is refused, not wrapped";
  EXPECT_GT(network_parameters_for({52, 4096, 4096, 4096, 8}), kMaxNetworkParameters);
  EXPECT_LE(network_parameters_for({52, 4096, 4096, 8}), kMaxNetworkParameters);
}

TEST(ResourceLimits, NumbersAndSizesReadAsInTheMessages) {
  EXPECT_EQ(with_commas(0), "0");
  EXPECT_EQ(with_commas(999), "999");
  EXPECT_EQ(with_commas(1000), "1,000");
  EXPECT_EQ(with_commas(33554432), "33,554,432");
  EXPECT_EQ(with_commas(-1234567), "-1,234,567");
  EXPECT_EQ(with_commas(std::numeric_limits<std::int64_t>::min()), "-9,223,372,036,854,775,808");
  EXPECT_EQ(describe_bytes(812.0 * 1024 * 1024), "812 MiB");
  EXPECT_EQ(describe_bytes(3.4 * 1024 * 1024 * 1024), "3.4 GiB");
  EXPECT_GT(physical_memory_bytes(), 0U);
}

}  // namespace
}  // namespace sar
