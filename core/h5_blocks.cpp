// Blocks of grid data (h5.hpp): a rank's box of cells of a natural-order dataset is, for each
// z plane, one regular hyperslab (a run of size[0] cells every grid[0] cells, size[1] times);
// the planes are joined with H5S_SELECT_OR. The selection's elements come in natural order,
// as the block's own values do.
#include <fmt/format.h>

#include "core/h5.hpp"
#include "core/h5_internal.hpp"

namespace freecool::h5 {

GridBlock GridBlock::whole(std::array<int, 3> cells) {
  GridBlock block;
  for (int a = 0; a < 3; ++a) block.grid[a] = block.size[a] = std::size_t(cells[a]);
  return block;
}

namespace {

// Selects `block` in `space`: rank 1 ([cells * width], or [cells] for width 1) or rank 2
// ([cells, width]).
void select_block(hid_t space, int rank, const GridBlock& block, std::size_t width) {
  const hsize_t nx = block.grid[0], ny = block.grid[1];
  for (std::size_t z = block.begin[2]; z < block.begin[2] + block.size[2]; ++z) {
    const hsize_t first = (z * ny + block.begin[1]) * nx + block.begin[0];
    const H5S_seloper_t how = z == block.begin[2] ? H5S_SELECT_SET : H5S_SELECT_OR;
    if (rank == 1) {
      const hsize_t start = first * width, stride = nx * width, count = block.size[1],
                    run = block.size[0] * width;
      check(H5Sselect_hyperslab(space, how, &start, &stride, &count, &run), "H5Sselect_hyperslab");
    } else {
      const hsize_t start[2] = {first, 0}, stride[2] = {nx, 1}, count[2] = {block.size[1], 1},
                    run[2] = {block.size[0], width};
      check(H5Sselect_hyperslab(space, how, start, stride, count, run), "H5Sselect_hyperslab");
    }
  }
}

void require_inside(const GridBlock& block, const std::string& name) {
  for (int a = 0; a < 3; ++a)
    if (block.size[a] == 0 || block.begin[a] + block.size[a] > block.grid[a])
      throw Error(fmt::format("HDF5: block of {} outside its grid", name));
}

}  // namespace

void Group::write_block(const std::string& name, std::span<const double> values,
                        const GridBlock& block, std::size_t width, CellValues layout) {
  require_inside(block, name);
  if (values.size() != block.cells() * width)
    throw Error(fmt::format("HDF5: write_block {}: {} values for {} cells of {}", name,
                            values.size(), block.cells(), width));
  const hsize_t cells = block.grid_cells();
  const int rank = width == 1 || layout == CellValues::flat ? 1 : 2;
  const hsize_t dims[2] = {rank == 1 ? cells * width : cells, width};
  Handle file_space(check(H5Screate_simple(rank, dims, nullptr), "H5Screate_simple"));
  Handle dataset(check(H5Dcreate2(id(), name.c_str(), H5T_NATIVE_DOUBLE, file_space.id(),
                                  H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       "H5Dcreate " + name));
  select_block(file_space.id(), rank, block, width);
  const hsize_t count = values.size();
  Handle memory_space(check(H5Screate_simple(1, &count, nullptr), "H5Screate_simple"));
  check(H5Dwrite(dataset.id(), H5T_NATIVE_DOUBLE, memory_space.id(), file_space.id(),
                 transfer(access_).id(), values.data()),
        "H5Dwrite " + name);
  label_dataset(dataset.id());
}

std::vector<double> Group::read_block(const std::string& name, const GridBlock& block,
                                      std::size_t width) const {
  require_inside(block, name);
  Handle dataset(check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), "H5Dopen " + name));
  Handle file_space(check(H5Dget_space(dataset.id()), "H5Dget_space"));
  const int rank = check(H5Sget_simple_extent_ndims(file_space.id()), "H5Sget_simple_extent_ndims");
  hsize_t dims[2] = {0, 1};
  if (rank == 1 || rank == 2)
    check(H5Sget_simple_extent_dims(file_space.id(), dims, nullptr), "H5Sget_simple_extent_dims");
  const hsize_t cells = block.grid_cells();
  const bool fits = (rank == 1 && dims[0] == cells * width) ||
                    (rank == 2 && dims[0] == cells && dims[1] == width);
  if (!fits)
    throw Error(fmt::format("HDF5: {} is no grid dataset of {} cells x {} values", name, cells,
                            width));
  select_block(file_space.id(), rank, block, width);
  std::vector<double> values(block.cells() * width);
  const hsize_t count = values.size();
  Handle memory_space(check(H5Screate_simple(1, &count, nullptr), "H5Screate_simple"));
  check(H5Dread(dataset.id(), H5T_NATIVE_DOUBLE, memory_space.id(), file_space.id(),
                transfer(access_).id(), values.data()),
        "H5Dread " + name);
  return values;
}

}  // namespace freecool::h5
