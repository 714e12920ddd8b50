// CRC-32 (IEEE): the standard check values, and that it sees every kind of corruption a
// checkpoint file can suffer.
#include "engine/learning/crc32.h"

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

namespace sar::learning {
namespace {

TEST(Crc32, MatchesTheStandardCheckValues) {
  EXPECT_EQ(crc32("123456789"), 0xCBF43926U);
  EXPECT_EQ(crc32(""), 0x00000000U);
  EXPECT_EQ(crc32("a"), 0xE8B7BE43U);
  EXPECT_EQ(crc32("The quick brown fox jumps over the lazy dog"), 0x414FA339U);
}

TEST(Crc32, ReadsBytesAboveOneTwentySevenAndEmbeddedZerosAsUnsigned) {
  EXPECT_EQ(crc32(std::string(1, '\xFF')), 0xFF000000U);
  EXPECT_EQ(crc32(std::string("\0\0\0\0", 4)), 0x2144DF1CU);
  EXPECT_NE(crc32(std::string("ab\0", 3)), crc32("ab"));
}

TEST(Crc32, EverySingleBitFlipChangesIt) {
  const std::string data = "sar checkpoint payload \x01\x80\xfe";
  const std::uint32_t good = crc32(data);
  for (std::size_t i = 0; i < data.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      std::string bad = data;
      bad[i] = static_cast<char>(bad[i] ^ (1 << bit));
      EXPECT_NE(crc32(bad), good) << "byte " << i << " bit " << bit;
    }
  EXPECT_NE(crc32(data.substr(0, data.size() - 1)), good) << "a truncated file";
}

}  // namespace
}  // namespace sar::learning
