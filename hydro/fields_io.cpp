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

std::size_t cell_count(std::array<int, 3> cells) {
  return std::size_t(cells[0]) * std::size_t(cells[1]) * std::size_t(cells[2]);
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

void write_fields(h5::Group& group, const Fields& f) {
  group.write("packing_fraction", f.packing_fraction);
  group.write("velocity", f.velocity, f.size(), std::size_t(f.dimension));
  group.write("granular_temperature", f.granular_temperature);
}

Fields read_fields_group(const h5::Group& group, int dimension, std::array<int, 3> cells,
                         const std::string& where) {
  Fields f;
  f.dimension = dimension;
  f.cells = cells;
  const std::size_t n = cell_count(cells);
  const auto read = [&](const std::string& name, std::size_t expected) {
    if (!group.exists(name))
      throw InputError(fmt::format("{}: no dataset '{}' (expected packing_fraction [N], "
                                   "velocity [N x D], granular_temperature [N])", where, name));
    auto values = group.read_doubles(name);
    if (values.size() != expected)
      throw InputError(fmt::format("{}: dataset '{}' has {} values, the grid {} x {} x {} "
                                   "(D = {}) needs {}", where, name, values.size(), cells[0],
                                   cells[1], cells[2], dimension, expected));
    return values;
  };
  f.packing_fraction = read("packing_fraction", n);
  f.velocity = read("velocity", n * std::size_t(dimension));
  f.granular_temperature = read("granular_temperature", n);
  for (std::size_t i = 0; i < n; ++i) {
    const double nu = f.packing_fraction[i], T = f.granular_temperature[i];
    if (!(nu > 0.0 && nu < packing_fraction_limit))
      throw InputError(fmt::format("{}: packing_fraction[{}] = {}: allowed 0 < nu < {} "
                                   "(floor empty cells when coarse-graining)",
                                   where, i, nu, packing_fraction_limit));
    if (!(T > 0.0 && std::isfinite(T)))
      throw InputError(fmt::format("{}: granular_temperature[{}] = {}: must be > 0 and finite",
                                   where, i, T));
    for (int a = 0; a < dimension; ++a)
      if (!std::isfinite(f.velocity[i * dimension + a]))
        throw InputError(fmt::format("{}: velocity[{}] is not finite", where, i));
  }
  return f;
}

Fields read_fields(const std::filesystem::path& file, int dimension, std::array<int, 3> cells) {
  if (!std::filesystem::exists(file))
    throw InputError(fmt::format("hydro.initial_file = \"{}\": no such file", file.string()));
  try {
    h5::InputFile input(file);
    return read_fields_group(input, dimension, cells,
                             fmt::format("hydro.initial_file \"{}\"", file.string()));
  } catch (const h5::Error& error) {
    throw InputError(fmt::format("hydro.initial_file = \"{}\": cannot be read as HDF5 ({})",
                                 file.string(), error.what()));
  }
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
