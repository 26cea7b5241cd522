// The collective mode of core/h5.hpp: every rank writes its own block of natural-order grid
// datasets (both layouts) and the rows of a series are rank 0's; read back serially every
// value sits at its natural index, and a collective read with another decomposition (as a
// checkpoint of P ranks resumed on Q) returns each block's values; the one-dimensional time
// series get their dimension scale. Registered once as is (one rank: the serial path) and once under
// mpiexec -n 2 (tests/core/CMakeLists.txt).
#include <gtest/gtest.h>
#include <hdf5_hl.h>
#include <mpi.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/h5.hpp"

namespace freecool::h5 {
namespace {

namespace fs = std::filesystem;

struct World {
  int rank = 0, size = 1;
};

World world() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) {
    MPI_Init(nullptr, nullptr);
    std::atexit([] { MPI_Finalize(); });
  }
  World w;
  MPI_Comm_rank(MPI_COMM_WORLD, &w.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &w.size);
  return w;
}

// Rank 0's scratch path, the same on every rank.
fs::path shared_scratch(const std::string& name) {
  std::string path;
  if (world().rank == 0) {
    const auto dir = fs::temp_directory_path() / ("freecool_h5_collective_" + std::to_string(getpid()));
    fs::create_directories(dir);
    path = (dir / name).string();
  }
  int size = int(path.size());
  MPI_Bcast(&size, 1, MPI_INT, 0, MPI_COMM_WORLD);
  path.resize(std::size_t(size));
  MPI_Bcast(path.data(), size, MPI_CHAR, 0, MPI_COMM_WORLD);
  return path;
}

const std::array<int, 3> grid = {6, 4, 3};

// This rank's part of the grid split along `axis` into contiguous slabs.
GridBlock slab(int axis) {
  const World w = world();
  GridBlock block = GridBlock::whole(grid);
  const std::size_t n = block.grid[axis], base = n / std::size_t(w.size),
                    extra = n % std::size_t(w.size), r = std::size_t(w.rank);
  block.begin[axis] = r * base + std::min(r, extra);
  block.size[axis] = base + (r < extra ? 1 : 0);
  return block;
}

// The value v of natural cell `index`: distinct everywhere.
double value(std::size_t index, std::size_t v) { return 1000.0 * double(index) + double(v); }

std::size_t natural_index(const GridBlock& b, std::size_t i, std::size_t j, std::size_t k) {
  return (k * b.grid[1] + j) * b.grid[0] + i;
}

// The block's values in natural order, `width` per cell.
std::vector<double> block_values(const GridBlock& b, std::size_t width) {
  std::vector<double> values;
  for (std::size_t k = b.begin[2]; k < b.begin[2] + b.size[2]; ++k)
    for (std::size_t j = b.begin[1]; j < b.begin[1] + b.size[1]; ++j)
      for (std::size_t i = b.begin[0]; i < b.begin[0] + b.size[0]; ++i)
        for (std::size_t v = 0; v < width; ++v) values.push_back(value(natural_index(b, i, j, k), v));
  return values;
}

TEST(H5Collective, BlocksLandAtTheirNaturalIndexAndReadBackInAnotherSplit) {
  const World w = world();
  ASSERT_LE(w.size, 3);  // every rank gets a slab along z
  const auto path = shared_scratch("blocks.h5");
  {
    auto file = File::create(path, "case", File::Partial::remove, MPI_COMM_WORLD);
    EXPECT_EQ(file.access().collective(), w.size > 1);
    const GridBlock mine = slab(2);
    auto fields = file.create_group("fields/0000");
    fields.write_block("velocity", block_values(mine, 2), mine, 2);
    fields.write_block("packing_fraction", block_values(mine, 1), mine);
    file.write_block("state", block_values(mine, 5), mine, 5, CellValues::flat);
    auto series = file.create_group("timeseries");
    auto time = series.create_series("time");
    auto momentum = series.create_series("momentum", 3);
    auto temperature = series.create_series("granular_temperature");
    for (int row = 0; row < 3; ++row) {
      time.append(0.5 * row);
      temperature.append(1.0 / (1.0 + row));
      momentum.append_row(std::vector<double>{1.0 * row, 2.0 * row, 3.0 * row});
    }
    file.write("whole", std::vector<double>{1.0, 2.0, 3.0});
    file.attribute("answer", 42.0);
    file.commit();
  }
  if (w.rank == 0) {
    InputFile file(path);
    const GridBlock all = GridBlock::whole(grid);
    EXPECT_EQ(file.shape("fields/0000/velocity"), (std::vector<hsize_t>{72, 2}));
    EXPECT_EQ(file.shape("state"), (std::vector<hsize_t>{72 * 5}));
    EXPECT_EQ(file.read_doubles("fields/0000/velocity"), block_values(all, 2));
    EXPECT_EQ(file.read_doubles("fields/0000/packing_fraction"), block_values(all, 1));
    EXPECT_EQ(file.read_doubles("state"), block_values(all, 5));
    EXPECT_EQ(file.read_doubles("timeseries/time"), (std::vector<double>{0.0, 0.5, 1.0}));
    EXPECT_EQ(file.read_doubles("timeseries/momentum"),
              (std::vector<double>{0, 0, 0, 1, 2, 3, 2, 4, 6}));
    EXPECT_EQ(file.read_doubles("whole"), (std::vector<double>{1.0, 2.0, 3.0}));
    EXPECT_EQ(file.read_double_attribute("answer"), 42.0);
    EXPECT_TRUE(file.has_attribute("git_commit"));
    // The time series' dimension scale (core/h5_scales.cpp), on the one-dimensional series.
    const hid_t t = H5Dopen2(file.id(), "timeseries/time", H5P_DEFAULT);
    const hid_t T = H5Dopen2(file.id(), "timeseries/granular_temperature", H5P_DEFAULT);
    const hid_t m = H5Dopen2(file.id(), "timeseries/momentum", H5P_DEFAULT);
    EXPECT_GT(H5DSis_scale(t), 0);
    EXPECT_GT(H5DSis_attached(T, t, 0), 0);
    EXPECT_EQ(H5DSis_attached(m, t, 0), 0);
    H5Dclose(m);
    H5Dclose(T);
    H5Dclose(t);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  // Read in another decomposition (slabs along x), collectively.
  const InputFile file(path, MPI_COMM_WORLD);
  const GridBlock other = slab(0);
  EXPECT_EQ(file.read_block("fields/0000/velocity", other, 2), block_values(other, 2));
  EXPECT_EQ(file.read_block("state", other, 5), block_values(other, 5));
  EXPECT_THROW(file.read_block("state", other, 4), Error);  // the wrong number of values
}

TEST(H5Collective, ASerialBlockIsAHyperslabOfTheWholeGrid) {
  if (world().rank != 0) GTEST_SKIP() << "serial";
  const auto path = shared_scratch("serial_block.h5");
  const GridBlock all = GridBlock::whole(grid);
  {
    auto file = File::create(path, "case");
    file.write_block("velocity", block_values(all, 3), all, 3);
    file.commit();
  }
  InputFile file(path);
  GridBlock inner = all;
  inner.begin = {1, 2, 1};
  inner.size = {4, 1, 2};
  EXPECT_EQ(file.read_block("velocity", inner, 3), block_values(inner, 3));
  inner.size = {6, 1, 3};  // past the grid along x
  EXPECT_THROW(file.read_block("velocity", inner, 3), Error);
}

}  // namespace
}  // namespace freecool::h5
