// The memory and disk estimate of a particle run (run_needs.hpp). Per particle, measured:
// checkpoint 2D 164-170 bytes, 3D 198 (nu = 0.05) to 337 (nu = 0.3); peak RSS 2D 494-511,
// 3D 684 (nu = 0.05) to 1083 (nu = 0.3) plus 4 D bytes of image counts, and ~35 MB of program
// and libraries.
#include "particles/run_needs.hpp"

#include <fmt/core.h>

#include "core/machine_limits.hpp"

namespace freecool::particles {

RunNeeds estimate_run_needs(const Case& c) {
  const double n = double(c.system.particles), nu = c.system.packing_fraction;
  const bool three = c.system.dimension == 3;
  RunNeeds needs;
  needs.checkpoint_bytes = 4096.0 + n * (three ? 177.0 + 520.0 * nu : 168.0);
  needs.memory_bytes = 40e6 + n * (three ? 650.0 + 1450.0 * nu : 510.0);
  return needs;
}

void require_run_fits(const Case& c, const std::filesystem::path& out) {
  const RunNeeds needs = estimate_run_needs(c);
  require_memory("system.particles", fmt::format("{}", c.system.particles), needs.memory_bytes);
  require_disk_space(out, needs.checkpoint_bytes, "the first checkpoint (particles.checkpoint)");
}

}  // namespace freecool::particles
