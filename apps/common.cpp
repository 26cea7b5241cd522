// Shared subcommand plumbing: the CASE/--out/--set options and the run folder.
#include "apps/common.hpp"

#include "core/run_directory.hpp"

namespace freecool::apps {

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
  return freecool::load_case(options.case_file, options.overrides);
}

std::filesystem::path run_directory(const CaseCommandOptions& options, const Case& run_case) {
  const auto directory = freecool::run_directory(options.out_dir, run_case.name);
  std::filesystem::create_directories(directory);
  return directory;
}

}  // namespace freecool::apps
