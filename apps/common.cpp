// Shared subcommand plumbing: the CASE/--out/--set options and the locked run folder.
#include "apps/common.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <system_error>

#include "core/run_directory.hpp"
#include "core/run_lock.hpp"

namespace freecool::apps {
namespace {

// Why a case file cannot be read, in the OS's words (a directory, no permission, missing).
void check_readable(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw InputError(fmt::format("case file '{}': cannot be read: {}", file.string(),
                                 std::strerror(errno)));
  char byte = 0;
  const bool readable = ::read(fd, &byte, 1) >= 0;  // a directory opens, but fails here
  const int error = errno;
  ::close(fd);
  if (!readable)
    throw InputError(fmt::format("case file '{}': cannot be read: {}", file.string(),
                                 std::strerror(error)));
}

// The lock of this process's run folder, released as the process ends (std::exit included).
std::optional<RunLock>& held_lock() {
  static std::optional<RunLock> lock;
  return lock;
}

}  // namespace

void add_case_options(CLI::App& command, CaseCommandOptions& options) {
  command.add_option("case", options.case_file, "case file (TOML)")->required();
  command.add_option("--out", options.out_dir,
                     "output folder (default: runs/<case file stem>/)");
  command.add_option("--set", options.overrides,
                     "override a case key, e.g. --set system.restitution=0.9 (repeatable)")
      ->allow_extra_args(false)
      ->type_name("KEY=VALUE");
}

Case load_case(const CaseCommandOptions& options) {
  check_readable(options.case_file);
  return freecool::load_case(options.case_file, options.overrides);
}

std::filesystem::path run_directory(const CaseCommandOptions& options, const Case& run_case,
                                    FolderLock lock) {
  const auto directory = freecool::run_directory(options.out_dir, run_case.name);
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error)
    throw InputError(fmt::format("output folder '{}': cannot be created: {}", directory.string(),
                                 error.message()));
  if (!std::filesystem::is_directory(directory))
    throw InputError(fmt::format("output folder '{}': not a directory", directory.string()));
  if (lock == FolderLock::take) lock_run_directory(directory);
  return directory;
}

void lock_run_directory(const std::filesystem::path& directory) {
  held_lock().emplace(RunLock::acquire(directory));
}

}  // namespace freecool::apps
