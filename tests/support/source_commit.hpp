// The git commit a build from `source` should record: `git rev-parse HEAD` when `source` is the
// top of a git checkout, "unknown" otherwise (the provenance tests' independent reference).
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace freecool::testing {

// The output of a shell command, without its trailing newline; "" if it fails.
inline std::string output_of(const std::string& command) {
  std::string text;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return text;
  std::array<char, 256> buffer{};
  while (std::fgets(buffer.data(), int(buffer.size()), pipe)) text += buffer.data();
  if (::pclose(pipe) != 0) return "";
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

inline std::string expected_commit(const std::filesystem::path& source) {
  const std::string top =
      output_of("git -C '" + source.string() + "' rev-parse --show-toplevel 2>/dev/null");
  if (top.empty() || std::filesystem::canonical(top) != std::filesystem::canonical(source))
    return "unknown";
  return output_of("git -C '" + source.string() + "' rev-parse HEAD");
}

}  // namespace freecool::testing
