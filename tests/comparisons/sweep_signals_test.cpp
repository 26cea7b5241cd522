// A sweep stopped by SIGTERM stops its children: the signal goes on through the point's
// `freecool compare` to its particle run, which writes its checkpoint, and the sweep exits
// with 128 + SIGTERM only after them. A rerun of the sweep continues the interrupted point
// from that checkpoint instead of running it again from the start.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "small_case.hpp"
#include "support/command.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// `freecool sweep SWEEP --no-draw --out OUT` in the background, its output to `log`.
pid_t start_sweep(const fs::path& sweep, const fs::path& out, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(127);
    execl(FREECOOL_EXECUTABLE, FREECOOL_EXECUTABLE, "sweep", sweep.c_str(), "--no-draw", "--out",
          out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// The exit status of `pid` once it ends within `seconds` (-1: still running, then killed).
int wait_for_exit(pid_t pid, int seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

}  // namespace

TEST(SweepSignals, SigtermStopsThePointsRunWithACheckpointAndARerunResumesIt) {
  const auto directory = freecool::testing::scratch_directory("freecool_sweep_signals_test");
  fs::remove_all(directory / "out");
  std::ofstream(directory / "base.toml") << small_case_text;
  // A particle run of many seconds (40000 disks, r = 0.99 to tau = 1e4) that the wall-time
  // stop ends after 6 s in all, so that the resumed point finishes soon.
  std::ofstream(directory / "sweep.toml")
      << "case = \"base.toml\"\nrestitution = [0.99]\nphi = [0.0]\nsnapshots_per_decade = 1\n"
         "set = [\"system.particles=40000\", \"preparation.equilibration_collisions=2\", "
         "\"run.stop_tau=1e4\", \"run.stop_wall_seconds=6\"]\n";
  const auto out = directory / "out";
  const pid_t sweep = start_sweep(directory / "sweep.toml", out, directory / "log1.txt");
  // Wait until the point's particle run has its partial result file (it is cooling).
  fs::path point;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (point.empty() && std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(out / "points"))
      for (const auto& entry : fs::directory_iterator(out / "points"))
        if (fs::exists(entry.path() / "particles.h5.partial")) point = entry.path();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_FALSE(point.empty()) << read_text(directory / "log1.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(sweep, SIGTERM);
  EXPECT_EQ(wait_for_exit(sweep, 30), 128 + SIGTERM) << read_text(directory / "log1.txt");
  // The particle run got the signal, wrote its checkpoint and ended before the sweep did.
  const auto point_log = read_text(point / "compare.log");
  EXPECT_NE(point_log.find("SIGTERM received; checkpoint written"), std::string::npos) << point_log;
  EXPECT_TRUE(fs::exists(point / "particles.checkpoint"));
  EXPECT_FALSE(fs::exists(point / "particles.h5"));
  EXPECT_NE(read_text(directory / "log1.txt").find("SIGTERM received"), std::string::npos)
      << read_text(directory / "log1.txt");

  // The rerun continues the point from its checkpoint.
  const pid_t rerun = start_sweep(directory / "sweep.toml", out, directory / "log2.txt");
  EXPECT_EQ(wait_for_exit(rerun, 120), 0) << read_text(directory / "log2.txt");
  const auto rerun_log = read_text(point / "compare.log");
  EXPECT_NE(rerun_log.find("particles: resuming the interrupted run from its checkpoint"),
            std::string::npos) << rerun_log;
  EXPECT_TRUE(fs::exists(point / "comparison.h5")) << rerun_log;
  fs::remove_all(directory);
}
