// RAII layer over the HDF5 1.10 C API: see h5.hpp. Every call's status is checked through
// check(), which turns a failure into h5::Error with the object's name. Grid blocks are in
// h5_blocks.cpp.
#include "core/h5.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>
#include <utility>

#include "core/h5_internal.hpp"
#include "core/provenance.hpp"
#include "core/units.hpp"

namespace freecool::h5 {

Handle transfer(const Access& access) {
  Handle properties(check(H5Pcreate(H5P_DATASET_XFER), "H5Pcreate"));
  if (access.collective())
    check(H5Pset_dxpl_mpio(properties.id(), H5FD_MPIO_COLLECTIVE), "H5Pset_dxpl_mpio");
  return properties;
}

void write_from_root(hid_t dataset, hid_t type, const void* data, const Access& access,
                     const std::string& name) {
  if (!access.collective()) {
    check(H5Dwrite(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dwrite " + name);
    return;
  }
  Handle file_space(check(H5Dget_space(dataset), "H5Dget_space"));
  Handle memory_space(check(H5Scopy(file_space.id()), "H5Scopy"));
  if (!access.root()) {
    check(H5Sselect_none(file_space.id()), "H5Sselect_none");
    check(H5Sselect_none(memory_space.id()), "H5Sselect_none");
  }
  check(H5Dwrite(dataset, type, memory_space.id(), file_space.id(), transfer(access).id(), data),
        "H5Dwrite " + name);
}

void label_dataset(hid_t dataset) {
  const auto units = units::of(object_path(dataset));
  if (!units.empty()) write_string_attribute(dataset, "units", units);
}

std::string object_path(hid_t object) {
  const ssize_t size = H5Iget_name(object, nullptr, 0);
  if (size <= 0) return {};
  std::string path(std::size_t(size) + 1, '\0');
  H5Iget_name(object, path.data(), path.size());
  path.resize(std::size_t(size));
  return path;
}

namespace {

// HDF5 prints its own error stack by default; freecool reports errors itself.
struct SilenceErrorStack {
  SilenceErrorStack() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const SilenceErrorStack silence_error_stack;

Handle string_type() {
  Handle type(check(H5Tcopy(H5T_C_S1), "H5Tcopy"));
  check(H5Tset_size(type.id(), H5T_VARIABLE), "H5Tset_size");
  check(H5Tset_cset(type.id(), H5T_CSET_UTF8), "H5Tset_cset");
  return type;
}

}  // namespace

void write_attribute_raw(hid_t object, const std::string& name, hid_t type, hid_t space,
                         const void* data) {
  if (H5Aexists(object, name.c_str()) > 0) check(H5Adelete(object, name.c_str()), "H5Adelete " + name);
  Handle attribute(check(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                         "H5Acreate " + name));
  check(H5Awrite(attribute.id(), type, data), "H5Awrite " + name);
}

void write_string_attribute(hid_t object, const std::string& name, const std::string& value) {
  Handle type = string_type();
  Handle space(check(H5Screate(H5S_SCALAR), "H5Screate"));
  const char* pointer = value.c_str();
  write_attribute_raw(object, name, type.id(), space.id(), &pointer);
}

namespace {

std::string os_error() { return std::strerror(errno); }

// A temporary name is only ever created anew (O_EXCL), never written through a link someone
// planted there: a regular file under it is what a killed run left (removed; the run lock of
// the folder keeps other runs out), anything else is refused.
void refuse_unless_regular(const std::filesystem::path& partial, const struct stat& status) {
  if (!S_ISREG(status.st_mode))
    throw Error(fmt::format("{} is {}; freecool writes no result through it: remove it",
                            partial.string(),
                            S_ISLNK(status.st_mode) ? "a symbolic link" : "no regular file"));
}

void remove_stale_partial(const std::filesystem::path& partial) {
  struct stat status {};
  if (::lstat(partial.c_str(), &status) != 0) return;
  refuse_unless_regular(partial, status);
  if (::unlink(partial.c_str()) != 0)
    throw Error(fmt::format("cannot remove the stale {}: {}", partial.string(), os_error()));
}

int create_exclusively(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(fmt::format("cannot create {}: {}", path.string(), os_error()));
  return fd;
}

void write_all(int fd, const std::filesystem::path& path, std::string_view bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const auto n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string error = n < 0 ? os_error() : "nothing written";
      ::close(fd);
      throw Error(fmt::format("write to {} failed: {}", path.string(), error));
    }
    written += std::size_t(n);
  }
}

// A copy of `from` created exclusively under `to`.
void copy_exclusively(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::ifstream in(from, std::ios::binary);
  if (!in) throw Error(fmt::format("cannot read {}: {}", from.string(), os_error()));
  const int fd = create_exclusively(to);
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), std::streamsize(buffer.size()));
    write_all(fd, to, std::string_view(buffer.data(), std::size_t(in.gcount())));
  }
  const bool failed = in.bad();
  ::close(fd);
  if (failed) throw Error(fmt::format("cannot read {}", from.string()));
}

// The file HDF5 opened is the regular file under `path`, not one a link led to.
void require_opened_regular_file(hid_t file, const std::filesystem::path& path) {
  void* handle = nullptr;
  struct stat opened {}, named {};
  const bool same =
      H5Fget_vfd_handle(file, H5P_DEFAULT, &handle) >= 0 && handle &&
      ::fstat(*static_cast<int*>(handle), &opened) == 0 && ::lstat(path.c_str(), &named) == 0 &&
      S_ISREG(named.st_mode) && opened.st_dev == named.st_dev && opened.st_ino == named.st_ino;
  if (!same)
    throw Error(fmt::format("{} is no regular file of its own (a link?); freecool writes no "
                            "result through it: remove it",
                            path.string()));
}

Handle simple_space(std::initializer_list<hsize_t> dims) {
  std::vector<hsize_t> d(dims);
  return Handle(check(H5Screate_simple(int(d.size()), d.data(), nullptr), "H5Screate_simple"));
}

std::string broadcast(const Access& access, std::string text) {
  if (!access.collective()) return text;
  std::uint64_t size = text.size();
  MPI_Bcast(&size, 1, MPI_UINT64_T, 0, access.comm);
  text.resize(std::size_t(size));
  MPI_Bcast(text.data(), int(size), MPI_CHAR, 0, access.comm);
  return text;
}

// The file access properties: MPI-IO over the communicator of a collective file.
Handle file_access(const Access& access) {
  if (!access.collective()) return Handle(H5P_DEFAULT);
  Handle properties(check(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate"));
  check(H5Pset_fapl_mpio(properties.id(), access.comm, MPI_INFO_NULL), "H5Pset_fapl_mpio");
  check(H5Pset_coll_metadata_write(properties.id(), true), "H5Pset_coll_metadata_write");
  // As a serial file: closed when its last open object is (MPI-IO's default refuses).
  check(H5Pset_fclose_degree(properties.id(), H5F_CLOSE_WEAK), "H5Pset_fclose_degree");
  return properties;
}

// The root attributes of where the file came from (core/provenance.hpp), rank 0's values.
void write_provenance(Group& file, bool with_created) {
  for (const auto& [name, value] : provenance::attributes(provenance::of_this_process())) {
    if (name == "created" && !with_created) continue;
    file.attribute(std::string(name), broadcast(file.access(), value));
  }
}

}  // namespace

Access::Access(MPI_Comm communicator) : comm(communicator) {
  // A program that has not initialised MPI (a unit test without PETSc) is one process.
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (communicator == MPI_COMM_SELF || !initialized) {
    comm = MPI_COMM_SELF;
    return;
  }
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
}

void on_root(const Access& access, const std::function<void()>& work) {
  std::string message;
  int failed = 0;
  if (access.root()) {
    try {
      work();
    } catch (const std::exception& error) {
      failed = 1;
      message = error.what();
    }
  }
  if (access.collective()) MPI_Bcast(&failed, 1, MPI_INT, 0, access.comm);
  if (failed) throw Error(broadcast(access, message));
}

Handle::Handle(hid_t id) : id_(id) {}
Handle::Handle(Handle&& other) noexcept : id_(other.id_) { other.id_ = -1; }
Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    close();
    id_ = other.id_;
    other.id_ = -1;
  }
  return *this;
}
Handle::~Handle() { close(); }

void Handle::close() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE: H5Fclose(id_); break;
    case H5I_GROUP: H5Gclose(id_); break;
    case H5I_DATASET: H5Dclose(id_); break;
    case H5I_DATASPACE: H5Sclose(id_); break;
    case H5I_DATATYPE: H5Tclose(id_); break;
    case H5I_ATTR: H5Aclose(id_); break;
    case H5I_GENPROP_LST: H5Pclose(id_); break;
    default: break;
  }
  id_ = -1;
}

// ---------------------------------------------------------------- ExtendibleDataset
ExtendibleDataset::ExtendibleDataset(Handle dataset, hid_t type, std::size_t columns,
                                     std::size_t rows, Access access)
    : dataset_(std::move(dataset)), type_(type), columns_(columns), rows_(rows), access_(access) {}

void ExtendibleDataset::append(double value) { append_raw(&value, 1); }
void ExtendibleDataset::append(std::int64_t value) {
  if (type_ == H5T_NATIVE_DOUBLE) {
    double as_double = double(value);
    append_raw(&as_double, 1);
  } else {
    append_raw(&value, 1);
  }
}
void ExtendibleDataset::append_row(std::span<const double> row) {
  if (row.size() != columns_) throw Error("HDF5: append_row with the wrong number of columns");
  append_raw(row.data(), 1);
}

void ExtendibleDataset::append_rows(std::span<const double> values) {
  if (values.size() % columns_ != 0) throw Error("HDF5: append_rows with a partial row");
  if (type_ != H5T_NATIVE_DOUBLE) throw Error("HDF5: append_rows of reals to an integer series");
  if (!values.empty()) append_raw(values.data(), values.size() / columns_);
}

void ExtendibleDataset::append_rows(std::span<const std::int64_t> values) {
  if (values.size() % columns_ != 0) throw Error("HDF5: append_rows with a partial row");
  if (type_ != H5T_NATIVE_INT64) throw Error("HDF5: append_rows of integers to a real series");
  if (!values.empty()) append_raw(values.data(), values.size() / columns_);
}

void ExtendibleDataset::truncate(std::size_t rows) {
  if (rows > rows_) throw Error("HDF5: truncate beyond the rows of a series");
  const hsize_t dims[2] = {rows, columns_};
  check(H5Dset_extent(dataset_.id(), dims), "H5Dset_extent");
  rows_ = rows;
}

void ExtendibleDataset::append_raw(const void* data, std::size_t count) {
  const hsize_t new_rows = rows_ + count;
  const hsize_t dims[2] = {new_rows, columns_};
  check(H5Dset_extent(dataset_.id(), dims), "H5Dset_extent");
  Handle file_space(check(H5Dget_space(dataset_.id()), "H5Dget_space"));
  const hsize_t start[2] = {rows_, 0};
  const hsize_t block[2] = {count, columns_};
  const int rank = columns_ == 1 ? 1 : 2;
  check(H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, start, nullptr, block, nullptr),
        "H5Sselect_hyperslab");
  Handle memory_space(check(H5Screate_simple(rank, block, nullptr), "H5Screate_simple"));
  if (!access_.root()) {  // a collective file: the rows are rank 0's
    check(H5Sselect_none(file_space.id()), "H5Sselect_none");
    check(H5Sselect_none(memory_space.id()), "H5Sselect_none");
  }
  check(H5Dwrite(dataset_.id(), type_, memory_space.id(), file_space.id(),
                 transfer(access_).id(), data),
        "H5Dwrite (append)");
  rows_ = new_rows;
}

// ---------------------------------------------------------------- Group
Group Group::create_group(const std::string& name) {
  Handle links(check(H5Pcreate(H5P_LINK_CREATE), "H5Pcreate"));
  check(H5Pset_create_intermediate_group(links.id(), 1), "H5Pset_create_intermediate_group");
  return Group(Handle(check(H5Gcreate2(id(), name.c_str(), links.id(), H5P_DEFAULT, H5P_DEFAULT),
                            "H5Gcreate " + name)),
               access_);
}

Group Group::open_group(const std::string& name) const {
  return Group(Handle(check(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), "H5Gopen " + name)),
               access_);
}

bool Group::exists(const std::string& path) const {
  // Check each component, as H5Lexists requires its parents to exist.
  std::size_t start = 0;
  while (true) {
    const auto slash = path.find('/', start);
    const auto prefix = path.substr(0, slash);
    if (!prefix.empty() && H5Lexists(id(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) return true;
    start = slash + 1;
  }
}

void Group::write(const std::string& name, std::span<const double> values) {
  write(name, values, values.size(), 1);
}

void Group::write(const std::string& name, std::span<const double> values, std::size_t rows,
                  std::size_t columns) {
  if (rows * columns != values.size()) throw Error("HDF5: write " + name + ": shape mismatch");
  Handle space = columns == 1 ? simple_space({rows}) : simple_space({rows, columns});
  Handle dataset(check(H5Dcreate2(id(), name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT,
                                  H5P_DEFAULT, H5P_DEFAULT),
                       "H5Dcreate " + name));
  if (!values.empty()) write_from_root(dataset.id(), H5T_NATIVE_DOUBLE, values.data(), access_, name);
  label_dataset(dataset.id());
}

void Group::write(const std::string& name, std::span<const std::int32_t> values, std::size_t rows,
                  std::size_t columns) {
  if (rows * columns != values.size()) throw Error("HDF5: write " + name + ": shape mismatch");
  Handle space = columns == 1 ? simple_space({rows}) : simple_space({rows, columns});
  Handle dataset(check(H5Dcreate2(id(), name.c_str(), H5T_NATIVE_INT32, space.id(), H5P_DEFAULT,
                                  H5P_DEFAULT, H5P_DEFAULT),
                       "H5Dcreate " + name));
  if (!values.empty()) write_from_root(dataset.id(), H5T_NATIVE_INT32, values.data(), access_, name);
  label_dataset(dataset.id());
}

void Group::write(const std::string& name, std::span<const std::int64_t> values) {
  Handle space = simple_space({values.size()});
  Handle dataset(check(H5Dcreate2(id(), name.c_str(), H5T_NATIVE_INT64, space.id(), H5P_DEFAULT,
                                  H5P_DEFAULT, H5P_DEFAULT),
                       "H5Dcreate " + name));
  if (!values.empty()) write_from_root(dataset.id(), H5T_NATIVE_INT64, values.data(), access_, name);
  label_dataset(dataset.id());
}

void Group::write(const std::string& name, const std::vector<std::string>& values) {
  // Parallel HDF5 1.10 writes no variable-length data.
  if (access_.collective()) throw Error("HDF5: string dataset " + name + " in a collective file");
  Handle type = string_type();
  Handle space = simple_space({values.size()});
  std::vector<const char*> pointers;
  for (const auto& v : values) pointers.push_back(v.c_str());
  Handle dataset(check(
      H5Dcreate2(id(), name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      "H5Dcreate " + name));
  if (!values.empty())
    check(H5Dwrite(dataset.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()),
          "H5Dwrite " + name);
  label_dataset(dataset.id());
}

ExtendibleDataset Group::create_series(const std::string& name, std::size_t columns,
                                       bool integer) {
  const hid_t type = integer ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE;
  const int rank = columns == 1 ? 1 : 2;
  const hsize_t dims[2] = {0, columns};
  const hsize_t max_dims[2] = {H5S_UNLIMITED, columns};
  const hsize_t chunk[2] = {256, columns};
  Handle space(check(H5Screate_simple(rank, dims, max_dims), "H5Screate_simple"));
  Handle properties(check(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate"));
  check(H5Pset_chunk(properties.id(), rank, chunk), "H5Pset_chunk");
  Handle dataset(check(H5Dcreate2(id(), name.c_str(), type, space.id(), H5P_DEFAULT,
                                  properties.id(), H5P_DEFAULT),
                       "H5Dcreate " + name));
  label_dataset(dataset.id());
  return ExtendibleDataset(std::move(dataset), type, columns, 0, access_);
}

ExtendibleDataset Group::open_series(const std::string& name, std::size_t columns,
                                     bool integer) {
  Handle dataset(check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), "H5Dopen " + name));
  Handle space(check(H5Dget_space(dataset.id()), "H5Dget_space"));
  const int rank = check(H5Sget_simple_extent_ndims(space.id()), "H5Sget_simple_extent_ndims");
  hsize_t dims[2] = {0, 1}, max_dims[2] = {0, 1};
  if (rank < 1 || rank > 2) throw Error("HDF5: " + name + " is no series");
  check(H5Sget_simple_extent_dims(space.id(), dims, max_dims), "H5Sget_simple_extent_dims");
  if (max_dims[0] != H5S_UNLIMITED || (rank == 2 ? dims[1] : 1) != columns)
    throw Error(fmt::format("HDF5: {} is no extendible series of {} column(s)", name, columns));
  const hid_t type = integer ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE;
  return ExtendibleDataset(std::move(dataset), type, columns, std::size_t(dims[0]), access_);
}

void Group::remove(const std::string& name) {
  check(H5Ldelete(id(), name.c_str(), H5P_DEFAULT), "H5Ldelete " + name);
}

void Group::attribute(const std::string& name, double value) {
  Handle space(check(H5Screate(H5S_SCALAR), "H5Screate"));
  write_attribute_raw(id(), name, H5T_NATIVE_DOUBLE, space.id(), &value);
}

void Group::attribute(const std::string& name, std::int64_t value) {
  Handle space(check(H5Screate(H5S_SCALAR), "H5Screate"));
  write_attribute_raw(id(), name, H5T_NATIVE_INT64, space.id(), &value);
}

void Group::attribute(const std::string& name, const std::string& value) {
  write_string_attribute(id(), name, value);
}

void Group::attribute(const std::string& name, std::span<const double> values) {
  Handle space = simple_space({values.size()});
  write_attribute_raw(id(), name, H5T_NATIVE_DOUBLE, space.id(), values.data());
}

std::vector<hsize_t> Group::shape(const std::string& name) const {
  Handle dataset(check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), "H5Dopen " + name));
  Handle space(check(H5Dget_space(dataset.id()), "H5Dget_space"));
  const int rank = check(H5Sget_simple_extent_ndims(space.id()), "H5Sget_simple_extent_ndims");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr), "H5Sget_simple_extent_dims");
  return dims;
}

namespace {
template <typename T>
std::vector<T> read_numeric(hid_t group, const std::string& name, hid_t type) {
  Handle dataset(check(H5Dopen2(group, name.c_str(), H5P_DEFAULT), "H5Dopen " + name));
  Handle space(check(H5Dget_space(dataset.id()), "H5Dget_space"));
  const auto count = check(H5Sget_simple_extent_npoints(space.id()), "H5Sget_simple_extent_npoints");
  std::vector<T> values(static_cast<std::size_t>(count));
  if (count > 0)
    check(H5Dread(dataset.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          "H5Dread " + name);
  return values;
}
}  // namespace

std::vector<double> Group::read_doubles(const std::string& name) const {
  return read_numeric<double>(id(), name, H5T_NATIVE_DOUBLE);
}

std::vector<std::int64_t> Group::read_integers(const std::string& name) const {
  return read_numeric<std::int64_t>(id(), name, H5T_NATIVE_INT64);
}

std::vector<std::string> Group::read_strings(const std::string& name) const {
  Handle dataset(check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), "H5Dopen " + name));
  Handle space(check(H5Dget_space(dataset.id()), "H5Dget_space"));
  const auto count = check(H5Sget_simple_extent_npoints(space.id()), "H5Sget_simple_extent_npoints");
  Handle type = string_type();
  std::vector<char*> pointers(std::size_t(count), nullptr);
  if (count > 0)
    check(H5Dread(dataset.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()),
          "H5Dread " + name);
  std::vector<std::string> values;
  for (char* p : pointers) values.emplace_back(p ? p : "");
  if (count > 0) H5Dvlen_reclaim(type.id(), space.id(), H5P_DEFAULT, pointers.data());
  return values;
}

bool Group::has_attribute(const std::string& name) const {
  return H5Aexists(id(), name.c_str()) > 0;
}

double Group::read_double_attribute(const std::string& name) const {
  Handle attribute(check(H5Aopen(id(), name.c_str(), H5P_DEFAULT), "H5Aopen " + name));
  double value = 0.0;
  check(H5Aread(attribute.id(), H5T_NATIVE_DOUBLE, &value), "H5Aread " + name);
  return value;
}

std::int64_t Group::read_integer_attribute(const std::string& name) const {
  Handle attribute(check(H5Aopen(id(), name.c_str(), H5P_DEFAULT), "H5Aopen " + name));
  std::int64_t value = 0;
  check(H5Aread(attribute.id(), H5T_NATIVE_INT64, &value), "H5Aread " + name);
  return value;
}

std::string Group::read_string_attribute(const std::string& name) const {
  Handle attribute(check(H5Aopen(id(), name.c_str(), H5P_DEFAULT), "H5Aopen " + name));
  Handle type = string_type();
  char* pointer = nullptr;
  check(H5Aread(attribute.id(), type.id(), &pointer), "H5Aread " + name);
  std::string value = pointer ? pointer : "";
  H5free_memory(pointer);
  return value;
}

std::vector<double> Group::read_doubles_attribute(const std::string& name) const {
  Handle attribute(check(H5Aopen(id(), name.c_str(), H5P_DEFAULT), "H5Aopen " + name));
  Handle space(check(H5Aget_space(attribute.id()), "H5Aget_space"));
  const auto count = check(H5Sget_simple_extent_npoints(space.id()), "H5Sget_simple_extent_npoints");
  std::vector<double> values(static_cast<std::size_t>(count));
  if (count > 0) check(H5Aread(attribute.id(), H5T_NATIVE_DOUBLE, values.data()), "H5Aread " + name);
  return values;
}

std::vector<std::string> Group::children() const {
  std::vector<std::string> names;
  H5Literate(
      id(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->emplace_back(name);
        return 0;
      },
      &names);
  return names;
}

// ---------------------------------------------------------------- File
File::File(const std::filesystem::path& path, Partial partial, MPI_Comm comm)
    : final_path_(path), partial_path_(path.string() + ".partial"), partial_(partial) {
  access_ = Access(comm);
}

File File::create(const std::filesystem::path& path, const std::string& case_text,
                  Partial partial, MPI_Comm comm) {
  File file(path, partial, comm);
  on_root(file.access_, [&] {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    remove_stale_partial(file.partial_path_);
  });
  const Handle access = file_access(file.access_);
  file.handle_ = Handle(check(
      H5Fcreate(file.partial_path_.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, access.id()),
      "H5Fcreate (exclusive) " + file.partial_path_.string()));
  file.owns_partial_ = true;
  file.attribute("case", case_text);
  write_provenance(file, true);
  return file;
}

File File::reopen(const std::filesystem::path& path, const std::string& case_text,
                  Partial partial, MPI_Comm comm) {
  File file(path, partial, comm);
  on_root(file.access_, [&] {
    struct stat status {};
    if (::lstat(file.partial_path_.c_str(), &status) != 0) {
      if (!std::filesystem::exists(path))
        throw Error(fmt::format("HDF5: neither {} nor {} exists", file.partial_path_.string(),
                                path.string()));
      copy_exclusively(path, file.partial_path_);
    } else {
      refuse_unless_regular(file.partial_path_, status);
    }
  });
  const Handle access = file_access(file.access_);
  file.handle_ = Handle(check(H5Fopen(file.partial_path_.c_str(), H5F_ACC_RDWR, access.id()),
                              "H5Fopen " + file.partial_path_.string()));
  // MPI-IO shows no file descriptor: a collective file relies on rank 0's lstat above.
  if (!file.access_.collective()) require_opened_regular_file(file.id(), file.partial_path_);
  file.owns_partial_ = true;
  file.attribute("case", case_text);
  write_provenance(file, false);
  return file;
}

File::File(File&& other) noexcept
    : Group(std::move(other.handle_), other.access_),
      final_path_(std::exchange(other.final_path_, {})),
      partial_path_(std::exchange(other.partial_path_, {})),
      committed_(other.committed_),
      owns_partial_(std::exchange(other.owns_partial_, false)),
      partial_(other.partial_) {}

File::~File() {
  if (committed_ || !owns_partial_ || partial_ == Partial::keep) return;
  handle_.close();
  std::error_code ignored;
  if (access_.root()) std::filesystem::remove(partial_path_, ignored);
}

void File::flush() { check(H5Fflush(id(), H5F_SCOPE_GLOBAL), "H5Fflush"); }

void File::commit() {
  if (committed_) return;
  attach_time_scales(id());
  check(H5Fflush(id(), H5F_SCOPE_GLOBAL), "H5Fflush");
  handle_.close();  // collective in a collective file
  on_root(access_, [&] {
    // fsync the data before the rename makes it visible under the final name.
    if (int fd = ::open(partial_path_.c_str(), O_RDONLY); fd >= 0) {
      ::fsync(fd);
      ::close(fd);
    }
    std::filesystem::rename(partial_path_, final_path_);
  });
  committed_ = true;
}

InputFile::InputFile(const std::filesystem::path& path, MPI_Comm comm) {
  access_ = Access(comm);
  on_root(access_, [&] {
    if (const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC); fd < 0)
      throw Error(fmt::format("HDF5: cannot open {}: {}", path.string(), os_error()));
    else
      ::close(fd);
    if (std::filesystem::is_directory(path))
      throw Error(fmt::format("HDF5: cannot open {}: it is a directory", path.string()));
  });
  const Handle access = file_access(access_);
  handle_ = Handle(check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.id()),
                         "H5Fopen " + path.string()));
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  auto partial = path;
  partial += ".partial";
  remove_stale_partial(partial);
  const int fd = create_exclusively(partial);
  try {
    write_all(fd, partial, bytes);
    // A full disk may show only here (delayed allocation, NFS).
    if (::fsync(fd) != 0 && errno != EINVAL) {
      const std::string error = os_error();
      ::close(fd);
      throw Error(fmt::format("write to {} failed: {}", partial.string(), error));
    }
    if (::close(fd) != 0)
      throw Error(fmt::format("write to {} failed: {}", partial.string(), os_error()));
  } catch (...) {
    ::unlink(partial.c_str());  // a half-written temporary would only fill the disk
    throw;
  }
  std::filesystem::rename(partial, path);
}

}  // namespace freecool::h5
