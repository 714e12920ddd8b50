// CSV fields as RFC 4180 writes them: plain text stays as it is; commas, quotes and line breaks
// are quoted, so that a reader gets the field back whole.
#include "engine/core/csv.h"

#include <gtest/gtest.h>

namespace sar {
namespace {

TEST(Csv, PlainFieldsAreWrittenAsTheyAre) {
  EXPECT_EQ(csv_field("rl-1000"), "rl-1000");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("search_small_2000"), "search_small_2000");
  EXPECT_EQ(csv_field("a;b c'd"), "a;b c'd");
}

TEST(Csv, CommasQuotesAndLineBreaksAreQuotedAndQuotesDoubled) {
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("\""), "\"\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\rhere"), "\"cr\rhere\"");
  EXPECT_EQ(csv_field(",\",\n"), "\",\"\",\n\"");
}

}  // namespace
}  // namespace sar
