// The hydro.h5 groups shared by the results and the checkpoint (interface.md): the /timeseries
// fields (one core/time_series.hpp definition writes, reads and broadcasts them), /fields/NNNN
// in natural (x-fastest) order, the fields file of hydro.initial_file, and the XDMF sidecar
// (core/xdmf.hpp). Fields are written and read as blocks of the grid (core/h5.hpp): each rank
// its own cells, collectively in a file of PETSC_COMM_WORLD.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "core/h5.hpp"
#include "core/time_series.hpp"
#include "hydro/solver.hpp"

namespace freecool::hydro {

struct Snapshot {
  int index = 0;  // NNNN
  double time = 0.0, tau = 0.0;
  Fields fields;          // the cells of `block`, in natural order
  h5::GridBlock block{};  // where they lie in the grid (all of it when serial)
};

// The datasets of /timeseries in file order: names, [rows] or [rows x 3] (momentum), and the
// descriptions of the derived quantities.
const output::TimeSeries<Timeseries>& timeseries_fields();

// packing_fraction [N], velocity [N x D], granular_temperature [N] of a grid of N cells, of
// which `fields` hold the cells of `block` (collective in a collective file).
void write_fields(h5::Group& group, const Fields& fields, const h5::GridBlock& block);
// Reads the cells of `block` of packing_fraction [N], velocity [N x D] (or N*D flat),
// granular_temperature [N]; `where` names the file/group in error messages. Throws
// InputError on a shape mismatch or a value that is no admissible state (nu outside
// (0, 0.999), T <= 0, non-finite), naming the cell's index in the grid.
Fields read_fields_group(const h5::Group& group, int dimension, const h5::GridBlock& block,
                         const std::string& where);
// Collective over `comm`: every rank reads its block of the fields file `file` (the
// hydro.initial_file); an InputError of any rank is thrown on every rank, with the message
// of the lowest rank that found one.
Fields read_fields_block(const std::filesystem::path& file, int dimension,
                         const h5::GridBlock& block, MPI_Comm comm);


// XDMF file describing the snapshots in `h5_name` (relative path) on a CoRectMesh of
// cells x cell_size; cell-centred attributes; time = tau (or t for an elastic run).
std::string xdmf_text(const std::string& h5_name, const std::vector<Snapshot>& snapshots,
                      int dimension, std::array<int, 3> cells, std::array<double, 3> cell_size,
                      bool time_is_tau);

}  // namespace freecool::hydro
