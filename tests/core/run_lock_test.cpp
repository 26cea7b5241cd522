// The run-folder lock (core/run_lock.hpp) between real processes: a second holder is refused
// with the first one named, a holder killed by SIGKILL leaves a lock the next run takes
// over, a child of the holder works under its lock, a lock of another host is reported.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/case.hpp"
#include "core/run_lock.hpp"

namespace fs = std::filesystem;
using freecool::RunLock;

namespace {

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() /
                   ("freecool_run_lock_test_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A process (not a child of the caller's later attempts) that takes the lock of `dir`,
// reports through a pipe that it holds it, and sleeps until killed.
pid_t start_holder(const fs::path& dir) {
  int ready[2];
  if (pipe(ready) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    close(ready[0]);
    try {
      auto lock = RunLock::acquire(dir);
      const char ok = 'y';
      if (write(ready[1], &ok, 1) != 1) _exit(3);
      pause();
    } catch (...) {
    }
    _exit(1);
  }
  close(ready[1]);
  char ok = 0;
  const bool held = read(ready[0], &ok, 1) == 1 && ok == 'y';
  close(ready[0]);
  return held ? pid : -1;
}

void kill_and_reap(pid_t pid) {
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
}

std::string refusal(const fs::path& dir) {
  try {
    RunLock::acquire(dir);
  } catch (const freecool::InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST(RunLock, SecondRunIntoAHeldFolderIsRefusedNamingTheHolder) {
  const auto dir = scratch("held");
  const pid_t holder = start_holder(dir);
  ASSERT_GT(holder, 0);
  const auto message = refusal(dir);
  EXPECT_NE(message.find(dir.string()), std::string::npos) << message;
  EXPECT_NE(message.find("pid " + std::to_string(holder)), std::string::npos) << message;
  EXPECT_FALSE(RunLock::try_acquire(dir).has_value());
  kill_and_reap(holder);
}

TEST(RunLock, LockOfAHolderKilledBySigkillIsTakenOver) {
  const auto dir = scratch("killed");
  const pid_t holder = start_holder(dir);
  ASSERT_GT(holder, 0);
  kill_and_reap(holder);
  ASSERT_TRUE(fs::exists(dir / freecool::run_lock_name));  // left behind by the killed run
  testing::internal::CaptureStderr();
  auto lock = RunLock::acquire(dir);
  const auto note = testing::internal::GetCapturedStderr();
  EXPECT_TRUE(lock.owns());
  EXPECT_NE(note.find("taking over"), std::string::npos) << note;
  EXPECT_NE(note.find("pid " + std::to_string(holder)), std::string::npos) << note;
}

TEST(RunLock, ReleaseRemovesTheLockFileAndFreesTheFolder) {
  const auto dir = scratch("released") / "made_by_the_lock";
  {
    auto lock = RunLock::acquire(dir);
    EXPECT_TRUE(fs::exists(dir / freecool::run_lock_name));
  }
  EXPECT_FALSE(fs::exists(dir / freecool::run_lock_name));
  const pid_t holder = start_holder(dir);  // no note, no refusal: the folder is free
  EXPECT_GT(holder, 0);
  kill_and_reap(holder);
}

TEST(RunLock, ChildProcessOfTheHolderWorksUnderItsLock) {
  const auto dir = scratch("child");
  auto lock = RunLock::acquire(dir);
  const pid_t child = fork();
  if (child == 0) {
    // exit 0: borrowed (owns nothing); 1: took a lock of its own; 2: refused.
    try {
      auto inner = RunLock::acquire(dir);
      _exit(inner.owns() ? 1 : 0);
    } catch (...) {
      _exit(2);
    }
  }
  int status = -1;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(fs::exists(dir / freecool::run_lock_name));  // the child did not release it
}

TEST(RunLock, LockLeftByAnotherHostIsReportedNotBroken) {
  const auto dir = scratch("other_host");
  const auto file = dir / freecool::run_lock_name;
  std::ofstream(file) << "pid 4242\nhost no-such-host.example\nstarted 2026-01-01T00:00:00Z\n";
  const auto message = refusal(dir);
  EXPECT_NE(message.find("no-such-host.example"), std::string::npos) << message;
  EXPECT_NE(message.find("pid 4242"), std::string::npos) << message;
  std::ifstream in(file);
  const std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(kept.find("no-such-host.example"), std::string::npos);  // left as it was
}
