#include <gtest/gtest.h>

#include <string>

#include "ajar/trace/crc32.hpp"

namespace ajar::trace {
namespace {

TEST(Crc32, MatchesTheStandardCheckValue) {
  // The CRC-32/ISO-HDLC check value: CRC of the ASCII digits "123456789".
  const std::string digits = "123456789";
  EXPECT_EQ(crc32(digits.data(), digits.size()), 0xCBF43926u);
  EXPECT_EQ(crc32(nullptr, 0), 0u);
}

TEST(Crc32, IncrementalEqualsOneShotAtEverySplit) {
  std::string text;
  for (int i = 0; i < 100; ++i) text += static_cast<char>(i * 37 + 11);
  const uint32_t whole = crc32(text.data(), text.size());
  for (size_t split = 0; split <= text.size(); ++split) {
    uint32_t c = crc32_update(0, text.data(), split);
    c = crc32_update(c, text.data() + split, text.size() - split);
    ASSERT_EQ(c, whole) << "split at " << split;
  }
}

}  // namespace
}  // namespace ajar::trace
