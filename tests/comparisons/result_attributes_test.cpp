// Every kind of result file carries its provenance and units (core/provenance.hpp,
// core/units.hpp, interface.md "Result files"): `freecool compare` (theory.h5, particles.h5,
// hydro.h5, hydro_initial.h5, stability.h5, comparison.h5) and `freecool sweep` (sweep.h5) on
// small cases; each file's root attributes against independent sources (the headers' version
// macros, FFTW's own version string, `git rev-parse HEAD`, gethostname), a `units` attribute
// on every numeric dataset, a dimension scale on each file's time series, and the box of each
// particle snapshot against L = (N V_1 / nu)^(1/D).
#include <gtest/gtest.h>
#include <H5public.h>
#include <fftw3.h>
#include <hdf5_hl.h>
#include <petscversion.h>
#include <sundials/sundials_config.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "support/source_commit.hpp"
#include "core/h5.hpp"

namespace fs = std::filesystem;

namespace {

const std::string executable = FREECOOL_EXECUTABLE;
const fs::path source = FREECOOL_SOURCE_DIR;

std::string expected_commit() { return freecool::testing::expected_commit(source); }

std::string version(int major, int minor, int patch) {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

// A string attribute of the dataset at `path` (core/h5 reads attributes of any object).
std::string dataset_attribute(const freecool::h5::Group& file, const std::string& path,
                              const std::string& name) {
  const freecool::h5::Group dataset(
      freecool::h5::Handle(H5Dopen2(file.id(), path.c_str(), H5P_DEFAULT)));
  return dataset.has_attribute(name) ? dataset.read_string_attribute(name) : "";
}

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const char* const small_case = R"([system]
dimension = 2
particles = 400
packing_fraction = 0.0578
restitution = 0.9
[potential]
phi = 1e-3
[preparation]
seed = 3
equilibration_collisions = 10
[run]
stop_tau = 1.0
[output]
samples_per_decade = 5
snapshots_tau = [0, 1]
[hydro]
cells = 16
)";

// The compare and sweep outputs, made once for every test of this file.
class ResultFiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    directory() = fs::temp_directory_path() / ("freecool_result_attributes_" + std::to_string(getpid()));
    fs::remove_all(directory());
    fs::create_directories(directory());
    std::ofstream(directory() / "small.toml") << small_case;
    std::ofstream(directory() / "sweep.toml") << R"(case = "small.toml"
restitution = [0.7, 0.95]
phi = [-1e-3]
set = ["run.stop_tau=1"]
snapshots_per_decade = 3
[diagram]
critical_restitution = 0.97
)";
    const auto d = directory().string();
    status() = shell(executable + " compare " + d + "/small.toml --out " + d + "/compare > " + d +
                     "/compare.log 2>&1") *
                   10 +
               shell(executable + " sweep " + d + "/sweep.toml --out " + d + "/sweep > " + d +
                     "/sweep.log 2>&1");
  }
  static void TearDownTestSuite() { fs::remove_all(directory()); }
  static fs::path& directory() {
    static fs::path path;
    return path;
  }
  static int& status() {
    static int value = -1;
    return value;
  }
  void SetUp() override { ASSERT_EQ(status(), 0) << "see " << directory(); }
};

std::vector<fs::path> every_result_file(const fs::path& directory) {
  return {directory / "compare" / "theory.h5",     directory / "compare" / "particles.h5",
          directory / "compare" / "hydro.h5",      directory / "compare" / "hydro_initial.h5",
          directory / "compare" / "stability.h5",  directory / "compare" / "comparison.h5",
          directory / "sweep" / "sweep.h5"};
}

void expect_provenance(const fs::path& directory) {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  const std::string fftw = ::fftw_version;  // "fftw-3.3.10-sse2-avx" or the like
  for (const auto& path : every_result_file(directory)) {
    SCOPED_TRACE(path.string());
    const freecool::h5::InputFile file(path);
    EXPECT_EQ(file.read_string_attribute("git_commit"), expected_commit());
    EXPECT_EQ(file.read_string_attribute("petsc_version"),
              version(PETSC_VERSION_MAJOR, PETSC_VERSION_MINOR, PETSC_VERSION_SUBMINOR));
    EXPECT_EQ(file.read_string_attribute("sundials_version"), SUNDIALS_VERSION);
    EXPECT_EQ(file.read_string_attribute("hdf5_version"),
              version(H5_VERS_MAJOR, H5_VERS_MINOR, H5_VERS_RELEASE));
    EXPECT_EQ(fftw.rfind("fftw-" + file.read_string_attribute("fftw_version") + "-", 0), 0u)
        << fftw;
    EXPECT_EQ(file.read_string_attribute("host"), host);
    EXPECT_NE(file.read_string_attribute("command_line").find(executable), std::string::npos);
    EXPECT_TRUE(file.has_attribute("created"));
    EXPECT_TRUE(file.has_attribute("freecool_version"));
  }
}

// Every dataset below `group`: numeric ones without `units` go to `missing`.
void collect_missing_units(hid_t group, std::vector<std::string>& missing, int& datasets) {
  struct Visit {
    std::vector<std::string>* missing;
    int* datasets;
  } visit{&missing, &datasets};
  H5Ovisit(
      group, H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t object, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        auto* v = static_cast<Visit*>(data);
        if (info->type != H5O_TYPE_DATASET) return 0;
        const hid_t dataset = H5Dopen2(object, name, H5P_DEFAULT);
        const hid_t type = H5Dget_type(dataset);
        const bool text = H5Tget_class(type) == H5T_STRING;
        ++*v->datasets;
        if (!text && H5Aexists(dataset, "units") <= 0) v->missing->push_back(name);
        H5Tclose(type);
        H5Dclose(dataset);
        return 0;
      },
      &visit);
}

void expect_units(const fs::path& directory) {
  for (const auto& path : every_result_file(directory)) {
    SCOPED_TRACE(path.string());
    const freecool::h5::InputFile file(path);
    std::vector<std::string> missing;
    int datasets = 0;
    collect_missing_units(file.id(), missing, datasets);
    EXPECT_GT(datasets, 0);
    EXPECT_TRUE(missing.empty()) << missing.size() << " without units, e.g. " << missing.front();
  }
  const freecool::h5::InputFile hydro(directory / "compare" / "hydro.h5");
  EXPECT_EQ(dataset_attribute(hydro, "timeseries/time", "units"), "d sqrt(m/T0)");
  EXPECT_EQ(dataset_attribute(hydro, "timeseries/granular_temperature", "units"), "T0");
  EXPECT_EQ(dataset_attribute(hydro, "fields/0000/velocity", "units"), "sqrt(T0/m)");
  const freecool::h5::InputFile particles(directory / "compare" / "particles.h5");
  EXPECT_EQ(dataset_attribute(particles, "snapshots/0000/position", "units"), "d");
}

void expect_time_scales(const fs::path& directory) {
  const auto d = directory;
  const std::vector<std::pair<fs::path, std::string>> series = {
      {d / "compare" / "theory.h5", "cooling"},
      {d / "compare" / "particles.h5", "timeseries"},
      {d / "compare" / "hydro.h5", "timeseries"},
      {d / "compare" / "stability.h5", "modes/growth"},
      {d / "compare" / "comparison.h5", "classification"}};
  for (const auto& [path, group] : series) {
    SCOPED_TRACE(path.string() + ":/" + group);
    const freecool::h5::InputFile file(path);
    const hid_t time = H5Dopen2(file.id(), (group + "/time").c_str(), H5P_DEFAULT);
    const hid_t tau = H5Dopen2(file.id(), (group + "/tau").c_str(), H5P_DEFAULT);
    const hid_t temperature =
        H5Dopen2(file.id(), (group + "/granular_temperature").c_str(), H5P_DEFAULT);
    EXPECT_GT(H5DSis_scale(time), 0);
    EXPECT_GT(H5DSis_attached(tau, time, 0), 0);
    EXPECT_GT(H5DSis_attached(temperature, time, 0), 0);
    EXPECT_EQ(dataset_attribute(file, group + "/granular_temperature", "coordinates"), "tau");
    H5Dclose(temperature);
    H5Dclose(tau);
    H5Dclose(time);
  }
  // A sweep point's series has tau alone: its scale.
  const freecool::h5::InputFile sweep(d / "sweep" / "sweep.h5");
  const auto points = sweep.open_group("points");
  const auto name = "points/" + points.read_strings("name").front();
  const hid_t tau = H5Dopen2(sweep.id(), (name + "/tau").c_str(), H5P_DEFAULT);
  const hid_t temperature = H5Dopen2(sweep.id(), (name + "/granular_temperature").c_str(), H5P_DEFAULT);
  EXPECT_GT(H5DSis_scale(tau), 0);
  EXPECT_GT(H5DSis_attached(temperature, tau, 0), 0);
  H5Dclose(temperature);
  H5Dclose(tau);
}

void expect_snapshot_box(const fs::path& directory) {
  const freecool::h5::InputFile file(directory / "compare" / "particles.h5");
  // N disks of diameter 1 at packing fraction nu: N pi / 4 = nu L^2.
  const double L = std::sqrt(400 * std::numbers::pi / 4.0 / 0.0578);
  const auto snapshots = file.open_group("snapshots");
  ASSERT_GE(snapshots.children().size(), 2u);
  for (const auto& name : snapshots.children()) {
    const auto box = snapshots.open_group(name).read_doubles_attribute("box");
    ASSERT_EQ(box.size(), 2u) << name;
    EXPECT_NEAR(box[0], L, 1e-12 * L) << name;
    EXPECT_NEAR(box[1], L, 1e-12 * L) << name;
  }
}

// One test, so that compare and sweep run once (each test of CTest is its own process).
TEST_F(ResultFiles, CarryProvenanceUnitsScalesAndTheBox) {
  expect_provenance(directory());
  expect_units(directory());
  expect_time_scales(directory());
  expect_snapshot_box(directory());
}

}  // namespace
