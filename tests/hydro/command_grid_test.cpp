// `freecool hydro` and the grid: hydro.cells = "auto" resolved to the closed-form count of mean
// free paths; the local Knudsen number in /timeseries equal to lambda(nu)/h of the closed form;
// one warning when the cells are finer than lambda at the mean density (and none otherwise);
// unknown PETSc options after '--' refused with exit 2 before the run starts; the progress
// line with an ETA.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "command_test_support.hpp"
#include "core/h5.hpp"
#include "hydro_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace freecool;
constexpr double pi = std::numbers::pi;

const std::string executable = FREECOOL_EXECUTABLE;

namespace support = freecool::hydro::testing;

fs::path scratch(const std::string& name) { return support::scratch("grid", name); }

// The paper's 2D system (L = 297, lambda = 4.443), a short run.
fs::path write_case(const fs::path& dir) {
  return support::write_case_file(dir, R"(
[system]
dimension = 2
particles = 6400
packing_fraction = 0.057
restitution = 0.9
[run]
stop_tau = 0.05
[output]
samples_per_decade = 5
[hydro]
cells = "auto"
initial = "random"
perturbation = 0.01
)");
}

using support::read_text;

// Runs `freecool hydro CASE --out DIR REST`; stdout and stderr to separate files.
int run_hydro_command(const fs::path& dir, const std::string& rest) {
  const std::string command = executable + " hydro " + (dir / "case.toml").string() + " --out " +
                              (dir / "out").string() + " " + rest + " > " +
                              (dir / "stdout").string() + " 2> " + (dir / "stderr").string();
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::size_t count(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

double henderson(double nu) { return (1.0 - 7.0 * nu / 16.0) / ((1.0 - nu) * (1.0 - nu)); }

// lambda = 1/(2 sqrt(2) n g) for disks (Chapman & Cowling), n = 4 nu / pi.
double mean_free_path_2d(double nu) {
  return 1.0 / (2.0 * std::sqrt(2.0) * (4.0 * nu / pi) * henderson(nu));
}

}  // namespace

TEST(HydroGrid, AutoIsFloorOfBoxOverMeanFreePathAndNoWarning) {
  const auto dir = scratch("auto");
  write_case(dir);
  ASSERT_EQ(run_hydro_command(dir, ""), 0) << read_text(dir / "stderr");
  const double L = std::sqrt(6400.0 * pi / (4.0 * 0.057));
  const int expected = int(std::floor(L / mean_free_path_2d(0.057)));
  EXPECT_EQ(expected, 66);
  h5::InputFile file(dir / "out" / "hydro.h5");
  const auto fields = file.open_group("fields");
  const auto first = fields.open_group(fields.children().front());
  EXPECT_EQ(first.shape("packing_fraction"),
            (std::vector<hsize_t>{hsize_t(expected) * hsize_t(expected)}));
  const std::string err = read_text(dir / "stderr");
  EXPECT_NE(err.find("\"auto\": 66 cells"), std::string::npos) << err;
  EXPECT_EQ(err.find("warning"), std::string::npos) << err;
  // lambda(nu0)/h < 1; the random field's dilute cells reach a little above it.
  for (double kn : file.read_doubles("timeseries/min_knudsen_number")) EXPECT_LT(kn, 1.0);
}

TEST(HydroGrid, CellsFinerThanTheMeanFreePathWarnOnce) {
  const auto dir = scratch("fine");
  write_case(dir);
  ASSERT_EQ(run_hydro_command(dir, "--set hydro.cells=128"), 0) << read_text(dir / "stderr");
  const std::string err = read_text(dir / "stderr");
  EXPECT_EQ(count(err, "warning: cells are smaller than the mean free path"), 1u) << err;
  EXPECT_NE(err.find("hydro.cells"), std::string::npos) << err;
}

// A homogeneous state: every cell at nu0, so min = max = lambda(nu0)/h, h = L/cells.
TEST(HydroGrid, KnudsenColumnsAreMeanFreePathOverCellSide) {
  const auto c = hydro::testing::make_case({"hydro.cells=16", "run.stop_tau=0.1"});
  const auto summary = hydro::run_hydro(c, hydro::testing::quiet_options());
  const double h = c.box_side() / 16.0;
  const auto& s = summary.timeseries;
  ASSERT_EQ(s.max_knudsen_number.size(), s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s.max_knudsen_number[i], mean_free_path_2d(0.057) / h, 1e-9);
    EXPECT_NEAR(s.min_knudsen_number[i], mean_free_path_2d(0.057) / h, 1e-9);
  }
  // A random field: the densest cell has the shortest path.
  const auto random = hydro::run_hydro(
      hydro::testing::make_case({"hydro.cells=16", "run.stop_tau=0.1", "hydro.initial=random",
                                 "hydro.perturbation=0.1"}),
      hydro::testing::quiet_options());
  const auto& r = random.timeseries;
  EXPECT_NEAR(r.min_knudsen_number.back(), mean_free_path_2d(r.max_packing_fraction.back()) / h,
              1e-9);
  EXPECT_NEAR(r.max_knudsen_number.back(), mean_free_path_2d(r.min_packing_fraction.back()) / h,
              1e-9);
}

TEST(HydroGrid, UnresolvedAutoIsAnInputErrorInTheLibrary) {
  const auto c = hydro::testing::make_case({"hydro.cells=auto"});
  EXPECT_THROW(hydro::run_hydro(c, hydro::testing::quiet_options()), InputError);
}

TEST(HydroCommandInput, BadGridKeysExitTwoNamingTheKey) {
  const auto dir = scratch("badkeys");
  write_case(dir);
  for (const auto& [set, key] :
       std::vector<std::pair<std::string, std::string>>{
           {"hydro.cells=automatic", "hydro.cells"},
           {"hydro.cells=0", "hydro.cells"},
           {"hydro.mean_free_paths_per_cell=0.5", "hydro.mean_free_paths_per_cell"}}) {
    EXPECT_EQ(run_hydro_command(dir, "--set " + set), 2) << set;
    EXPECT_NE(read_text(dir / "stderr").find(key), std::string::npos) << read_text(dir / "stderr");
  }
}

// Checked after set-up, before the first step: a long run fails at once and leaves no result.
TEST(HydroCommandInput, UnknownPetscOptionsExitTwoBeforeTheRun) {
  const auto dir = scratch("options");
  write_case(dir);
  EXPECT_EQ(run_hydro_command(dir, "--set run.stop_tau=1000 -- -ts_tyep rk -hydro_limiter minmod -bogus 3"), 2);
  const std::string err = read_text(dir / "stderr");
  EXPECT_NE(err.find("unknown PETSc options"), std::string::npos) << err;
  EXPECT_NE(err.find("-ts_tyep"), std::string::npos) << err;
  EXPECT_NE(err.find("-bogus"), std::string::npos) << err;
  const auto list_start = err.find("after '--': ");
  const std::string list = err.substr(list_start, err.find(" (", list_start) - list_start);
  EXPECT_EQ(list.find("-hydro_limiter"), std::string::npos) << err;  // a known one is not named
  EXPECT_FALSE(fs::exists(dir / "out" / "hydro.h5.partial"));
  EXPECT_FALSE(fs::exists(dir / "out" / "hydro.h5"));
  // Options the set-up reads, and one PETSc reads at start-up, pass.
  EXPECT_EQ(run_hydro_command(dir, "-- -ts_type ssp -hydro_limiter minmod -malloc_dump"), 0)
      << read_text(dir / "stderr");
}

TEST(HydroCommandProgress, LineWithEtaAndTheFinalDuration) {
  const auto dir = scratch("progress");
  write_case(dir);
  ASSERT_EQ(run_hydro_command(dir, ""), 0) << read_text(dir / "stderr");
  const std::string err = read_text(dir / "stderr");
  // Not a terminal: the first update and the final line, one per line.
  EXPECT_NE(err.find("hydro: tau "), std::string::npos) << err;
  EXPECT_NE(err.find(" ETA "), std::string::npos) << err;
  EXPECT_NE(err.find("done in "), std::string::npos) << err;
  EXPECT_EQ(err.find("\r"), std::string::npos) << err;
}
