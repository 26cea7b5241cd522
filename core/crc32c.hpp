// CRC-32C (Castagnoli polynomial 0x1EDC6F41, reflected, RFC 3720 appendix B.4; check value
// CRC-32C("123456789") = 0xE3069283), the checksum that seals the particle and hydro
// checkpoints, computed by Boost.CRC.
#pragma once

#include <boost/crc.hpp>

#include <cstdint>
#include <string_view>

namespace freecool {

// The CRC-32C of `bytes`; `previous` continues a checksum over data split in parts.
inline std::uint32_t crc32c(std::string_view bytes, std::uint32_t previous = 0) {
  // Boost takes the initial remainder unreflected: the running register of a reflected CRC
  // is the bit reversal of (previous checksum XOR the final XOR).
  std::uint32_t running = previous ^ 0xFFFFFFFFu, initial = 0;
  for (int bit = 0; bit < 32; ++bit, running >>= 1) initial = (initial << 1) | (running & 1u);
  boost::crc_optimal<32, 0x1EDC6F41, 0xFFFFFFFF, 0xFFFFFFFF, true, true> crc(initial);
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

}  // namespace freecool
