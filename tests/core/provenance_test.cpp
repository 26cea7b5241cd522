// The provenance and units of result files (core/provenance.hpp, core/units.hpp): every
// attribute equals what it records, independently read here — the library versions from
// their headers' macros (FFTW's from the library's own version string), the git commit from
// `git rev-parse HEAD` of the source tree ("unknown" outside a git checkout), the host from
// gethostname, the command line from this process; the units table of named datasets.
#include <gtest/gtest.h>
#include <H5public.h>
#include <fftw3.h>
#include <petscversion.h>
#include <sundials/sundials_config.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "support/source_commit.hpp"
#include "core/h5.hpp"
#include "core/provenance.hpp"
#include "core/units.hpp"
#include "core/version.hpp"

namespace freecool {
namespace {

namespace fs = std::filesystem;

std::string expected_commit() {
  return freecool::testing::expected_commit(FREECOOL_SOURCE_DIR);
}

TEST(Provenance, EveryResultFileRecordsWhereItCameFrom) {
  const auto path = fs::temp_directory_path() / ("freecool_provenance_" + std::to_string(getpid()) + ".h5");
  {
    auto file = h5::File::create(path, "case text");
    file.commit();
  }
  h5::InputFile file(path);
  EXPECT_EQ(file.read_string_attribute("case"), "case text");
  EXPECT_EQ(file.read_string_attribute("freecool_version"), freecool::version);
  EXPECT_EQ(file.read_string_attribute("git_commit"), expected_commit());
  EXPECT_EQ(file.read_string_attribute("petsc_version"),
            std::to_string(PETSC_VERSION_MAJOR) + "." + std::to_string(PETSC_VERSION_MINOR) +
                "." + std::to_string(PETSC_VERSION_SUBMINOR));
  EXPECT_EQ(file.read_string_attribute("sundials_version"), SUNDIALS_VERSION);
  EXPECT_EQ(file.read_string_attribute("hdf5_version"),
            std::to_string(H5_VERS_MAJOR) + "." + std::to_string(H5_VERS_MINOR) + "." +
                std::to_string(H5_VERS_RELEASE));
  // fftw_version is "fftw-3.3.10-sse2-avx" or the like.
  const std::string fftw = ::fftw_version;  // the library's, not freecool::fftw_version
  EXPECT_EQ(fftw.rfind("fftw-" + file.read_string_attribute("fftw_version"), 0), 0u) << fftw;
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  EXPECT_EQ(file.read_string_attribute("host"), host);
  const std::string line = file.read_string_attribute("command_line");
  EXPECT_NE(line.find("core_provenance_test"), std::string::npos) << line;
  EXPECT_EQ(line, provenance::command_line());
  EXPECT_EQ(file.read_string_attribute("created").size(), std::string("2026-01-01T00:00:00Z").size());
  fs::remove(path);
}

TEST(Provenance, AReopenedFileKeepsItsCreationTime) {
  const auto path = fs::temp_directory_path() / ("freecool_provenance_re_" + std::to_string(getpid()) + ".h5");
  {
    auto file = h5::File::create(path, "first");
    file.attribute("created", "2000-01-01T00:00:00Z");  // as if made long ago
    file.commit();
  }
  {
    auto file = h5::File::reopen(path, "second", h5::File::Partial::remove);
    file.commit();
  }
  h5::InputFile file(path);
  EXPECT_EQ(file.read_string_attribute("created"), "2000-01-01T00:00:00Z");
  EXPECT_EQ(file.read_string_attribute("case"), "second");
  EXPECT_EQ(file.read_string_attribute("git_commit"), expected_commit());
  fs::remove(path);
}

TEST(Units, NamedDatasetsHaveTheirReducedUnits) {
  EXPECT_EQ(units::of("/timeseries/time"), "d sqrt(m/T0)");
  EXPECT_EQ(units::of("/timeseries/tau"), "1");
  EXPECT_EQ(units::of("/fields/0003/velocity"), "sqrt(T0/m)");
  EXPECT_EQ(units::of("/snapshots/0000/position"), "d");
  EXPECT_EQ(units::of("/timeseries/pressure"), "T0/d^D");
  EXPECT_EQ(units::of("/timeseries/momentum"), "sqrt(m T0)");
  EXPECT_EQ(units::of("/modes/dispersion/shear"), "1/s (s: collisions per particle)");
  EXPECT_EQ(units::of("/kurtosis/component"), "1");
  EXPECT_EQ(units::of("/no/such_dataset"), "");
}

TEST(Units, EachNewDatasetCarriesItsUnits) {
  const auto path = fs::temp_directory_path() / ("freecool_units_" + std::to_string(getpid()) + ".h5");
  {
    auto file = h5::File::create(path, "case");
    auto series = file.create_group("timeseries");
    series.create_series("time").append(1.0);
    series.write("granular_temperature", std::vector<double>{1.0});
    file.commit();
  }
  h5::InputFile file(path);
  const auto series = file.open_group("timeseries");
  const hid_t time = H5Dopen2(series.id(), "time", H5P_DEFAULT);
  const hid_t temperature = H5Dopen2(series.id(), "granular_temperature", H5P_DEFAULT);
  EXPECT_GT(H5Aexists(time, "units"), 0);
  EXPECT_GT(H5Aexists(temperature, "units"), 0);
  H5Dclose(temperature);
  H5Dclose(time);
  fs::remove(path);
}

}  // namespace
}  // namespace freecool
