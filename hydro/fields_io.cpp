// hydro.h5 groups, the fields file of hydro.initial_file, and the XDMF sidecar (interface.md
// "hydro.h5"); see fields_io.hpp.
#include "hydro/fields_io.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/case.hpp"
#include "hydro/equations.hpp"

namespace freecool::hydro {
namespace {

std::size_t cell_count(std::array<int, 3> cells) {
  return std::size_t(cells[0]) * std::size_t(cells[1]) * std::size_t(cells[2]);
}

}  // namespace

const std::array<TimeseriesColumn, 15> timeseries_columns{{
    {"time", &Timeseries::time, 1},
    {"tau", &Timeseries::tau, 1},
    {"granular_temperature", &Timeseries::granular_temperature, 1},
    {"density_variance", &Timeseries::density_variance, 1},
    {"flow_kinetic_energy", &Timeseries::flow_kinetic_energy, 1},
    {"shear_mode_amplitude", &Timeseries::shear_mode_amplitude, 1},
    {"density_mode_amplitude", &Timeseries::density_mode_amplitude, 1},
    {"particles", &Timeseries::particles, 1},
    {"momentum", &Timeseries::momentum, 3},
    {"total_energy", &Timeseries::total_energy, 1},
    {"energy_dissipated", &Timeseries::energy_dissipated, 1},
    {"kinetic_temperature", &Timeseries::kinetic_temperature, 1},
    {"min_packing_fraction", &Timeseries::min_packing_fraction, 1},
    {"max_packing_fraction", &Timeseries::max_packing_fraction, 1},
    {"min_temperature", &Timeseries::min_temperature, 1},
}};

void write_timeseries(h5::Group& group, const Timeseries& s) {
  for (const auto& column : timeseries_columns) {
    if (column.width == 1)
      group.write(column.name, s.*column.values);
    else
      group.write(column.name, s.*column.values, s.size(), column.width);
  }
}

Timeseries read_timeseries(const h5::Group& group) {
  Timeseries s;
  for (const auto& column : timeseries_columns) s.*column.values = group.read_doubles(column.name);
  return s;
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

void write_snapshots(h5::Group& fields_group, const std::vector<Snapshot>& snapshots) {
  for (const auto& snapshot : snapshots) {
    auto group = fields_group.create_group(fmt::format("{:04d}", snapshot.index));
    write_fields(group, snapshot.fields);
    group.attribute("time", snapshot.time);
    group.attribute("tau", snapshot.tau);
  }
}

std::vector<Snapshot> read_snapshots(const h5::Group& fields_group, int dimension,
                                     std::array<int, 3> cells) {
  std::vector<Snapshot> snapshots;
  for (const auto& name : fields_group.children()) {
    const auto group = fields_group.open_group(name);
    Snapshot snapshot;
    snapshot.index = std::stoi(name);
    snapshot.time = group.read_double_attribute("time");
    snapshot.tau = group.read_double_attribute("tau");
    snapshot.fields = read_fields_group(group, dimension, cells, "checkpoint /fields/" + name);
    snapshots.push_back(std::move(snapshot));
  }
  return snapshots;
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
  // XDMF lists dimensions slowest first (z, y, x); the topology counts nodes.
  const std::size_t n = cell_count(cells);
  std::string cell_dims, node_dims, origin, spacing;
  if (dimension == 2) {
    cell_dims = fmt::format("{} {}", cells[1], cells[0]);
    node_dims = fmt::format("{} {}", cells[1] + 1, cells[0] + 1);
    origin = "0 0";
    spacing = fmt::format("{:.17g} {:.17g}", cell_size[1], cell_size[0]);
  } else {
    cell_dims = fmt::format("{} {} {}", cells[2], cells[1], cells[0]);
    node_dims = fmt::format("{} {} {}", cells[2] + 1, cells[1] + 1, cells[0] + 1);
    origin = "0 0 0";
    spacing = fmt::format("{:.17g} {:.17g} {:.17g}", cell_size[2], cell_size[1], cell_size[0]);
  }
  const char* topology = dimension == 2 ? "2DCoRectMesh" : "3DCoRectMesh";
  const char* geometry = dimension == 2 ? "ORIGIN_DXDY" : "ORIGIN_DXDYDZ";
  std::string text =
      "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      "<Xdmf Version=\"2.0\">\n <Domain>\n"
      "  <Grid Name=\"hydro\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& s : snapshots) {
    const std::string path = fmt::format("{}:/fields/{:04d}", h5_name, s.index);
    text += fmt::format("   <Grid Name=\"{:04d}\" GridType=\"Uniform\">\n", s.index);
    text += fmt::format("    <Time Value=\"{:.17g}\"/>\n", time_is_tau ? s.tau : s.time);
    text += fmt::format("    <Topology TopologyType=\"{}\" Dimensions=\"{}\"/>\n", topology,
                        node_dims);
    text += fmt::format(
        "    <Geometry GeometryType=\"{}\">\n"
        "     <DataItem Dimensions=\"{}\" NumberType=\"Float\" Precision=\"8\" "
        "Format=\"XML\">{}</DataItem>\n"
        "     <DataItem Dimensions=\"{}\" NumberType=\"Float\" Precision=\"8\" "
        "Format=\"XML\">{}</DataItem>\n    </Geometry>\n",
        geometry, dimension, origin, dimension, spacing);
    for (const char* name : {"packing_fraction", "granular_temperature"})
      text += fmt::format(
          "    <Attribute Name=\"{0}\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
          "     <DataItem Dimensions=\"{1}\" NumberType=\"Float\" Precision=\"8\" "
          "Format=\"HDF\">{2}/{0}</DataItem>\n    </Attribute>\n",
          name, cell_dims, path);
    // Velocity components as scalars: hyperslabs (start, stride, count) of the [N x D] set.
    const char* component_names[] = {"velocity_x", "velocity_y", "velocity_z"};
    for (int a = 0; a < dimension; ++a)
      text += fmt::format(
          "    <Attribute Name=\"{0}\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
          "     <DataItem ItemType=\"HyperSlab\" Dimensions=\"{1}\" Type=\"HyperSlab\">\n"
          "      <DataItem Dimensions=\"3 2\" Format=\"XML\">0 {2} 1 1 {3} 1</DataItem>\n"
          "      <DataItem Dimensions=\"{3} {4}\" NumberType=\"Float\" Precision=\"8\" "
          "Format=\"HDF\">{5}/velocity</DataItem>\n     </DataItem>\n    </Attribute>\n",
          component_names[a], cell_dims, a, n, dimension, path);
    text += "   </Grid>\n";
  }
  text += "  </Grid>\n </Domain>\n</Xdmf>\n";
  return text;
}

}  // namespace freecool::hydro
