// The hydro.h5 groups shared by the results and the checkpoint (interface.md): the /timeseries
// fields (one core/time_series.hpp definition writes, reads and broadcasts them), /fields/NNNN
// in natural (x-fastest) order, the fields file of hydro.initial_file, and the XDMF sidecar
// (core/xdmf.hpp). Serial HDF5 (rank 0).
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
  Fields fields;
};

// The datasets of /timeseries in file order: names, [rows] or [rows x 3] (momentum), and the
// descriptions of the derived quantities.
const output::TimeSeries<Timeseries>& timeseries_fields();

void write_fields(h5::Group& group, const Fields& fields);
// Reads packing_fraction [N], velocity [N x D] (or N*D flat), granular_temperature [N];
// `where` names the file/group in error messages. Throws InputError on a shape mismatch or
// a value that is no admissible state (nu outside (0, 0.999), T <= 0, non-finite).
Fields read_fields_group(const h5::Group& group, int dimension, std::array<int, 3> cells,
                         const std::string& where);


// XDMF file describing the snapshots in `h5_name` (relative path) on a CoRectMesh of
// cells x cell_size; cell-centred attributes; time = tau (or t for an elastic run).
std::string xdmf_text(const std::string& h5_name, const std::vector<Snapshot>& snapshots,
                      int dimension, std::array<int, 3> cells, std::array<double, 3> cell_size,
                      bool time_is_tau);

}  // namespace freecool::hydro
