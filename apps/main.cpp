// The freecool command: parses the command line (CLI11) and hands over to one subcommand.
// Exit status: 0 success, 2 bad input (case, override, command line), 1 failure during a run.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdio>
#include <exception>

#include "apps/common.hpp"
#include "core/case.hpp"
#include "core/stop_signals.hpp"
#include "core/version.hpp"

namespace freecool::apps {
#define FREECOOL_COMMAND(name) void register_##name##_command(CLI::App& app);
#include "commands.inc"
#undef FREECOOL_COMMAND
}  // namespace freecool::apps

int main(int argc, char** argv) {
  CLI::App app{
      "freecool: freely cooling granular gases of inelastic hard disks/spheres with a square "
      "well or shoulder,\nrun three ways (event-driven particles, PETSc hydrodynamics, "
      "SUNDIALS theory) and compared.\nEach subcommand takes a case file (TOML); see docs/interface.md "
      "for its keys, or `freecool keys`."};
  app.set_version_flag("--version", fmt::format("freecool {}", freecool::version));
  app.require_subcommand(1);
#define FREECOOL_COMMAND(name) freecool::apps::register_##name##_command(app);
#include "commands.inc"
#undef FREECOOL_COMMAND
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  } catch (const freecool::InputError& error) {
    fmt::print(stderr, "freecool: error: {}\n", error.what());
    return 2;
  } catch (const freecool::Interrupted& stop) {
    fmt::print(stderr, "freecool: stopped: {}\n", stop.what());
    return 128 + stop.signal;
  } catch (const std::exception& error) {
    fmt::print(stderr, "freecool: run failed: {}\n", error.what());
    return 1;
  }
  return 0;
}
