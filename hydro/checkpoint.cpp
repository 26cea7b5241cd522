// The hydro checkpoint (see checkpoint.hpp): HDF5 through core/h5, read on rank 0 and
// broadcast over PETSC_COMM_WORLD.
#include "hydro/checkpoint.hpp"

#include <petscsys.h>

#include <fmt/format.h>

#include <type_traits>

#include "core/case_identity.hpp"
#include "core/h5.hpp"

namespace freecool::hydro {

std::filesystem::path checkpoint_path(const std::filesystem::path& out_dir) {
  return out_dir / "hydro.checkpoint.h5";
}

void write_checkpoint(const std::filesystem::path& path, const std::string& case_text,
                      std::array<int, 3> cells, const CheckpointScalars& scalars,
                      const std::vector<double>& state) {
  auto file = h5::File::create(path, case_text);
  file.write("state", state);
  file.attribute("time", scalars.time);
  file.attribute("steps", scalars.steps);
  file.attribute("rejected_steps", scalars.rejected_steps);
  file.attribute("energy_dissipated", scalars.energy_dissipated);
  file.attribute("sink_total", scalars.sink_total);
  file.attribute("collisions_per_particle", scalars.collisions_per_particle);
  file.attribute("next_target", scalars.next_target);
  file.attribute("snapshot_counter", scalars.snapshot_counter);
  file.attribute("samples", scalars.samples);
  file.attribute("wall_seconds", scalars.wall_seconds);
  file.attribute("cells", std::vector<double>{double(cells[0]), double(cells[1]),
                                              double(cells[2])});
  file.commit();
}

Checkpoint read_checkpoint(const std::filesystem::path& path, const Case& run_case,
                           std::array<int, 3> cells) {
  if (!std::filesystem::exists(path))
    throw InputError(fmt::format("--resume: no checkpoint {} (run without --resume)",
                                 path.string()));
  try {
    h5::InputFile file(path);
    const Case saved = parse_case(file.read_string_attribute("case"), path.string());
    require_same_physics(saved, run_case, ResultKind::hydro, "--resume",
                         fmt::format("checkpoint {}", path.string()));
    const auto saved_cells = file.read_doubles_attribute("cells");
    if (saved_cells.size() != 3 || int(saved_cells[0]) != cells[0] ||
        int(saved_cells[1]) != cells[1] || int(saved_cells[2]) != cells[2])
      throw InputError(fmt::format("--resume: checkpoint {} has another grid", path.string()));
    Checkpoint checkpoint;
    checkpoint.state = file.read_doubles("state");
    auto& s = checkpoint.scalars;
    s.time = file.read_double_attribute("time");
    s.steps = file.read_integer_attribute("steps");
    s.rejected_steps = file.read_integer_attribute("rejected_steps");
    s.energy_dissipated = file.read_double_attribute("energy_dissipated");
    s.sink_total = file.read_double_attribute("sink_total");
    s.collisions_per_particle = file.read_double_attribute("collisions_per_particle");
    s.next_target = file.read_integer_attribute("next_target");
    s.snapshot_counter = file.read_integer_attribute("snapshot_counter");
    s.samples = file.read_integer_attribute("samples");
    s.wall_seconds = file.read_double_attribute("wall_seconds");
    return checkpoint;
  } catch (const h5::Error& error) {
    throw InputError(fmt::format("--resume: checkpoint {} is unreadable: {}", path.string(),
                                 error.what()));
  }
}

Checkpoint load_checkpoint(const std::filesystem::path& path, const Case& run_case,
                           std::array<int, 3> cells) {
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  Checkpoint checkpoint;
  int ok = 1;
  std::string message;
  if (rank == 0) {
    try {
      checkpoint = read_checkpoint(path, run_case, cells);
    } catch (const InputError& error) {
      ok = 0;
      message = error.what();
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, PETSC_COMM_WORLD);
  if (!ok) throw InputError(rank == 0 ? message : "--resume failed on rank 0");
  static_assert(std::is_trivially_copyable_v<CheckpointScalars>);
  MPI_Bcast(&checkpoint.scalars, int(sizeof checkpoint.scalars), MPI_BYTE, 0, PETSC_COMM_WORLD);
  return checkpoint;
}

}  // namespace freecool::hydro
