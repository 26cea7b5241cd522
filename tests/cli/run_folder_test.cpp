// The run folder of a case command from the outside: two runs into one --out (the second is
// refused while the first runs, and a run after a kill -9 of the first succeeds), a planted
// symbolic link under a result's temporary name, unreadable case files and unusable folders.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "core/run_lock.hpp"
#include "support/command.hpp"

namespace fs = std::filesystem;
using freecool::testing::run_freecool;

namespace {

fs::path scratch(const std::string& name) {
  const auto dir = freecool::testing::scratch_directory("freecool_run_folder_test") / name;
  fs::remove_all(dir);
  return dir;
}

const std::string demo = std::string(FREECOOL_SOURCE_DIR) + "/cases/demo.toml";

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// `freecool ARGS...` in the background, its output to `log`.
pid_t start_freecool(const std::vector<std::string>& arguments, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(FREECOOL_EXECUTABLE)};
    for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(127);
    execv(FREECOOL_EXECUTABLE, argv.data());
    _exit(127);
  }
  return pid;
}

// Kills (SIGKILL) and reaps a background run, also when a test fails early.
struct Reaper {
  pid_t pid;
  ~Reaper() {
    if (pid <= 0) return;
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
  }
};

// Waits (up to 60 s) until `file` holds `text`.
bool wait_for_text(const fs::path& file, const std::string& text) {
  for (int i = 0; i < 600; ++i) {
    if (text_of(file).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

}  // namespace

TEST(RunFolder, SecondRunIntoTheSameOutIsRefusedAndARunAfterKill9Succeeds) {
  const auto out = scratch("shared");
  const auto log = scratch("first");
  fs::create_directories(log);
  // The first run goes on far longer than the test (the demo case to tau = 1e6).
  Reaper first_run{start_freecool({"particles", demo, "--out", out.string(), "--quiet", "--set",
                                   "preparation.seed=1", "--set", "run.stop_tau=1e6"},
                                  log / "first.log")};
  const pid_t first = first_run.pid;
  ASSERT_GT(first, 0);
  ASSERT_TRUE(wait_for_text(out / ".freecool.lock", "pid " + std::to_string(first)))
      << text_of(log / "first.log");

  const auto second = run_freecool("particles " + demo + " --out " + out.string() +
                                   " --quiet --set preparation.seed=2");
  EXPECT_EQ(second.status, 2) << second.output;
  EXPECT_NE(second.output.find(out.string()), std::string::npos) << second.output;
  EXPECT_NE(second.output.find("pid " + std::to_string(first)), std::string::npos)
      << second.output;
  EXPECT_FALSE(fs::exists(out / "particles.h5"));

  kill(first, SIGKILL);
  int status = 0;
  waitpid(first, &status, 0);
  first_run.pid = 0;
  const auto third = run_freecool("particles " + demo + " --out " + out.string() +
                                  " --quiet --set preparation.seed=2 --set run.stop_tau=0.5");
  EXPECT_EQ(third.status, 0) << third.output;
  EXPECT_NE(third.output.find("taking over"), std::string::npos) << third.output;
  EXPECT_TRUE(fs::exists(out / "particles.h5"));
  EXPECT_FALSE(fs::exists(out / ".freecool.lock"));  // released at the end of the run
}

TEST(RunFolder, SymlinkedPartialResultIsNeverFollowed) {
  const auto out = scratch("planted");
  fs::create_directories(out);
  const auto victim = scratch("victim.txt");
  std::ofstream(victim) << "precious";
  fs::create_symlink(victim, out / "particles.h5.partial");
  const auto r = run_freecool("particles " + demo + " --out " + out.string() +
                              " --quiet --set run.stop_tau=0.5");
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("symbolic link"), std::string::npos) << r.output;
  EXPECT_TRUE(text_of(victim) == "precious") << "the link's target was overwritten";
}

TEST(RunFolder, CaseFileThatIsADirectoryOrMissingSaysWhich) {
  const auto dir = scratch("a_case_folder.toml");
  fs::create_directories(dir);
  auto r = run_freecool("theory " + dir.string() + " --out " + scratch("unused").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("Is a directory"), std::string::npos) << r.output;
  r = run_freecool("theory " + (dir / "missing.toml").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("No such file"), std::string::npos) << r.output;
}

TEST(RunFolder, UnusableOutputFolderIsRefusedBeforeAnyWork) {
  const auto file = scratch("a_plain_file");
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "not a folder";
  const auto out = file / "run";
  const auto r = run_freecool("particles " + demo + " --out " + out.string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Not a directory"), std::string::npos) << r.output;
}

// compare and sweep lock a folder and run the case commands in it as child processes.
TEST(RunFolder, StageRunByTheHolderOfTheLockWorksUnderIt) {
  const auto out = scratch("held_by_parent");
  fs::create_directories(out);
  const auto lock = freecool::RunLock::acquire(out);
  const auto r = run_freecool("theory " + demo + " --out " + out.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "theory.h5"));
  EXPECT_TRUE(fs::exists(out / ".freecool.lock"));  // still the parent's
}
