// `freecool export --gsd DIR`: the particle snapshots of DIR/particles.h5 as a GSD trajectory
// (HOOMD schema), for HOOMD-blue, freud, OVITO and MDAnalysis. The writer is the freecool
// Python package's (`python3 -m freecool export`, over Debian's python3-gsd; Debian has no C
// libgsd): this command replaces itself by it, so its output and exit status are the writer's.
#include <fmt/core.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "apps/common.hpp"
#include "comparisons/python_environment.hpp"

namespace freecool::apps {

namespace {

struct ExportOptions {
  std::string directory;
  bool gsd = false;
  std::string output;
};

[[noreturn]] void exec_python_export(const ExportOptions& options) {
  std::vector<std::string> arguments = {"-m", "freecool", "export", "--gsd", options.directory};
  if (!options.output.empty()) arguments.insert(arguments.end(), {"--output", options.output});
  const auto command = comparisons::python_command(arguments);
  std::vector<char*> argv;
  for (const auto& a : command) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);
  ::execv(argv[0], argv.data());
  throw std::runtime_error(fmt::format("cannot start {}: {}", command[0], std::strerror(errno)));
}

}  // namespace

void register_export_command(CLI::App& app) {
  auto options = std::make_shared<ExportOptions>();
  auto* command = app.add_subcommand(
      "export",
      "write a run folder's particle snapshots as a standard trajectory: --gsd writes "
      "DIR/particles.gsd (one frame per snapshot)");
  command->add_option("DIR", options->directory, "run folder holding particles.h5")
      ->required()
      ->check(CLI::ExistingDirectory);
  command
      ->add_flag("--gsd", options->gsd,
                 "GSD trajectory (HOOMD schema: box, N, positions in [-L/2, L/2) with their "
                 "image counts, velocities, diameters)")
      ->required();
  command->add_option("--output", options->output, "output file (default DIR/particles.gsd)");
  command->callback([options] { exec_python_export(*options); });
}

}  // namespace freecool::apps
