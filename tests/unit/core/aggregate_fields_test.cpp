// aggregate_field_count: counts members of every kind the config sections use.
#include "engine/core/aggregate_fields.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace sar {
namespace {

struct Empty {};
struct OneDouble {
  double x = 1.0;
};
struct Mixed {
  int a = 0;
  double b = 0.0;
  bool c = false;
  std::string d = "d";
  std::vector<int> e = {1};
};

TEST(AggregateFieldCount, CountsMembersOfEachKind) {
  EXPECT_EQ(aggregate_field_count<Empty>(), 0U);
  EXPECT_EQ(aggregate_field_count<OneDouble>(), 1U);
  EXPECT_EQ(aggregate_field_count<Mixed>(), 5U);
}

}  // namespace
}  // namespace sar
