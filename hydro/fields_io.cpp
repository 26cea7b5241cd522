// hydro.h5 groups, the fields file of hydro.initial_file, and the XDMF sidecar (interface.md
// "hydro.h5"); see fields_io.hpp.
#include "hydro/fields_io.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/case.hpp"
#include "core/snapshots.hpp"
#include "core/xdmf.hpp"
#include "hydro/equations.hpp"

namespace freecool::hydro {
namespace {

// The index in the grid of cell `c` of `block` (both natural order).
std::size_t grid_index(const h5::GridBlock& block, std::size_t c) {
  const std::size_t i = block.begin[0] + c % block.size[0];
  const std::size_t j = block.begin[1] + (c / block.size[0]) % block.size[1];
  const std::size_t k = block.begin[2] + c / (block.size[0] * block.size[1]);
  return (k * block.grid[1] + j) * block.grid[0] + i;
}

void require_admissible(const Fields& f, const h5::GridBlock& block, const std::string& where) {
  const int dimension = f.dimension;
  for (std::size_t c = 0; c < f.size(); ++c) {
    const double nu = f.packing_fraction[c], T = f.granular_temperature[c];
    const std::size_t index = grid_index(block, c);
    if (!(nu > 0.0 && nu < packing_fraction_limit))
      throw InputError(fmt::format("{}: packing_fraction[{}] = {}: allowed 0 < nu < {} "
                                   "(floor empty cells when coarse-graining)",
                                   where, index, nu, packing_fraction_limit));
    if (!(T > 0.0 && std::isfinite(T)))
      throw InputError(fmt::format("{}: granular_temperature[{}] = {}: must be > 0 and finite",
                                   where, index, T));
    for (int a = 0; a < dimension; ++a)
      if (!std::isfinite(f.velocity[c * dimension + a]))
        throw InputError(fmt::format("{}: velocity[{}] is not finite", where, index));
  }
}

}  // namespace

const output::TimeSeries<Timeseries>& timeseries_fields() {
  static const output::TimeSeries<Timeseries> fields = {
      {"time", &Timeseries::time},
      {"tau", &Timeseries::tau},
      {"granular_temperature", &Timeseries::granular_temperature,
       "mass-weighted mean thermal temperature sum(n T)/sum(n)"},
      {"density_variance", &Timeseries::density_variance,
       "variance over cells of the packing fraction"},
      {"flow_kinetic_energy", &Timeseries::flow_kinetic_energy,
       "sum(n |u|^2/2)/sum(n), per particle, units of T0"},
      {"shear_mode_amplitude", &Timeseries::shear_mode_amplitude,
       "|(1/N_cells) sum u_y exp(-i k_min x)|; a wave A cos(k_min x) gives A/2"},
      {"density_mode_amplitude", &Timeseries::density_mode_amplitude,
       "|(1/N_cells) sum nu exp(-i k_min x)|; a wave A cos(k_min x) gives A/2"},
      {"particles", &Timeseries::particles},
      {"momentum", &Timeseries::momentum, {}, 3},
      {"total_energy", &Timeseries::total_energy},
      {"energy_dissipated", &Timeseries::energy_dissipated,
       "trapezoid integral over steps of sum(I dV) dt"},
      {"kinetic_temperature", &Timeseries::kinetic_temperature,
       "(2/D) total kinetic energy per particle (thermal + flow)"},
      {"min_packing_fraction", &Timeseries::min_packing_fraction},
      {"max_packing_fraction", &Timeseries::max_packing_fraction},
      {"min_temperature", &Timeseries::min_temperature},
      {"min_knudsen_number", &Timeseries::min_knudsen_number,
       "min over cells of lambda/h, lambda the Enskog mean free path at the cell's nu"},
      {"max_knudsen_number", &Timeseries::max_knudsen_number,
       "max over cells of lambda/h (the most dilute cell); > 1: cells finer than lambda"},
  };
  return fields;
}

void write_fields(h5::Group& group, const Fields& f, const h5::GridBlock& block) {
  group.write_block("packing_fraction", f.packing_fraction, block);
  group.write_block("velocity", f.velocity, block, std::size_t(f.dimension));
  group.write_block("granular_temperature", f.granular_temperature, block);
}

Fields read_fields_group(const h5::Group& group, int dimension, const h5::GridBlock& block,
                         const std::string& where) {
  Fields f;
  f.dimension = dimension;
  f.cells = {int(block.grid[0]), int(block.grid[1]), int(block.grid[2])};
  const std::size_t n = block.grid_cells();
  const auto read = [&](const std::string& name, std::size_t width) {
    if (!group.exists(name))
      throw InputError(fmt::format("{}: no dataset '{}' (expected packing_fraction [N], "
                                   "velocity [N x D], granular_temperature [N])", where, name));
    std::size_t values = 1;
    for (const hsize_t extent : group.shape(name)) values *= std::size_t(extent);
    if (values != n * width)
      throw InputError(fmt::format("{}: dataset '{}' has {} values, the grid {} x {} x {} "
                                   "(D = {}) needs {}", where, name, values, f.cells[0],
                                   f.cells[1], f.cells[2], dimension, n * width));
    try {
      return group.read_block(name, block, width);
    } catch (const h5::Error& error) {
      throw InputError(fmt::format("{}: dataset '{}': {}", where, name, error.what()));
    }
  };
  f.packing_fraction = read("packing_fraction", 1);
  f.velocity = read("velocity", std::size_t(dimension));
  f.granular_temperature = read("granular_temperature", 1);
  require_admissible(f, block, where);
  return f;
}

Fields read_fields_block(const std::filesystem::path& file, int dimension,
                         const h5::GridBlock& block, MPI_Comm comm) {
  const h5::Access access(comm);
  std::string message;
  Fields fields;
  try {
    bool missing = false;
    if (access.root()) missing = !std::filesystem::exists(file);
    if (access.collective()) MPI_Bcast(&missing, 1, MPI_CXX_BOOL, 0, comm);
    if (missing)
      throw InputError(fmt::format("hydro.initial_file = \"{}\": no such file", file.string()));
    try {
      h5::InputFile input(file, comm);
      fields = read_fields_group(input, dimension, block,
                                 fmt::format("hydro.initial_file \"{}\"", file.string()));
    } catch (const h5::Error& error) {
      throw InputError(fmt::format("hydro.initial_file = \"{}\": cannot be read as HDF5 ({})",
                                   file.string(), error.what()));
    }
  } catch (const InputError& error) {
    message = error.what();
  }
  if (!access.collective()) {
    if (!message.empty()) throw InputError(message);
    return fields;
  }
  // The lowest rank with an error tells it to all.
  int first = message.empty() ? access.size : access.rank;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == access.size) return fields;
  std::uint64_t size = message.size();
  MPI_Bcast(&size, 1, MPI_UINT64_T, first, comm);
  message.resize(std::size_t(size));
  MPI_Bcast(message.data(), int(size), MPI_CHAR, first, comm);
  throw InputError(message);
}

Fields read_fields(const std::filesystem::path& file, int dimension, std::array<int, 3> cells) {
  return read_fields_block(file, dimension, h5::GridBlock::whole(cells), MPI_COMM_SELF);
}

std::string xdmf_text(const std::string& h5_name, const std::vector<Snapshot>& snapshots,
                      int dimension, std::array<int, 3> cells, std::array<double, 3> cell_size,
                      bool time_is_tau) {
  std::vector<xdmf::Element> grids;
  for (const auto& s : snapshots) {
    const auto name = output::snapshot_name(std::size_t(s.index));
    grids.push_back(xdmf::mesh_grid(name, time_is_tau ? s.tau : s.time,
                                    h5_name + ":/fields/" + name, dimension, cells, cell_size,
                                    {"packing_fraction", "granular_temperature"}));
  }
  return xdmf::document("hydro", std::move(grids));
}

}  // namespace freecool::hydro
