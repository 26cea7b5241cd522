// Where a result came from, as root attributes of every result file (core/h5.hpp writes them;
// interface.md "Result files"): the freecool version and the git commit it was built from
// (read at configure time; "unknown" outside a git checkout), the versions of PETSc,
// SUNDIALS, HDF5 and FFTW it was built against, the command line and host of the process,
// and the creation time. For the record only: whether a result can be reused is decided by
// its results-format version (core/case_identity.hpp), never by these.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace freecool::provenance {

struct Record {
  std::string freecool_version, git_commit;
  std::string petsc_version, sundials_version, hdf5_version, fftw_version;
  std::string command_line, host, created;
};

// The record of this process now (created: ISO 8601 UTC).
Record of_this_process();

// The attribute names (interface.md) and values of a record, in file order.
std::vector<std::pair<std::string_view, std::string>> attributes(const Record& record);

// The command line of this process, each argument quoted for a POSIX shell where needed;
// "unknown" where /proc/self/cmdline cannot be read.
std::string command_line();

}  // namespace freecool::provenance
