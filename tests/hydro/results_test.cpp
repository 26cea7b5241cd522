// The hydro result file written as the run goes (hydro/results.hpp): samples and snapshots
// appended under hydro.h5.partial come back as written; a reopen at a checkpoint's counts
// drops the rows and snapshots past them (a run killed after its checkpoint), and refuses
// counts the file does not reach.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "core/h5.hpp"
#include "hydro/results.hpp"
#include "hydro_test_support.hpp"

namespace freecool::hydro {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const auto directory =
      fs::temp_directory_path() / ("freecool_hydro_results_" + std::to_string(getpid())) / name;
  fs::remove_all(directory);
  fs::create_directories(directory);
  return directory;
}

// Row k: a distinct value in every slot of every field, 100 k + the slot's position.
void add_row(Timeseries& s, int k) {
  double value = 100.0 * k;
  for (const auto& field : timeseries_fields().fields()) {
    auto& values = s.*std::get<std::vector<double> Timeseries::*>(field.column);
    for (std::size_t i = 0; i < field.width; ++i) values.push_back(value += 1.0);
  }
}

Snapshot snapshot(int index) {
  Snapshot s;
  s.index = index;
  s.time = 1.5 * index;
  s.tau = 0.75 * index;
  s.fields.cells = {4, 4, 1};
  s.fields.dimension = 2;
  s.block = h5::GridBlock::whole({4, 4, 1});
  for (int c = 0; c < 16; ++c) {
    s.fields.packing_fraction.push_back(0.05 + 0.001 * c + index);
    s.fields.velocity.push_back(0.01 * c);
    s.fields.velocity.push_back(-0.02 * c);
    s.fields.granular_temperature.push_back(1.0 + 0.1 * c);
  }
  return s;
}

TEST(HydroResultFile, AReopenDropsWhatCamePastTheCheckpoint) {
  const Case run_case = testing::make_case({"hydro.cells=4"});
  const auto dir = scratch("reopen");
  Timeseries series;
  {
    auto file = ResultFile::create(dir, run_case);
    for (int k = 0; k < 5; ++k) {
      add_row(series, k);
      file.append(series);
      if (k % 2 == 0) file.add_snapshot(snapshot(k / 2));
    }
    EXPECT_EQ(file.samples(), 5u);
  }  // not finished: a killed run leaves the partial file
  ASSERT_TRUE(fs::exists(dir / "hydro.h5.partial"));
  EXPECT_THROW(ResultFile::reopen(dir, run_case, 6, 1), InputError);
  EXPECT_THROW(ResultFile::reopen(dir, run_case, 2, 4), InputError);
  auto file = ResultFile::reopen(dir, run_case, 3, 2);
  const Timeseries read = file.read_series();
  ASSERT_EQ(read.size(), 3u);
  Timeseries expected;
  for (int k = 0; k < 3; ++k) add_row(expected, k);
  for (const auto& field : timeseries_fields().fields()) {
    const auto member = std::get<std::vector<double> Timeseries::*>(field.column);
    EXPECT_EQ(read.*member, expected.*member) << field.name;
  }
  add_row(expected, 3);
  file.append(expected);
  EXPECT_EQ(file.samples(), 4u);
  h5::InputFile partial(dir / "hydro.h5.partial");
  EXPECT_EQ(partial.open_group("fields").children(), (std::vector<std::string>{"0000", "0001"}));
  const auto second = partial.open_group("fields/0001");
  EXPECT_EQ(second.read_double_attribute("time"), 1.5);
  EXPECT_EQ(second.read_doubles("packing_fraction"), snapshot(1).fields.packing_fraction);
  EXPECT_EQ(second.shape("velocity"), (std::vector<hsize_t>{16, 2}));
  EXPECT_EQ(partial.open_group("timeseries").shape("momentum"), (std::vector<hsize_t>{4, 3}));
}

}  // namespace
}  // namespace freecool::hydro
