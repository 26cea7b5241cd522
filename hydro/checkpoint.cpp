// The hydro checkpoint (see checkpoint.hpp): HDF5 through core/h5, written collectively,
// sealed by a CRC-32C of the whole file (rank 0), checked on rank 0 and read collectively.
#include "hydro/checkpoint.hpp"

#include <fcntl.h>
#include <petscsys.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string_view>
#include <type_traits>

#include "core/case_identity.hpp"
#include "core/crc32c.hpp"
#include "core/h5.hpp"
#include "core/write_failure.hpp"
#include "hydro/equations.hpp"
#include "hydro/petsc_support.hpp"

namespace freecool::hydro {

namespace {

// Version of the checkpoint's content (the named scalars and the sealing below).
constexpr std::int64_t checkpoint_format = 3;  // 3: D + 3 dofs (the internal energy)

// The seal after the HDF5 bytes (HDF5 ignores bytes past its end of file): an 8-byte tag and
// the CRC-32C of every byte before the seal (4 bytes, little endian). Checked before HDF5
// parses anything, so no damaged byte reaches the HDF5 reader.
constexpr std::string_view seal_tag = "FCCRC32C";
constexpr std::size_t seal_size = seal_tag.size() + 4;

std::string seal_of(std::string_view bytes) {
  const std::uint32_t crc = crc32c(bytes);
  std::string seal(seal_tag);
  for (int b = 0; b < 4; ++b) seal.push_back(char((crc >> (8 * b)) & 0xFF));
  return seal;
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.eof() && in.fail()) throw std::runtime_error("cannot read " + path.string());
  return bytes;
}

std::string corrupt(const std::filesystem::path& path, const std::string& why) {
  return fmt::format("--resume: corrupt checkpoint {} ({}); remove it and run without --resume",
                     path.string(), why);
}

// Throws InputError unless the file ends with the seal of its other bytes.
void require_seal(const std::filesystem::path& path) {
  const std::string bytes = read_all(path);
  if (bytes.size() < seal_size ||
      std::string_view(bytes).substr(bytes.size() - seal_size, seal_tag.size()) != seal_tag)
    throw InputError(corrupt(path, "no checksum: cut short, or not a freecool checkpoint"));
  const std::string_view body = std::string_view(bytes).substr(0, bytes.size() - seal_size);
  if (seal_of(body) != std::string_view(bytes).substr(bytes.size() - seal_size))
    throw InputError(corrupt(path, "CRC-32C mismatch"));
}

// Appends the seal to `unsealed` and renames it to `path` (fsync first).
void seal_and_commit(const std::filesystem::path& unsealed, const std::filesystem::path& path) {
  const std::string seal = seal_of(read_all(unsealed));
  const int fd = ::open(unsealed.c_str(), O_WRONLY | O_APPEND | O_NOFOLLOW);
  if (fd < 0 || ::write(fd, seal.data(), seal.size()) != ssize_t(seal.size()) || ::fsync(fd) != 0) {
    const int error = errno;
    if (fd >= 0) ::close(fd);
    throw std::runtime_error(fmt::format("writing the checkpoint {} failed: {}",
                                         unsealed.string(), std::strerror(error)));
  }
  ::close(fd);
  std::filesystem::rename(unsealed, path);
}

}  // namespace

std::filesystem::path checkpoint_path(const std::filesystem::path& out_dir) {
  return out_dir / "hydro.checkpoint.h5";
}

static void write_parts(h5::File& file, const h5::GridBlock& block, int dof,
                        const CheckpointScalars& scalars, std::span<const double> state);

void write_checkpoint(const std::filesystem::path& path, const std::string& case_text,
                      const h5::GridBlock& block, int dof, const CheckpointScalars& scalars,
                      std::span<const double> state, MPI_Comm comm) {
  auto unsealed = path;
  unsealed += ".unsealed";
  // Rank 0's scalars (the wall clock differs between ranks).
  CheckpointScalars shared = scalars;
  static_assert(std::is_trivially_copyable_v<CheckpointScalars>);
  const h5::Access access(comm);
  if (access.collective()) MPI_Bcast(&shared, int(sizeof shared), MPI_BYTE, 0, comm);
  auto file = h5::File::create(unsealed, case_text, h5::File::Partial::remove, comm);
  try {
    write_parts(file, block, dof, shared, state);
  } catch (const h5::Error&) {
    keep_open_until_exit(std::move(file));
    std::error_code ignored;
    if (access.root()) std::filesystem::remove(unsealed.string() + ".partial", ignored);
    throw;
  }
  h5::on_root(access, [&] { seal_and_commit(unsealed, path); });
}

static void write_parts(h5::File& file, const h5::GridBlock& block, int dof,
                        const CheckpointScalars& scalars, std::span<const double> state) {
  file.write_block("state", state, block, std::size_t(dof), h5::CellValues::flat);
  file.attribute("checkpoint_format", checkpoint_format);
  file.attribute("time", scalars.time);
  file.attribute("steps", scalars.steps);
  file.attribute("rejected_steps", scalars.rejected_steps);
  file.attribute("energy_dissipated", scalars.energy_dissipated);
  file.attribute("sink_total", scalars.sink_total);
  file.attribute("collisions_per_particle", scalars.collisions_per_particle);
  file.attribute("step_shrink", scalars.step_shrink);
  file.attribute("next_target", scalars.next_target);
  file.attribute("snapshot_counter", scalars.snapshot_counter);
  file.attribute("samples", scalars.samples);
  file.attribute("wall_seconds", scalars.wall_seconds);
  file.attribute("cells", std::vector<double>{double(block.grid[0]), double(block.grid[1]),
                                              double(block.grid[2])});
  file.commit();
}

namespace {

// Reads a sealed checkpoint; throws InputError("corrupt ...") if HDF5 cannot read a part.
Checkpoint read_parts(const std::filesystem::path& path, std::string& case_text,
                      std::vector<double>& cells, std::size_t& state_values) {
  Checkpoint checkpoint;
  try {
    h5::InputFile file(path);
    if (file.read_integer_attribute("checkpoint_format") != checkpoint_format)
      throw InputError(corrupt(path, "unknown checkpoint_format"));
    case_text = file.read_string_attribute("case");
    cells = file.read_doubles_attribute("cells");
    state_values = 1;
    for (const hsize_t extent : file.shape("state")) state_values *= std::size_t(extent);
    auto& s = checkpoint.scalars;
    s.time = file.read_double_attribute("time");
    s.steps = file.read_integer_attribute("steps");
    s.rejected_steps = file.read_integer_attribute("rejected_steps");
    s.energy_dissipated = file.read_double_attribute("energy_dissipated");
    s.sink_total = file.read_double_attribute("sink_total");
    s.collisions_per_particle = file.read_double_attribute("collisions_per_particle");
    s.step_shrink = file.read_double_attribute("step_shrink");
    s.next_target = file.read_integer_attribute("next_target");
    s.snapshot_counter = file.read_integer_attribute("snapshot_counter");
    s.samples = file.read_integer_attribute("samples");
    s.wall_seconds = file.read_double_attribute("wall_seconds");
  } catch (const h5::Error& error) {
    throw InputError(corrupt(path, error.what()));
  }
  return checkpoint;
}

}  // namespace

namespace {

// Rank 0's checks of a checkpoint: its seal first, then its parts, physics and grid; the
// scalars.
CheckpointScalars check_checkpoint(const std::filesystem::path& path, const Case& run_case,
                                   std::array<int, 3> cells) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status))
    throw InputError(fmt::format("--resume: no checkpoint {} (run without --resume)",
                                 path.string()));
  if (!std::filesystem::is_regular_file(status))
    throw InputError(fmt::format("--resume: checkpoint {} is not a regular file", path.string()));
  if (::access(path.c_str(), R_OK) != 0)
    throw InputError(fmt::format("--resume: checkpoint {} cannot be read: {}", path.string(),
                                 std::strerror(errno)));
  require_seal(path);
  std::string case_text;
  std::vector<double> saved_cells;
  std::size_t state_values = 0;
  const Checkpoint checkpoint = read_parts(path, case_text, saved_cells, state_values);
  const Case saved = parse_case(case_text, path.string());
  require_same_physics(saved, run_case, ResultKind::hydro, "--resume",
                       fmt::format("checkpoint {}", path.string()));
  if (saved_cells.size() != 3 || int(saved_cells[0]) != cells[0] ||
      int(saved_cells[1]) != cells[1] || int(saved_cells[2]) != cells[2])
    throw InputError(fmt::format("--resume: checkpoint {} has another grid", path.string()));
  const std::size_t dofs = std::size_t(cells[0]) * std::size_t(cells[1]) * std::size_t(cells[2]) *
                           std::size_t(dof_count(run_case.system.dimension));
  if (state_values != dofs)
    throw InputError(corrupt(path, fmt::format("state has {} values, the grid needs {}",
                                               state_values, dofs)));
  return checkpoint.scalars;
}

// The state of `block` of a checked checkpoint.
std::vector<double> read_state(const std::filesystem::path& path, const h5::GridBlock& block,
                               int dof, MPI_Comm comm) {
  try {
    const h5::InputFile file(path, comm);
    return file.read_block("state", block, std::size_t(dof));
  } catch (const h5::Error& error) {
    throw InputError(corrupt(path, error.what()));
  }
}

}  // namespace

Checkpoint read_checkpoint(const std::filesystem::path& path, const Case& run_case,
                           std::array<int, 3> cells) {
  Checkpoint checkpoint;
  checkpoint.scalars = check_checkpoint(path, run_case, cells);
  checkpoint.state = read_state(path, h5::GridBlock::whole(cells),
                                dof_count(run_case.system.dimension), MPI_COMM_SELF);
  return checkpoint;
}

Checkpoint load_checkpoint(const std::filesystem::path& path, const Case& run_case,
                           const Grid& grid) {
  Checkpoint checkpoint;
  on_rank_zero([&] { checkpoint.scalars = check_checkpoint(path, run_case, grid.cells()); },
               "--resume failed on rank 0");
  static_assert(std::is_trivially_copyable_v<CheckpointScalars>);
  MPI_Bcast(&checkpoint.scalars, int(sizeof checkpoint.scalars), MPI_BYTE, 0, PETSC_COMM_WORLD);
  checkpoint.state = read_state(path, grid.owned_block(), grid.dof(), PETSC_COMM_WORLD);
  return checkpoint;
}

}  // namespace freecool::hydro
