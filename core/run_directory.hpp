// Where a command writes its results: the --out folder, or by default runs/<name>/ below the
// working directory, where <name> is the stem of the case (or sweep) file.
#pragma once

#include <filesystem>
#include <string_view>

namespace freecool {

std::filesystem::path default_run_directory(std::string_view name);

// `out` if not empty, else default_run_directory(name). Creates nothing.
std::filesystem::path run_directory(const std::filesystem::path& out, std::string_view name);

}  // namespace freecool
