// The memory and disk estimate of a hydro run (run_needs.hpp).
#include "hydro/run_needs.hpp"

#include <fmt/core.h>

#include <cmath>

#include "core/machine_limits.hpp"
#include "hydro/petsc_support.hpp"

namespace freecool::hydro {

constexpr double bytes_per_cell_and_field = 170.0;
constexpr double bytes_per_rank = 50e6;

RunNeeds estimate_run_needs(const Case& c) {
  const int d = c.system.dimension;
  const double cells = std::pow(double(c.hydro.cells), d);
  const double fields = d + 2;  // density, momentum, energy
  return {cells * fields * bytes_per_cell_and_field, 65536.0 + cells * fields * 8.0};
}

void require_run_fits(const Case& c, const std::filesystem::path& out) {
  int ranks = 1, rank = 0, node_ranks = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &ranks);
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm node;
  MPI_Comm_split_type(PETSC_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &node_ranks);
  MPI_Comm_free(&node);
  const RunNeeds needs = estimate_run_needs(c);
  // The grid is spread evenly over the ranks; rank 0's node holds its ranks' share.
  const double node_bytes =
      node_ranks * (bytes_per_rank + needs.memory_bytes / double(ranks));
  on_rank_zero([&] {
    require_memory("hydro.cells", fmt::format("{}", c.hydro.cells), node_bytes);
    require_disk_space(out, needs.checkpoint_bytes, "the first checkpoint (hydro.checkpoint.h5)");
  }, "the run does not fit the machine (see rank 0)");
}

}  // namespace freecool::hydro
