// The provenance record (provenance.hpp). The library versions come from the version macros
// of the headers freecool was compiled with (this file alone sees the PETSc and SUNDIALS
// headers); FFTW's header has no version macro, so its version is pkg-config's, read at
// configure time like the git commit (core/version.hpp).
#include "core/provenance.hpp"

#include <H5public.h>
#include <petscversion.h>
#include <sundials/sundials_config.h>
#include <unistd.h>

#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <iterator>

#include "core/version.hpp"

namespace freecool::provenance {
namespace {

std::string now_iso8601() {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

std::string host_name() {
  char buffer[256] = {};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

// `argument` as a POSIX shell reads it back: bare if it holds only safe characters.
std::string quoted(const std::string& argument) {
  const bool safe = !argument.empty() &&
                    argument.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                               "0123456789-_./=:,+@%") == std::string::npos;
  if (safe) return argument;
  std::string text = "'";
  for (char c : argument) text += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return text + "'";
}

}  // namespace

std::string command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) return "unknown";
  std::string line;
  std::size_t start = 0;
  while (start < bytes.size()) {
    auto end = bytes.find('\0', start);
    if (end == std::string::npos) end = bytes.size();
    if (!line.empty()) line += ' ';
    line += quoted(bytes.substr(start, end - start));
    start = end + 1;
  }
  return line;
}

Record of_this_process() {
  Record record;
  record.freecool_version = freecool::version;
  record.git_commit = freecool::git_commit;
  record.petsc_version = fmt::format("{}.{}.{}", PETSC_VERSION_MAJOR, PETSC_VERSION_MINOR,
                                     PETSC_VERSION_SUBMINOR);
  record.sundials_version = SUNDIALS_VERSION;
  record.hdf5_version = fmt::format("{}.{}.{}", H5_VERS_MAJOR, H5_VERS_MINOR, H5_VERS_RELEASE);
  record.fftw_version = freecool::fftw_version;
  record.command_line = command_line();
  record.host = host_name();
  record.created = now_iso8601();
  return record;
}

std::vector<std::pair<std::string_view, std::string>> attributes(const Record& r) {
  return {{"freecool_version", r.freecool_version},
          {"git_commit", r.git_commit},
          {"petsc_version", r.petsc_version},
          {"sundials_version", r.sundials_version},
          {"hdf5_version", r.hdf5_version},
          {"fftw_version", r.fftw_version},
          {"command_line", r.command_line},
          {"host", r.host},
          {"created", r.created}};
}

}  // namespace freecool::provenance
