// CRC-32C (core/crc32c.hpp, Boost.CRC) against its published check value and its defining
// properties: the bitwise polynomial division it computes, and continuation over parts.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "core/crc32c.hpp"

namespace freecool {
namespace {

// The definition, bit by bit (no table): reflected CRC with polynomial 0x82F63B78.
std::uint32_t bitwise_crc32c(const std::string& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char byte : bytes) {
    c ^= byte;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0x82F63B78u & (0u - (c & 1u)));
  }
  return ~c;
}

TEST(Crc32c, MatchesThePublishedCheckValue) {
  EXPECT_EQ(crc32c("123456789"), 0xE3069283u);
  EXPECT_EQ(crc32c(""), 0u);
}

TEST(Crc32c, MatchesRfc3720TestVectors) {
  // RFC 3720 B.4: 32 bytes of zeros, of 0xFF, and ascending 0..31.
  EXPECT_EQ(crc32c(std::string(32, '\0')), 0x8A9136AAu);
  EXPECT_EQ(crc32c(std::string(32, '\xFF')), 0x62A8AB43u);
  std::string ascending;
  for (int k = 0; k < 32; ++k) ascending.push_back(char(k));
  EXPECT_EQ(crc32c(ascending), 0x46DD794Eu);
}

TEST(Crc32c, TableAgreesWithTheBitwiseDefinitionAndContinuesOverParts) {
  std::string text;
  std::uint32_t x = 12345;
  for (int k = 0; k < 1000; ++k) {
    x = x * 1103515245u + 12345u;
    text.push_back(char(x >> 24));
    EXPECT_EQ(crc32c(text), bitwise_crc32c(text)) << k;
  }
  EXPECT_EQ(crc32c(std::string_view(text).substr(400), crc32c(std::string_view(text).substr(0, 400))),
            crc32c(text));
}

}  // namespace
}  // namespace freecool
