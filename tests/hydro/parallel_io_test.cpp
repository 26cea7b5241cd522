// Collective output of `freecool hydro` (hydro/fields_io.hpp, hydro/checkpoint.hpp): a
// checkpoint written on 2 ranks resumes serially and on 2 ranks, a serial one on 2 ranks, and
// each ends where the uninterrupted serial run ends (to round-off, as 2 ranks equal 1); an
// initial field file read on 2 ranks
// restarts the same evolution, and a bad value in the block of rank 1 is exit 2 naming its
// index in the grid.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "command_test_support.hpp"
#include "core/h5.hpp"

namespace {

namespace fs = std::filesystem;

const std::string executable = FREECOOL_EXECUTABLE;
const std::string mpirun = "mpirun --allow-run-as-root --oversubscribe -n 2 ";

namespace support = freecool::hydro::testing;

fs::path scratch(const std::string& name) { return support::scratch("parallel_io", name); }

fs::path write_case(const fs::path& dir) {
  return support::write_case_file(dir, support::random_case_text);
}

using support::read_text;
int run(const std::string& arguments, const fs::path& log) {
  return support::run_logged(arguments, log);
}

std::string hydro(const fs::path& case_file, const fs::path& out, const std::string& rest = "") {
  return executable + " hydro " + case_file.string() + " --out " + out.string() + " " + rest;
}

// Largest difference of the last snapshot's fields and the last sample of two hydro.h5 files
// (a run stopped and resumed holds the extra sample and snapshot of its stop).
double final_difference(const fs::path& a, const fs::path& b) {
  freecool::h5::InputFile fa(a), fb(b);
  double worst = 0.0;
  const auto ga = fa.open_group("fields"), gb = fb.open_group("fields");
  const auto sa = ga.open_group(ga.children().back()), sb = gb.open_group(gb.children().back());
  EXPECT_EQ(sa.read_double_attribute("tau"), sb.read_double_attribute("tau"));
  for (const char* name : {"packing_fraction", "velocity", "granular_temperature"}) {
    const auto x = sa.read_doubles(name), y = sb.read_doubles(name);
    EXPECT_EQ(x.size(), y.size()) << name;
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
      worst = std::max(worst, std::abs(x[i] - y[i]));
  }
  for (const char* name : {"tau", "granular_temperature", "density_variance"}) {
    const auto x = fa.read_doubles(std::string("timeseries/") + name);
    const auto y = fb.read_doubles(std::string("timeseries/") + name);
    worst = std::max(worst, std::abs(x.back() - y.back()));
  }
  return worst;
}

TEST(HydroParallelIo, ACheckpointResumesOnAnotherNumberOfRanks) {
  const auto dir = scratch("resume");
  const auto case_file = write_case(dir);
  ASSERT_EQ(run(hydro(case_file, dir / "whole"), dir / "log1"), 0) << read_text(dir / "log1");
  // Two ranks stop early (T <= 0.5) and leave a checkpoint.
  ASSERT_EQ(run(mpirun + hydro(case_file, dir / "parts1", "--set run.stop_temperature=0.5"),
                dir / "log2"),
            0)
      << read_text(dir / "log2");
  ASSERT_TRUE(fs::exists(dir / "parts1" / "hydro.checkpoint.h5")) << read_text(dir / "log2");
  fs::copy(dir / "parts1", dir / "parts2", fs::copy_options::recursive);
  ASSERT_EQ(run(hydro(case_file, dir / "parts1", "--resume"), dir / "log3"), 0)
      << read_text(dir / "log3");
  ASSERT_EQ(run(mpirun + hydro(case_file, dir / "parts2", "--resume"), dir / "log4"), 0)
      << read_text(dir / "log4");
  EXPECT_LT(final_difference(dir / "whole" / "hydro.h5", dir / "parts1" / "hydro.h5"), 1e-10);
  EXPECT_LT(final_difference(dir / "whole" / "hydro.h5", dir / "parts2" / "hydro.h5"), 1e-10);
  EXPECT_FALSE(fs::exists(dir / "parts2" / "hydro.checkpoint.h5"));
  // And the other way: a serial checkpoint resumed on 2 ranks.
  ASSERT_EQ(run(hydro(case_file, dir / "parts3", "--set run.stop_temperature=0.5"), dir / "log5"),
            0)
      << read_text(dir / "log5");
  ASSERT_EQ(run(mpirun + hydro(case_file, dir / "parts3", "--resume"), dir / "log6"), 0)
      << read_text(dir / "log6");
  EXPECT_LT(final_difference(dir / "whole" / "hydro.h5", dir / "parts3" / "hydro.h5"), 1e-10);
}

TEST(HydroParallelIo, AFieldFileIsReadByEachRankAndABadCellNamedByItsIndex) {
  const auto dir = scratch("initial");
  const auto case_file = write_case(dir);
  ASSERT_EQ(run(mpirun + hydro(case_file, dir / "original"), dir / "log1"), 0)
      << read_text(dir / "log1");
  std::vector<double> nu, u, T;
  {
    freecool::h5::InputFile original(dir / "original" / "hydro.h5");
    const auto first = original.open_group("fields/0000");
    nu = first.read_doubles("packing_fraction");
    u = first.read_doubles("velocity");
    T = first.read_doubles("granular_temperature");
  }
  const auto write_fields = [&](const fs::path& path, const std::vector<double>& packing) {
    auto file = freecool::h5::File::create(path, "");
    file.write("packing_fraction", packing);
    file.write("velocity", u, 1024, 2);
    file.write("granular_temperature", T);
    file.commit();
  };
  write_fields(dir / "initial.h5", nu);
  const std::string from_file = "--set hydro.initial=file --set hydro.initial_file=";
  ASSERT_EQ(run(mpirun + hydro(case_file, dir / "restarted", from_file + (dir / "initial.h5").string()),
                dir / "log2"),
            0)
      << read_text(dir / "log2");
  EXPECT_LT(final_difference(dir / "original" / "hydro.h5", dir / "restarted" / "hydro.h5"),
            1e-12);
  // Cell (5, 30), in the upper half of the grid, which is not rank 0's on 2 ranks.
  auto bad = nu;
  bad[30 * 32 + 5] = -0.25;
  write_fields(dir / "bad.h5", bad);
  EXPECT_EQ(run(mpirun + hydro(case_file, dir / "refused", from_file + (dir / "bad.h5").string()),
                dir / "log3"),
            2)
      << read_text(dir / "log3");
  EXPECT_NE(read_text(dir / "log3").find("packing_fraction[965] = -0.25"), std::string::npos)
      << read_text(dir / "log3");
}

}  // namespace
