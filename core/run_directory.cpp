// The run folder of a command (run_directory.hpp).
#include "core/run_directory.hpp"

namespace freecool {

std::filesystem::path default_run_directory(std::string_view name) {
  return std::filesystem::path("runs") / std::filesystem::path(name);
}

std::filesystem::path run_directory(const std::filesystem::path& out, std::string_view name) {
  return out.empty() ? default_run_directory(name) : out;
}

}  // namespace freecool
