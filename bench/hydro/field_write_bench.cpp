// Write time of one hydro snapshot (the three datasets of /fields/NNNN, packing_fraction
// [N], velocity [N x 2], granular_temperature [N]) on a 2D grid, two ways on the same state:
//   gather      the state gathered to rank 0 in natural order (Grid::gather_natural), then
//               written there by one process;
//   collective  each rank writes its own block of the same datasets (hydro/fields_io.hpp,
//               the collective mode of core/h5.hpp).
// Each time runs from the first rank's start to the last rank's end, and includes creating
// and committing the file (provenance, fsync, rename). The two ways alternate; the medians of
// the repetitions are printed. Usage:
//   field_write_bench [cells=512] [repetitions=7] [directory=$TMPDIR or /tmp]
//   mpirun -n 2 field_write_bench ...
#include <mpi.h>
#include <petscdmda.h>

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/h5.hpp"
#include "hydro/fields_io.hpp"
#include "hydro/grid.hpp"
#include "hydro/solver.hpp"

namespace {

using namespace freecool;
namespace fs = std::filesystem;

double seconds_now() { return MPI_Wtime(); }

// Packing fraction, velocity and temperature standing in for the fields: slots of the dofs.
hydro::Fields fields_of(const hydro::Grid& grid, const std::vector<double>& dofs) {
  hydro::Fields f;
  f.cells = grid.cells();
  f.dimension = 2;
  const std::size_t dof = std::size_t(grid.dof()), n = dofs.size() / dof;
  for (std::size_t c = 0; c < n; ++c) {
    f.packing_fraction.push_back(dofs[dof * c]);
    f.velocity.push_back(dofs[dof * c + 1]);
    f.velocity.push_back(dofs[dof * c + 2]);
    f.granular_temperature.push_back(dofs[dof * c + 3]);
  }
  return f;
}

double write_gathered(const hydro::Grid& grid, Vec U, const fs::path& path) {
  MPI_Barrier(PETSC_COMM_WORLD);
  const double start = seconds_now();
  const auto natural = grid.gather_natural(U);
  if (grid.rank() == 0) {
    auto file = h5::File::create(path, "bench");
    auto group = file.create_group("fields/0000");
    hydro::write_fields(group, fields_of(grid, natural), h5::GridBlock::whole(grid.cells()));
    file.commit();
  }
  MPI_Barrier(PETSC_COMM_WORLD);
  return seconds_now() - start;
}

double write_collectively(const hydro::Grid& grid, Vec U, const fs::path& path) {
  MPI_Barrier(PETSC_COMM_WORLD);
  const double start = seconds_now();
  auto file = h5::File::create(path, "bench", h5::File::Partial::remove, PETSC_COMM_WORLD);
  auto group = file.create_group("fields/0000");
  hydro::write_fields(group, fields_of(grid, grid.owned_values(U)), grid.owned_block());
  file.commit();
  MPI_Barrier(PETSC_COMM_WORLD);
  return seconds_now() - start;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  hydro::ensure_petsc_initialized();
  const int cells = argc > 1 ? std::atoi(argv[1]) : 512;
  const int repetitions = argc > 2 ? std::atoi(argv[2]) : 7;
  const char* tmp = std::getenv("TMPDIR");
  const fs::path directory = argc > 3 ? fs::path(argv[3]) : fs::path(tmp ? tmp : "/tmp");
  {
    const hydro::Grid grid(2, {cells, cells, 1}, 100.0);
    Vec U;
    DMCreateGlobalVector(grid.dm(), &U);
    VecSetRandom(U, nullptr);
    const auto path = directory / fmt::format("field_write_bench_{}.h5", cells);
    std::vector<double> gathered, collective;
    for (int k = 0; k < repetitions; ++k) {
      gathered.push_back(write_gathered(grid, U, path));
      collective.push_back(write_collectively(grid, U, path));
    }
    if (grid.rank() == 0) {
      fs::remove(path);
      fmt::print("{}^2 snapshot ({:.1f} MB), {} rank(s), medians of {}: gather to rank 0 {:.1f} ms, "
                 "collective {:.1f} ms\n",
                 cells, 32.0 * cells * cells / 1e6, hydro::world_size(), repetitions,
                 1e3 * median(gathered), 1e3 * median(collective));
    }
    VecDestroy(&U);
  }
  PetscFinalize();
}
