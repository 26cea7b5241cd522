// Sweep point folder names from the hash of the resolved case (point_name.hpp).
#include "comparisons/point_name.hpp"

#include <fmt/format.h>

#include "core/case_identity.hpp"

namespace freecool::comparisons {

std::uint64_t fnv1a_64(std::string_view text) {
  std::uint64_t hash = 14695981039346656037ull;  // offset basis
  for (const unsigned char byte : text) {
    hash ^= byte;
    hash *= 1099511628211ull;  // FNV prime
  }
  return hash;
}

std::string case_hash(const Case& c, int digits, bool particle_runs) {
  const std::string identity =
      result_identity(c) + (particle_runs ? "" : "\nparticle_runs = false");
  return fmt::format("{:016x}", fnv1a_64(identity)).substr(0, std::size_t(digits));
}

std::string point_folder_name(const Case& c, const std::string& stem, bool particle_runs) {
  return case_hash(c, 10, particle_runs) + "_" + stem + (particle_runs ? "" : "_hydro");
}

}  // namespace freecool::comparisons
