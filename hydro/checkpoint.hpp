// The checkpoint of a hydro run, DIR/hydro.checkpoint.h5: the case text, the state in natural
// order (dataset state [cells * dofs], written and read collectively, each rank its own block
// of cells, so that a checkpoint of P ranks resumes on Q), the run's progress as named scalars (with the number of samples and snapshots that
// DIR/hydro.h5(.partial) holds: the results themselves are in that file); and the
// check (core/case_identity.hpp) that it belongs to the physics of the case that resumes it.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/h5.hpp"
#include "hydro/fields_io.hpp"
#include "hydro/grid.hpp"
#include "hydro/solver.hpp"

namespace freecool::hydro {

// The scalars of a checkpoint, each an attribute of the same name in the file.
struct CheckpointScalars {
  double time = 0.0;
  std::int64_t steps = 0;
  std::int64_t rejected_steps = 0;
  double energy_dissipated = 0.0;
  double sink_total = 0.0;
  double collisions_per_particle = 0.0;
  double step_shrink = 1.0;           // < 1 while the step grows back after rejections
  std::int64_t next_target = 0;  // index into the clock of the run that wrote it
  std::int64_t snapshot_counter = 0;  // snapshots taken, /fields/0000 .. in the result file
  std::int64_t samples = 0;           // rows of /timeseries in the result file
  double wall_seconds = 0.0;
};

struct Checkpoint {
  CheckpointScalars scalars;
  std::vector<double> state;  // conserved dofs of the cells read (all, or a rank's block)
};

std::filesystem::path checkpoint_path(const std::filesystem::path& out_dir);

// Collective over `comm`: each rank writes `state`, the `dof` values of each cell of its
// `block` of the grid; the scalars are rank 0's. The file is written under a temporary name;
// after the collective close rank 0 reads it back, appends the seal (after the HDF5 bytes,
// which HDF5 ignores) and renames it to `path`.
void write_checkpoint(const std::filesystem::path& path, const std::string& case_text,
                      const h5::GridBlock& block, int dof, const CheckpointScalars& scalars,
                      std::span<const double> state, MPI_Comm comm = MPI_COMM_SELF);

// Serial. Reads a checkpoint (the whole state) for `run_case` on a grid of `cells`; throws
// InputError if the file is missing or unreadable, corrupt ("corrupt checkpoint FILE": its
// seal, a CRC-32C of the whole file, is missing or does not match; checked before HDF5
// reads it), or belongs to other physics or another grid.
Checkpoint read_checkpoint(const std::filesystem::path& path, const Case& run_case,
                           std::array<int, 3> cells);

// Collective over PETSC_COMM_WORLD: rank 0 checks the checkpoint as read_checkpoint does (the
// seal before anything else), the scalars reach every rank, and each rank reads the state of
// its own block of `grid`, whatever the number of ranks that wrote it. Throws InputError on
// every rank if rank 0's check fails.
Checkpoint load_checkpoint(const std::filesystem::path& path, const Case& run_case,
                           const Grid& grid);

}  // namespace freecool::hydro
