// CRC-32C (Castagnoli polynomial 0x1EDC6F41, reflected 0x82F63B78), the checksum of the
// checkpoints: table driven, one byte at a time (RFC 3720 appendix B.4; check value
// CRC-32C("123456789") = 0xE3069283).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace freecool::particles {

namespace crc32c_detail {
constexpr std::array<std::uint32_t, 256> make_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0x82F63B78u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}
inline constexpr std::array<std::uint32_t, 256> table = make_table();
}  // namespace crc32c_detail

// The CRC-32C of `bytes`; `previous` continues a checksum over data split in parts.
constexpr std::uint32_t crc32c(std::string_view bytes, std::uint32_t previous = 0) {
  std::uint32_t c = ~previous;
  for (const char byte : bytes)
    c = crc32c_detail::table[(c ^ std::uint8_t(byte)) & 0xFFu] ^ (c >> 8);
  return ~c;
}

}  // namespace freecool::particles
