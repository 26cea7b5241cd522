// Running the freecool command from a test: its exit status and everything it printed
// (stdout and stderr), plus a scratch folder per test process.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace freecool::testing {

struct CommandResult {
  int status;          // exit status, -1 if killed by a signal
  std::string output;  // stdout and stderr
};

// `ENVIRONMENT freecool ARGUMENTS` through the shell (environment: "NAME=value ..." or "").
inline CommandResult run_freecool_with(const std::string& environment,
                                       const std::string& arguments) {
  const std::string command =
      environment + " " + std::string(FREECOOL_EXECUTABLE) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe))
    output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

inline CommandResult run_freecool(const std::string& arguments) {
  return run_freecool_with("", arguments);
}

inline std::filesystem::path scratch_directory(const std::string& prefix) {
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path write_text_file(const std::filesystem::path& path,
                                             const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

}  // namespace freecool::testing
