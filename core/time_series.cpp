// The column-level HDF5 and MPI operations of a time series (time_series.hpp).
#include "core/time_series.hpp"

#include <algorithm>

namespace freecool::output::detail {
namespace {

template <class T>
void broadcast_vector(std::vector<T>& values, MPI_Datatype type, MPI_Comm comm, int root) {
  std::uint64_t size = values.size();
  MPI_Bcast(&size, 1, MPI_UINT64_T, root, comm);
  values.resize(std::size_t(size));
  // In pieces below INT_MAX elements (MPI counts are int).
  constexpr std::uint64_t piece = std::uint64_t(1) << 30;
  for (std::uint64_t start = 0; start < size; start += piece)
    MPI_Bcast(values.data() + start, int(std::min(piece, size - start)), type, root, comm);
}

}  // namespace

void write(h5::Group& group, std::string_view name, std::span<const double> values,
           std::size_t width) {
  if (width == 1) {
    group.write(std::string(name), values);
  } else {
    group.write(std::string(name), values, values.size() / width, width);
  }
}

void write(h5::Group& group, std::string_view name, std::span<const std::int64_t> values,
           std::size_t width) {
  if (width != 1) throw h5::Error("HDF5: integer series fields have one value per row");
  group.write(std::string(name), values);
}

void read(const h5::Group& group, std::string_view name, std::vector<double>& values) {
  values = group.read_doubles(std::string(name));
}

void read(const h5::Group& group, std::string_view name, std::vector<std::int64_t>& values) {
  values = group.read_integers(std::string(name));
}

void broadcast(std::vector<double>& values, MPI_Comm comm, int root) {
  broadcast_vector(values, MPI_DOUBLE, comm, root);
}

void broadcast(std::vector<std::int64_t>& values, MPI_Comm comm, int root) {
  broadcast_vector(values, MPI_INT64_T, comm, root);
}

}  // namespace freecool::output::detail
