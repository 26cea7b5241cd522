// Child processes of the comparison (comparisons/stage_runner.hpp): the exit status comes
// back, and a program's stdout and stderr both land in its log file when one is given.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "comparisons/stage_runner.hpp"

namespace fs = std::filesystem;
using freecool::comparisons::last_lines;
using freecool::comparisons::run_program;

namespace {

struct Folder {
  fs::path path = fs::temp_directory_path() / ("freecool_stage_runner_" + std::to_string(getpid()));
  Folder() { fs::create_directories(path); }
  ~Folder() { fs::remove_all(path); }
};

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(StageRunner, AProgramsOutputAndErrorsGoToItsLog) {
  Folder folder;
  const auto log = folder.path / "point.log";
  std::ofstream(log) << "an older run's text\n";
  EXPECT_EQ(run_program({"/bin/sh", "-c", "echo one; echo two >&2; exit 3"}, log), 3);
  EXPECT_EQ(read_text(log), "one\ntwo\n");  // truncated, both streams in order
}

TEST(StageRunner, ALogIsNeverWrittenThroughASymbolicLink) {
  Folder folder;
  std::ofstream(folder.path / "victim") << "kept\n";
  fs::create_symlink(folder.path / "victim", folder.path / "point.log");
  try {  // refused: either the program does not start or it cannot write
    EXPECT_NE(run_program({"/bin/sh", "-c", "echo overwritten"}, folder.path / "point.log"), 0);
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_text(folder.path / "victim"), "kept\n");
}

TEST(StageRunner, LastLinesAreTheEndOfAFile) {
  Folder folder;
  std::ofstream(folder.path / "log") << "a\nb\nc\nd\n";
  EXPECT_EQ(last_lines(folder.path / "log", 2), "c\nd\n");
  EXPECT_EQ(last_lines(folder.path / "log", 10), "a\nb\nc\nd\n");
  EXPECT_EQ(last_lines(folder.path / "none", 2), "");
}
