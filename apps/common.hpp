// What every case-driven subcommand shares: the CASE argument, --out, --set, loading the
// case, and the run folder. Each subcommand lives in apps/<name>_command.cpp and defines
//   void freecool::apps::register_<name>_command(CLI::App& app);
// apps/CMakeLists.txt finds those files and main.cpp registers them all.
// Errors: throw freecool::InputError for bad input (exit 2), anything else for a failed
// run (exit 1); main() prints the message.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "core/case.hpp"

namespace freecool::apps {

struct CaseCommandOptions {
  std::string case_file;
  std::string out_dir;                 // --out; default runs/<case stem>/
  std::vector<std::string> overrides;  // --set KEY=VALUE, repeatable
};

// Adds CASE, --out and --set to a subcommand.
void add_case_options(CLI::App& command, CaseCommandOptions& options);

// Loads and validates the case (throws InputError, naming the OS error of an unreadable file).
Case load_case(const CaseCommandOptions& options);

enum class FolderLock { take, none };

// The run folder: --out, or runs/<case stem>/ (core/run_directory.hpp), created if needed and
// locked for the rest of the process (core/run_lock.hpp), which also shows it writable before
// any work starts. Throws InputError (exit 2) naming the folder and the OS error, or the
// run that holds the folder. FolderLock::none: created only (hydro under MPI locks on rank 0).
std::filesystem::path run_directory(const CaseCommandOptions& options, const Case& run_case,
                                    FolderLock lock = FolderLock::take);

// Locks `directory` for the rest of the process (see run_directory).
void lock_run_directory(const std::filesystem::path& directory);

}  // namespace freecool::apps
