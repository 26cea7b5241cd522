// The Python interpreter, report scripts and Python package the binary uses (see
// python_environment.hpp). Install locations relative to the prefix come from CMake.
#include "comparisons/python_environment.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>

#include "core/case.hpp"

#ifndef FREECOOL_PYTHON
#define FREECOOL_PYTHON "/usr/bin/python3"
#endif
#ifndef FREECOOL_SOURCE_PYTHON_DIR
#define FREECOOL_SOURCE_PYTHON_DIR ""
#endif
#ifndef FREECOOL_SOURCE_REPORT_DIR
#define FREECOOL_SOURCE_REPORT_DIR ""
#endif
#ifndef FREECOOL_INSTALL_BINDIR
#define FREECOOL_INSTALL_BINDIR "bin"
#endif
#ifndef FREECOOL_INSTALL_PYTHONDIR
#define FREECOOL_INSTALL_PYTHONDIR "lib/python3/dist-packages"
#endif
#ifndef FREECOOL_INSTALL_REPORTDIR
#define FREECOOL_INSTALL_REPORTDIR "share/freecool/report"
#endif

namespace freecool::comparisons {

namespace fs = std::filesystem;

namespace {

bool executable_file(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error) && ::access(path.c_str(), X_OK) == 0;
}

fs::path on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');)
    if (!folder.empty() && executable_file(fs::path(folder) / name)) return fs::path(folder) / name;
  return {};
}

// The installation prefix this binary would sit in: its folder less FREECOOL_INSTALL_BINDIR
// (empty if the binary's folder does not end that way, as in a build tree).
fs::path installation_prefix() {
  std::error_code error;
  fs::path folder = fs::read_symlink("/proc/self/exe", error).parent_path();
  if (error) return {};
  const fs::path bindir = FREECOOL_INSTALL_BINDIR;
  std::vector<fs::path> parts(bindir.begin(), bindir.end());
  for (auto part = parts.rbegin(); part != parts.rend(); ++part) {
    if (folder.filename() != *part) return {};
    folder = folder.parent_path();
  }
  return folder;
}

// <prefix>/<relative> when this binary is installed and that holds `marker`, else `fallback`.
fs::path installed_or(const fs::path& relative, const fs::path& marker, const fs::path& fallback) {
  const fs::path prefix = installation_prefix();
  if (!prefix.empty() && fs::exists(prefix / relative / marker)) return prefix / relative;
  return fallback;
}

}  // namespace

fs::path python_interpreter() {
  std::string name = FREECOOL_PYTHON, source = "the configured FREECOOL_PYTHON";
  if (const char* env = std::getenv("FREECOOL_PYTHON"); env && *env) {
    name = env;
    source = "FREECOOL_PYTHON";
  }
  const fs::path found = name.find('/') == std::string::npos ? on_path(name) : fs::path(name);
  if (found.empty() || !executable_file(found))
    throw InputError(
        fmt::format("{} = \"{}\": not an executable file; allowed: the path of a "
                    "Python 3 interpreter with numpy, h5py and matplotlib "
                    "(e.g. /usr/bin/python3)",
                    source, name));
  return found;
}

fs::path python_package_directory() {
  return installed_or(FREECOOL_INSTALL_PYTHONDIR, "freecool/__init__.py",
                      FREECOOL_SOURCE_PYTHON_DIR);
}

fs::path report_script_directory() {
  if (const char* env = std::getenv("FREECOOL_REPORT_DIR"); env && *env) return env;
  return installed_or(FREECOOL_INSTALL_REPORTDIR, "make_report.py", FREECOOL_SOURCE_REPORT_DIR);
}

std::string python_path_with_package() {
  const std::string package = python_package_directory().string();
  const char* env = std::getenv("PYTHONPATH");
  const std::string rest = env ? env : "";
  if (rest == package || rest.starts_with(package + ":")) return rest;
  return rest.empty() ? package : package + ":" + rest;
}

std::vector<std::string> python_command(const std::vector<std::string>& arguments) {
  ::setenv("PYTHONPATH", python_path_with_package().c_str(), 1);
  std::vector<std::string> argv = {python_interpreter().string()};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  return argv;
}

}  // namespace freecool::comparisons
