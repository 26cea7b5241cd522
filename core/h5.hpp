// A small RAII layer over the HDF5 C API (parallel build): files, groups, fixed and
// extendible datasets, attributes, and blocks of grid data. Every file carries the case text
// and the provenance attributes (core/provenance.hpp, docs/interface.md), and is written
// under a temporary name and renamed only by commit(), so a crash or a kill never leaves a
// file under the final name that looks complete.
//
// A file is written by one process (the default, MPI_COMM_SELF) or collectively by every
// rank of a communicator through MPI-IO: then every rank makes the same calls in the same
// order with the same arguments; a dataset or series written whole takes its values from
// rank 0, and write_block() writes each rank's own block of a grid (H5FD_MPIO_COLLECTIVE).
#pragma once

#include <hdf5.h>
#include <mpi.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace freecool::h5 {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Who writes a file: one process (size 1), or every rank of `comm` together (collective).
struct Access {
  Access() = default;
  explicit Access(MPI_Comm comm);  // one process if MPI is not initialised
  MPI_Comm comm = MPI_COMM_SELF;
  int rank = 0, size = 1;
  bool collective() const { return size > 1; }
  bool root() const { return rank == 0; }
};

// A box of cells of a grid whose values are stored in natural order (x fastest: cell index
// (z ny + y) nx + x): cells begin[a] .. begin[a] + size[a] - 1 along a of grid[a] cells.
struct GridBlock {
  std::array<std::size_t, 3> grid{1, 1, 1}, begin{0, 0, 0}, size{1, 1, 1};
  static GridBlock whole(std::array<int, 3> cells);
  std::size_t cells() const { return size[0] * size[1] * size[2]; }
  std::size_t grid_cells() const { return grid[0] * grid[1] * grid[2]; }
};

// How the `width` values of each cell lie in a grid dataset: rows [cells, width] ([cells]
// for one value), or flat [cells * width] (the cell's values consecutive).
enum class CellValues { rows, flat };

// Owns one hid_t and closes it with the right H5*close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id);
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();
  hid_t id() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void close();

 private:
  hid_t id_ = -1;
};

// A dataset of rows that grows along its first dimension (a time series, or rows of
// `columns` values). Chunked; append() writes through at once.
class ExtendibleDataset {
 public:
  ExtendibleDataset() = default;
  ExtendibleDataset(Handle dataset, hid_t type, std::size_t columns, std::size_t rows = 0,
                    Access access = {});
  void append(double value);
  void append(std::int64_t value);
  void append_row(std::span<const double> row);
  // Whole rows: values.size() must be a multiple of the columns.
  void append_rows(std::span<const double> values);
  void append_rows(std::span<const std::int64_t> values);
  // Cuts the dataset back to its first `rows` rows (rows <= rows()).
  void truncate(std::size_t rows);
  std::size_t rows() const { return rows_; }

 private:
  void append_raw(const void* data, std::size_t count);
  Handle dataset_;
  hid_t type_ = -1;
  std::size_t columns_ = 1;
  std::size_t rows_ = 0;
  Access access_;
};

class Group {
 public:
  Group() = default;
  explicit Group(Handle handle, Access access = {})
      : handle_(std::move(handle)), access_(access) {}
  hid_t id() const { return handle_.id(); }
  const Access& access() const { return access_; }

  Group create_group(const std::string& name);  // creates intermediate groups too
  Group open_group(const std::string& name) const;
  bool exists(const std::string& path) const;

  // Fixed-size datasets. Shape {rows, columns} for 2D data stored row-major.
  void write(const std::string& name, std::span<const double> values);
  void write(const std::string& name, std::span<const std::int64_t> values);
  void write(const std::string& name, std::span<const double> values, std::size_t rows,
             std::size_t columns);
  void write(const std::string& name, std::span<const std::int32_t> values, std::size_t rows,
             std::size_t columns);
  void write(const std::string& name, const std::vector<std::string>& values);  // not collective
  // A grid dataset of block.grid_cells() cells with `width` values each, of which this rank
  // writes `values` (block.cells() * width values, the block's cells in natural order).
  // Collective in a collective file: the blocks of the ranks together cover the grid.
  void write_block(const std::string& name, std::span<const double> values,
                   const GridBlock& block, std::size_t width = 1,
                   CellValues layout = CellValues::rows);
  // The values of `block` of grid dataset `name` (either layout). Throws Error unless the
  // dataset holds block.grid_cells() * width values.
  std::vector<double> read_block(const std::string& name, const GridBlock& block,
                                 std::size_t width = 1) const;
  ExtendibleDataset create_series(const std::string& name, std::size_t columns = 1,
                                  bool integer = false);
  // An extendible dataset made by create_series, to append to (its rows as stored).
  ExtendibleDataset open_series(const std::string& name, std::size_t columns = 1,
                                bool integer = false);
  // Removes a link (a dataset or a whole group) of this group.
  void remove(const std::string& name);

  // Attributes on this group.
  void attribute(const std::string& name, double value);
  void attribute(const std::string& name, std::int64_t value);
  void attribute(const std::string& name, int value) { attribute(name, std::int64_t{value}); }
  void attribute(const std::string& name, const std::string& value);
  void attribute(const std::string& name, const char* value) { attribute(name, std::string(value)); }
  void attribute(const std::string& name, std::span<const double> values);

  // Reading.
  std::vector<double> read_doubles(const std::string& name) const;
  std::vector<std::int64_t> read_integers(const std::string& name) const;
  std::vector<std::string> read_strings(const std::string& name) const;
  std::vector<hsize_t> shape(const std::string& name) const;
  double read_double_attribute(const std::string& name) const;
  std::int64_t read_integer_attribute(const std::string& name) const;
  std::string read_string_attribute(const std::string& name) const;
  std::vector<double> read_doubles_attribute(const std::string& name) const;
  bool has_attribute(const std::string& name) const;
  std::vector<std::string> children() const;  // names of links in this group

 protected:
  Handle handle_;
  Access access_;
};

// A result file being written. Lives at `<path>.partial` until commit() closes it and
// renames it to `path`. Destroyed without commit (an exception, a failed run): the partial
// file is removed, unless it was made with Partial::keep (a run whose checkpoints refer to
// it: a resume reopens it). Killed: only the .partial name can remain, never the final one.
class File : public Group {
 public:
  enum class Partial { remove, keep };
  // Writes the case (TOML text) and the provenance attributes (core/provenance.hpp). The
  // partial file is created exclusively (O_EXCL): a stale regular one is removed first, a
  // symbolic link (or anything but a regular file) under that name is refused (Error).
  // With a communicator of more than one rank, collective (see the top of this file).
  static File create(const std::filesystem::path& path, const std::string& case_text,
                     Partial partial = Partial::remove, MPI_Comm comm = MPI_COMM_SELF);
  // Opens `<path>.partial` to continue writing it; if there is none but `path` exists (a
  // committed result that a resumed run extends), continues a copy of `path` under the
  // partial name, leaving `path` in place until commit(). The case and provenance
  // attributes become those of the run that continues it (created stays). Throws Error if
  // neither file exists, or if the partial name is a link (never opened through).
  static File reopen(const std::filesystem::path& path, const std::string& case_text,
                     Partial partial = Partial::keep, MPI_Comm comm = MPI_COMM_SELF);
  File(File&& other) noexcept;
  File& operator=(File&& other) = delete;
  ~File();
  void flush();
  void commit();
  const std::filesystem::path& path() const { return final_path_; }

 private:
  File(const std::filesystem::path& path, Partial partial, MPI_Comm comm);
  std::filesystem::path final_path_, partial_path_;
  bool committed_ = false;
  bool owns_partial_ = false;  // the partial file is this object's (created or opened by it)
  Partial partial_ = Partial::remove;
};

// A finished result file opened for reading (collectively with a communicator of more than
// one rank: every rank opens it and reads its own blocks).
class InputFile : public Group {
 public:
  explicit InputFile(const std::filesystem::path& path, MPI_Comm comm = MPI_COMM_SELF);
};

// Runs `work` on rank 0 of `access` only; an exception it throws becomes an Error with its
// message on every rank (so that no rank waits in a collective call the others never make).
void on_root(const Access& access, const std::function<void()>& work);

// Writes bytes to `path` atomically (temporary file `<path>.partial` created exclusively as
// File::create does, fsync, rename): checkpoints, XDMF. A failed write (a full disk) removes
// the temporary and throws Error naming it and the OS error; `path` stays as it was.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace freecool::h5
