// Helpers shared by the tests that run the `freecool hydro` command (command, command_grid,
// parallel_io), beside support/command.hpp: scratch folders removed at exit, the usual case file, running a command line
// with its output in a log, reading a file back.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

#include "support/command.hpp"

namespace freecool::hydro::testing {

namespace fs = std::filesystem;

// The scratch folders of this process, removed when it exits.
struct ScratchDirectories {
  std::vector<fs::path> paths;
  ~ScratchDirectories() {
    std::error_code ignored;
    for (const auto& path : paths) fs::remove_all(path, ignored);
  }
};
inline ScratchDirectories scratch_directories;

// A fresh folder of this process (runs of the suite from other build trees may share /tmp).
inline fs::path scratch(const std::string& suite, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("freecool_hydro_" + suite + "_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  scratch_directories.paths.push_back(dir);
  return dir;
}

// The paper's 2D system with a well, 32^2 cells from a random start, to tau = 1.
inline const std::string random_case_text = R"(
[system]
dimension = 2
particles = 6400
packing_fraction = 0.057
restitution = 0.9
[potential]
phi = -0.1
[run]
stop_tau = 1.0
[output]
samples_per_decade = 5
snapshots_tau = [0.1, 1.0]
[hydro]
cells = 32
initial = "random"
perturbation = 0.02
)";

// DIR/case.toml with `text` (and `extra` appended).
inline fs::path write_case_file(const fs::path& dir, const std::string& text,
                                const std::string& extra = "") {
  return freecool::testing::write_text_file(dir / "case.toml", text + extra);
}

// Runs `arguments` with stdout and stderr in `log`; the exit status (-1 if signalled).
inline int run_logged(const std::string& arguments, const fs::path& log) {
  const std::string command = arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace freecool::hydro::testing
