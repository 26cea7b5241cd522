// `freecool hydro` end to end: bad input exits with status 2 and names the problem; two MPI
// ranks give the serial fields to 1e-10; a run stopped early and resumed from its checkpoint
// ends where the uninterrupted run ends; fields read back from a file (hydro.initial_file)
// restart the same evolution; hydro.h5 carries the interface.md names; SIGTERM/SIGINT leave
// a checkpoint (exit 128 + signal) from which the run ends bit-identical to an uninterrupted
// one; a read-only output folder is exit 2 before any step; a full disk (simulated by
// fail_writes_preload.c) is exit 1 naming the OS error, no crash, the last checkpoint kept.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "command_test_support.hpp"
#include "core/h5.hpp"

namespace {

namespace fs = std::filesystem;

const std::string executable = FREECOOL_EXECUTABLE;

namespace support = freecool::hydro::testing;

fs::path scratch(const std::string& name) { return support::scratch("command", name); }

fs::path write_case(const fs::path& dir, const std::string& extra = "") {
  return support::write_case_file(dir, support::random_case_text, extra);
}

using support::read_text;
int run(const std::string& arguments, const fs::path& log) {
  return support::run_logged(arguments, log);
}

std::string hydro(const fs::path& case_file, const fs::path& out, const std::string& rest = "") {
  return executable + " hydro " + case_file.string() + " --out " + out.string() + " " + rest;
}

// Largest difference of the final snapshot's fields between two hydro.h5 files.
double final_field_difference(const fs::path& a, const fs::path& b) {
  freecool::h5::InputFile fa(a), fb(b);
  const auto ga = fa.open_group("fields"), gb = fb.open_group("fields");
  const auto la = ga.children(), lb = gb.children();
  const auto sa = ga.open_group(la.back()), sb = gb.open_group(lb.back());
  double worst = 0.0;
  for (const char* name : {"packing_fraction", "velocity", "granular_temperature"}) {
    const auto x = sa.read_doubles(name), y = sb.read_doubles(name);
    EXPECT_EQ(x.size(), y.size());
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
      worst = std::max(worst, std::abs(x[i] - y[i]));
  }
  EXPECT_DOUBLE_EQ(sa.read_double_attribute("tau"), sb.read_double_attribute("tau"));
  return worst;
}

TEST(HydroCommand, WritesInterfaceNames) {
  const auto dir = scratch("names");
  const auto case_file = write_case(dir);
  ASSERT_EQ(run(hydro(case_file, dir / "out"), dir / "log"), 0) << read_text(dir / "log");
  freecool::h5::InputFile file(dir / "out" / "hydro.h5");
  for (const char* name : {"time", "tau", "granular_temperature", "density_variance",
                           "flow_kinetic_energy", "shear_mode_amplitude",
                           "density_mode_amplitude"}) {
    const auto values = file.read_doubles(std::string("timeseries/") + name);
    ASSERT_GT(values.size(), 5u) << name;
    for (double v : values) EXPECT_TRUE(std::isfinite(v)) << name;
  }
  EXPECT_DOUBLE_EQ(file.read_doubles("timeseries/tau").back(), 1.0);
  const auto fields = file.open_group("fields");
  const auto snapshots = fields.children();
  ASSERT_EQ(snapshots.size(), 3u);  // tau = 0, 0.1, 1
  const auto last = fields.open_group(snapshots.back());
  EXPECT_EQ(last.shape("packing_fraction"), (std::vector<hsize_t>{1024}));
  EXPECT_EQ(last.shape("velocity"), (std::vector<hsize_t>{1024, 2}));
  EXPECT_EQ(last.shape("granular_temperature"), (std::vector<hsize_t>{1024}));
  EXPECT_TRUE(fs::exists(dir / "out" / "hydro.xdmf"));
  EXPECT_NE(read_text(dir / "out" / "hydro.xdmf").find("hydro.h5:/fields/0002/velocity"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out" / "hydro.checkpoint.h5"));  // finished: removed
}

TEST(HydroCommand, BadInputExitsWithStatusTwo) {
  const auto dir = scratch("bad");
  const auto case_file = write_case(dir);
  const auto expect_input_error = [&](const std::string& arguments, const std::string& word) {
    EXPECT_EQ(run(arguments, dir / "log"), 2) << arguments << "\n" << read_text(dir / "log");
    EXPECT_NE(read_text(dir / "log").find(word), std::string::npos)
        << arguments << "\n" << read_text(dir / "log");
  };
  expect_input_error(hydro(case_file, dir / "o", "--set hydro.cells=2"), "hydro.cells");
  expect_input_error(hydro(case_file, dir / "o", "--set hydro.initial=spiral"), "hydro.initial");
  expect_input_error(hydro(case_file, dir / "o", "--set hydro.transport=garzo-dufty"),
                     "garzo-dufty");
  expect_input_error(hydro(case_file, dir / "o", "-- -hydro_limiter superbee"), "hydro_limiter");
  expect_input_error(hydro(case_file, dir / "o", "-- ts_type rk"), "ts_type");
  expect_input_error(hydro(case_file, dir / "o", "--resume"), "checkpoint");
  expect_input_error(hydro(case_file, dir / "o", "--set hydro.initial=file "
                                                 "--set hydro.initial_file=/nonexistent.h5"),
                     "initial_file");
  // A fields file of the wrong size.
  {
    auto file = freecool::h5::File::create(dir / "small.h5", "");
    const std::vector<double> nu(10, 0.057), u(20, 0.0), T(10, 1.0);
    file.write("packing_fraction", nu);
    file.write("velocity", u, 10, 2);
    file.write("granular_temperature", T);
    file.commit();
  }
  expect_input_error(hydro(case_file, dir / "o",
                           "--set hydro.initial=file --set hydro.initial_file=" +
                               (dir / "small.h5").string()),
                     "packing_fraction");
}

TEST(HydroCommand, TwoMpiRanksEqualSerialToTenDigits) {
  for (int dimension : {2, 3}) {
    const auto dir = scratch("mpi" + std::to_string(dimension));
    const auto case_file =
        write_case(dir);
    const std::string set = "--set system.dimension=" + std::to_string(dimension) +
                            (dimension == 3 ? " --set hydro.cells=8 --set system.particles=2000" : "");
    ASSERT_EQ(run(hydro(case_file, dir / "serial", set), dir / "log1"), 0)
        << read_text(dir / "log1");
    ASSERT_EQ(run("mpirun --allow-run-as-root --oversubscribe -n 2 " +
                      hydro(case_file, dir / "parallel", set),
                  dir / "log2"),
              0)
        << read_text(dir / "log2");
    EXPECT_NE(read_text(dir / "log2").find("2 MPI rank(s)"), std::string::npos)
        << read_text(dir / "log2");
    EXPECT_LT(final_field_difference(dir / "serial" / "hydro.h5", dir / "parallel" / "hydro.h5"),
              1e-10);
    freecool::h5::InputFile a(dir / "serial" / "hydro.h5"), b(dir / "parallel" / "hydro.h5");
    const auto Ta = a.read_doubles("timeseries/granular_temperature");
    const auto Tb = b.read_doubles("timeseries/granular_temperature");
    ASSERT_EQ(Ta.size(), Tb.size());
    for (std::size_t i = 0; i < Ta.size(); ++i) EXPECT_NEAR(Ta[i], Tb[i], 1e-10 * Ta[i]);
  }
}

TEST(HydroCommand, ResumedRunEndsWhereTheUninterruptedRunEnds) {
  const auto dir = scratch("resume");
  const auto case_file = write_case(dir);
  ASSERT_EQ(run(hydro(case_file, dir / "whole"), dir / "log1"), 0) << read_text(dir / "log1");
  // Stop early (at T <= 0.5), which leaves a checkpoint; then resume with the original keys.
  ASSERT_EQ(run(hydro(case_file, dir / "parts", "--set run.stop_temperature=0.5"), dir / "log2"),
            0)
      << read_text(dir / "log2");
  ASSERT_TRUE(fs::exists(dir / "parts" / "hydro.checkpoint.h5")) << read_text(dir / "log2");
  ASSERT_EQ(run(hydro(case_file, dir / "parts", "--resume"), dir / "log3"), 0)
      << read_text(dir / "log3");
  EXPECT_LT(final_field_difference(dir / "whole" / "hydro.h5", dir / "parts" / "hydro.h5"),
            1e-12);
  EXPECT_FALSE(fs::exists(dir / "parts" / "hydro.checkpoint.h5"));
}

TEST(HydroCommand, FieldsFromAFileRestartTheSameEvolution) {
  const auto dir = scratch("file");
  const auto case_file = write_case(dir);
  ASSERT_EQ(run(hydro(case_file, dir / "original"), dir / "log1"), 0) << read_text(dir / "log1");
  // Copy the initial snapshot (tau = 0) into a fields file of the documented layout.
  {
    freecool::h5::InputFile original(dir / "original" / "hydro.h5");
    const auto first = original.open_group("fields/0000");
    auto file = freecool::h5::File::create(dir / "initial.h5", "");
    file.write("packing_fraction", first.read_doubles("packing_fraction"));
    file.write("velocity", first.read_doubles("velocity"), 1024, 2);
    file.write("granular_temperature", first.read_doubles("granular_temperature"));
    file.commit();
  }
  ASSERT_EQ(run(hydro(case_file, dir / "restarted",
                      "--set hydro.initial=file --set hydro.initial_file=" +
                          (dir / "initial.h5").string()),
                dir / "log2"),
            0)
      << read_text(dir / "log2");
  EXPECT_LT(final_field_difference(dir / "original" / "hydro.h5", dir / "restarted" / "hydro.h5"),
            1e-12);
}

}  // namespace

namespace {

// Every dataset under /timeseries and /fields of two hydro.h5 files, bit for bit.
void expect_same_results(const fs::path& a, const fs::path& b) {
  freecool::h5::InputFile fa(a), fb(b);
  const auto ta = fa.open_group("timeseries"), tb = fb.open_group("timeseries");
  ASSERT_EQ(ta.children(), tb.children());
  for (const auto& name : ta.children())
    EXPECT_EQ(ta.read_doubles(name), tb.read_doubles(name)) << "timeseries/" << name;
  const auto ga = fa.open_group("fields"), gb = fb.open_group("fields");
  ASSERT_EQ(ga.children(), gb.children());
  for (const auto& snapshot : ga.children()) {
    const auto sa = ga.open_group(snapshot), sb = gb.open_group(snapshot);
    EXPECT_EQ(sa.read_double_attribute("tau"), sb.read_double_attribute("tau")) << snapshot;
    for (const char* name : {"packing_fraction", "velocity", "granular_temperature"})
      EXPECT_EQ(sa.read_doubles(name), sb.read_doubles(name)) << snapshot << "/" << name;
  }
}

// Starts `command` (through the shell, `exec`ed so that the pid is the command's), waits
// until `ready` exists plus `delay`, sends `signal`, and returns the exit status.
int signal_when_ready(const std::string& command, const fs::path& ready, int signal,
                      std::chrono::milliseconds delay) {
  const pid_t child = fork();
  if (child == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(ready) && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(delay);
  kill(child, signal);
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
}

TEST(HydroCommand, SignalledRunLeavesACheckpointAndResumesBitIdentically) {
  for (int signal : {SIGTERM, SIGINT}) {
    const auto dir = scratch("signal" + std::to_string(signal));
    const auto case_file = write_case(dir, "");
    const std::string set = "--set run.stop_tau=20 --set hydro.cells=96";
    ASSERT_EQ(run(hydro(case_file, dir / "whole", set), dir / "log1"), 0)
        << read_text(dir / "log1");
    const auto log = dir / "log2";
    const int status = signal_when_ready(hydro(case_file, dir / "parts", set) + " > " +
                                             log.string() + " 2>&1",
                                         dir / "parts" / "hydro.h5.partial", signal,
                                         std::chrono::milliseconds(300));
    ASSERT_EQ(status, 128 + signal) << read_text(log);
    EXPECT_NE(read_text(log).find("checkpoint written"), std::string::npos) << read_text(log);
    ASSERT_TRUE(fs::exists(dir / "parts" / "hydro.checkpoint.h5")) << read_text(log);
    EXPECT_FALSE(fs::exists(dir / "parts" / "hydro.h5"));
    ASSERT_EQ(run(hydro(case_file, dir / "parts", set + " --resume"), dir / "log3"), 0)
        << read_text(dir / "log3");
    expect_same_results(dir / "whole" / "hydro.h5", dir / "parts" / "hydro.h5");
    EXPECT_FALSE(fs::exists(dir / "parts" / "hydro.checkpoint.h5"));
  }
}

TEST(HydroCommand, TooLargePerturbationNamesTheValueAndTheAdmissibleBound) {
  const auto dir = scratch("perturbation");
  const auto case_file = write_case(dir, "");
  EXPECT_EQ(run(hydro(case_file, dir / "o", "--set hydro.perturbation=0.45"), dir / "log"), 2)
      << read_text(dir / "log");
  const auto text = read_text(dir / "log");
  // 2D, |m| <= 4: 24 modes; the worst sum of unit-RMS modes is sqrt(2 x 24) times the RMS.
  EXPECT_NE(text.find("hydro.perturbation = 0.45"), std::string::npos) << text;
  EXPECT_NE(text.find("1/sqrt(2 x 24 modes) = 0.1443"), std::string::npos) << text;
}

TEST(HydroCommand, FullDiskEndsWithTheOsErrorAndKeepsTheCheckpoint) {
  const auto dir = scratch("full");
  const auto case_file = write_case(dir, "");
  const std::string set = "--set run.checkpoint_wall_seconds=0.01";
  // Small limits fail the first result writes, larger ones a later checkpoint.
  for (long long limit : {3000LL, 60000LL, 300000LL}) {
    const auto out = dir / ("out" + std::to_string(limit));
    fs::create_directories(out);
    const std::string environment =
        // Under AddressSanitizer the injector is preloaded before its runtime: allowed so.
        std::string("ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0 ") +
        "LD_PRELOAD=" + FREECOOL_FAIL_WRITES_LIBRARY + " FREECOOL_FAIL_WRITES_UNDER=" +
        out.string() + " FREECOOL_FAIL_WRITES_AFTER_BYTES=" + std::to_string(limit) + " ";
    const auto log = dir / ("log" + std::to_string(limit));
    EXPECT_EQ(run(environment + hydro(case_file, out, set), log), 1) << read_text(log);
    const auto text = read_text(log);
    EXPECT_NE(text.find("failed: No space left on device"), std::string::npos) << text;
    EXPECT_EQ(text.find("Segmentation"), std::string::npos) << text;
    EXPECT_FALSE(fs::exists(out / "hydro.h5"));
    for (const auto& entry : fs::directory_iterator(out))  // no half-written checkpoint left
      EXPECT_EQ(entry.path().string().find("checkpoint.h5."), std::string::npos) << entry.path();
    if (text.find("is kept") == std::string::npos) continue;
    // A checkpoint written before the disk filled up: the run continues from it.
    ASSERT_EQ(run(hydro(case_file, out, "--resume"), dir / "resume"), 0)
        << read_text(dir / "resume");
  }
}

bool can_create_a_file(const fs::path& folder) {
  const auto probe = folder / ("probe_" + std::to_string(getpid()));
  const int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) return false;
  close(fd);
  unlink(probe.c_str());
  return true;
}

TEST(HydroCommand, ReadOnlyOutputFolderExitsTwoBeforeTheRun) {
  const auto dir = scratch("readonly");
  const auto case_file = write_case(dir, "");
  fs::path folder = dir / "locked";
  fs::create_directories(folder);
  fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec);
  if (can_create_a_file(folder)) folder = "/sys";  // root writes anywhere but there
  ASSERT_FALSE(can_create_a_file(folder)) << "no read-only folder to test with";
  const auto started = std::chrono::steady_clock::now();
  // A long run: found at once, not after the run.
  EXPECT_EQ(run(hydro(case_file, folder, "--set run.stop_tau=1000 --set hydro.cells=256"),
                dir / "log"),
            2)
      << read_text(dir / "log");
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(30));
  const auto text = read_text(dir / "log");
  // The run folder's lock (created first) or the hydro's own check names the folder.
  EXPECT_TRUE(text.find("run folder '" + folder.string() + "'") != std::string::npos ||
              text.find("output folder " + folder.string() + " is not writable") !=
                  std::string::npos)
      << text;
  EXPECT_TRUE(text.find("denied") != std::string::npos ||
              text.find("not permitted") != std::string::npos ||
              text.find("Read-only") != std::string::npos)
      << text;
  fs::permissions(dir / "locked", fs::perms::owner_all);
}

}  // namespace

// A grid too large for the machine (FREECOOL_AVAILABLE_MEMORY_BYTES stands in for it) or a
// folder without room for the first checkpoint is refused before any work, naming why.
TEST(HydroCommand, GridLargerThanTheMachineIsRefusedAtLoad) {
  const auto dir = scratch("machine");
  const auto case_file = write_case(dir, "");
  // 1024^2 cells x 4 fields x 170 bytes: about 713 MB, with the 50 MB of the program 763 MB.
  EXPECT_EQ(run("FREECOOL_AVAILABLE_MEMORY_BYTES=2e8 " +
                    hydro(case_file, dir / "big", "--set hydro.cells=1024"),
                dir / "log"),
            2)
      << read_text(dir / "log");
  auto text = read_text(dir / "log");
  EXPECT_NE(text.find("key 'hydro.cells' = 1024: the run needs about 763 MB of memory, and this "
                      "machine has 200 MB available"),
            std::string::npos)
      << text;
  EXPECT_EQ(run("FREECOOL_FREE_DISK_BYTES=1000 " + hydro(case_file, dir / "full"), dir / "log"), 2);
  text = read_text(dir / "log");
  EXPECT_NE(text.find((dir / "full").string() + " has 1 kB free, and the first checkpoint "
                      "(hydro.checkpoint.h5) needs about"),
            std::string::npos)
      << text;
}
