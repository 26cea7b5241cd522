// The output layer of core/time_series.hpp and core/snapshots.hpp: a series defined once is
// written and read back field by field (reals, integers, a [rows x 3] field), appended to a
// file across a close and a reopen that cuts it back to a checkpoint's rows, and snapshot
// groups are cut back the same way. Values are made here, never taken from earlier output.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/snapshots.hpp"
#include "core/time_series.hpp"

namespace freecool::output {
namespace {

namespace fs = std::filesystem;

struct Columns {
  std::vector<double> time, energy, momentum;
  std::vector<std::int64_t> events;
};

const TimeSeries<Columns> definition = {
    {"time", &Columns::time},
    {"events", &Columns::events, "events so far"},
    {"energy", &Columns::energy, "total energy"},
    {"momentum", &Columns::momentum, {}, 3},
};

// Row k: time k/4, events 7k + 1, energy 1/(k + 1), momentum (k, -k, 2^-k).
void add_row(Columns& c, int k) {
  c.time.push_back(0.25 * k);
  c.events.push_back(7 * k + 1);
  c.energy.push_back(1.0 / (k + 1));
  for (double v : {double(k), -double(k), std::ldexp(1.0, -k)}) c.momentum.push_back(v);
}

Columns rows_up_to(int n) {
  Columns c;
  for (int k = 0; k < n; ++k) add_row(c, k);
  return c;
}

void expect_rows(const Columns& c, int n) {
  ASSERT_EQ(c.time.size(), std::size_t(n));
  ASSERT_EQ(c.events.size(), std::size_t(n));
  ASSERT_EQ(c.energy.size(), std::size_t(n));
  ASSERT_EQ(c.momentum.size(), std::size_t(3 * n));
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(c.time[k], 0.25 * k);
    EXPECT_EQ(c.events[k], 7 * k + 1);
    EXPECT_EQ(c.energy[k], 1.0 / (k + 1));
    EXPECT_EQ(c.momentum[3 * k], double(k));
    EXPECT_EQ(c.momentum[3 * k + 1], -double(k));
    EXPECT_EQ(c.momentum[3 * k + 2], std::ldexp(1.0, -k));
  }
}

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / "freecool_core_tests";
  fs::create_directories(dir);
  const auto path = dir / name;
  fs::remove(path);
  fs::remove(fs::path(path.string() + ".partial"));
  return path;
}

TEST(TimeSeries, WritesAndReadsBackEveryField) {
  const auto path = scratch("series_fixed.h5");
  {
    auto file = h5::File::create(path, "case");
    auto group = file.create_group("timeseries");
    definition.write(group, rows_up_to(5));
    file.commit();
  }
  h5::InputFile file(path);
  const auto group = file.open_group("timeseries");
  expect_rows(definition.read(group), 5);
  EXPECT_EQ(group.shape("momentum"), (std::vector<hsize_t>{5, 3}));
  EXPECT_EQ(group.shape("events"), (std::vector<hsize_t>{5}));
  EXPECT_EQ(group.read_string_attribute("energy"), "total energy");
  EXPECT_EQ(group.read_string_attribute("events"), "events so far");
  EXPECT_FALSE(group.has_attribute("time"));
  expect_rows(definition.read(group, 2), 2);
  EXPECT_EQ(definition.rows(rows_up_to(4)), 4u);
}

TEST(TimeSeries, AppendsAcrossAReopenCutBackToTheCheckpointedRows) {
  const auto path = scratch("series_appended.h5");
  Columns c;
  {
    auto file = h5::File::create(path, "case", h5::File::Partial::keep);
    auto group = file.create_group("timeseries");
    auto appender = SeriesAppender<Columns>::create(group, definition);
    for (int k = 0; k < 3; ++k) {
      add_row(c, k);
      appender.append(c);
    }
    EXPECT_EQ(appender.rows(), 3u);
    // Rows past a checkpoint taken at 3 rows: a resume must drop them.
    Columns ahead = c;
    add_row(ahead, 3);
    add_row(ahead, 4);
    appender.append(ahead);
    EXPECT_EQ(appender.rows(), 5u);
  }  // closed without commit: kept under the partial name
  ASSERT_TRUE(fs::exists(path.string() + ".partial"));
  ASSERT_FALSE(fs::exists(path));
  {
    auto file = h5::File::reopen(path, "case");
    auto group = file.open_group("timeseries");
    auto appender = SeriesAppender<Columns>::reopen(group, definition, 3);
    Columns read = definition.read(group);
    expect_rows(read, 3);
    for (int k = 3; k < 6; ++k) add_row(read, k);
    appender.append(read);
    file.commit();
  }
  h5::InputFile file(path);
  expect_rows(definition.read(file.open_group("timeseries")), 6);
  EXPECT_EQ(file.open_group("timeseries").shape("momentum"), (std::vector<hsize_t>{6, 3}));
}

TEST(TimeSeries, ReopenRefusesMoreRowsThanTheFileHolds) {
  const auto path = scratch("series_short.h5");
  {
    auto file = h5::File::create(path, "case", h5::File::Partial::keep);
    auto group = file.create_group("timeseries");
    SeriesAppender<Columns>::create(group, definition).append(rows_up_to(2));
  }
  auto file = h5::File::reopen(path, "case");
  auto group = file.open_group("timeseries");
  EXPECT_THROW(SeriesAppender<Columns>::reopen(group, definition, 3), h5::Error);
  expect_rows(definition.read(group), 2);  // refused: nothing cut
}

TEST(TimeSeries, ReopenOfACommittedFileContinuesACopy) {
  const auto path = scratch("series_committed.h5");
  {
    auto file = h5::File::create(path, "case");
    auto group = file.create_group("timeseries");
    SeriesAppender<Columns>::create(group, definition).append(rows_up_to(4));
    file.commit();
  }
  {
    auto file = h5::File::reopen(path, "the case that continues it");
    auto group = file.open_group("timeseries");
    auto appender = SeriesAppender<Columns>::reopen(group, definition, 2);
    appender.append(rows_up_to(3));
    // Not committed yet: the committed file is still whole.
    expect_rows(definition.read(h5::InputFile(path).open_group("timeseries")), 4);
    file.commit();
  }
  expect_rows(definition.read(h5::InputFile(path).open_group("timeseries")), 3);
  EXPECT_EQ(h5::InputFile(path).read_string_attribute("case"), "the case that continues it");
  EXPECT_THROW(h5::File::reopen(scratch("never_written.h5"), "case"), h5::Error);
}

TEST(Snapshots, AreNumberedGroupsCutBackToACount) {
  const auto path = scratch("snapshots.h5");
  {
    auto file = h5::File::create(path, "case", h5::File::Partial::keep);
    for (std::size_t k = 0; k < 4; ++k) {
      auto group = create_snapshot(file, "snapshots", k, 2.0 * k, 3.0 * k);
      group.write("position", std::vector<double>{double(k), double(k)});
    }
  }
  {
    auto file = h5::File::reopen(path, "case");
    keep_snapshots(file, "snapshots", 2);
    EXPECT_EQ(file.open_group("snapshots").children(), (std::vector<std::string>{"0000", "0001"}));
    EXPECT_THROW(keep_snapshots(file, "snapshots", 3), h5::Error);
    EXPECT_THROW(require_snapshots(file, "snapshots", 3), h5::Error);
    EXPECT_NO_THROW(require_snapshots(file, "snapshots", 2));
    EXPECT_EQ(file.open_group("snapshots").children().size(), 2u);  // refused: nothing removed
    auto group = create_snapshot(file, "snapshots", 2, 5.0, 6.0);
    group.write("position", std::vector<double>{9.0});
    file.commit();
  }
  h5::InputFile file(path);
  const auto snapshots = file.open_group("snapshots");
  EXPECT_EQ(snapshots.children(), (std::vector<std::string>{"0000", "0001", "0002"}));
  EXPECT_EQ(snapshots.open_group("0001").read_double_attribute("time"), 2.0);
  EXPECT_EQ(snapshots.open_group("0001").read_double_attribute("tau"), 3.0);
  EXPECT_EQ(snapshots.open_group("0002").read_doubles("position"), std::vector<double>{9.0});
}

TEST(Snapshots, NoneKeptRemovesTheGroup) {
  const auto path = scratch("no_snapshots.h5");
  auto file = h5::File::create(path, "case");
  keep_snapshots(file, "snapshots", 0);  // nothing there: nothing to do
  create_snapshot(file, "snapshots", 0, 0.0, 0.0);
  keep_snapshots(file, "snapshots", 0);
  EXPECT_FALSE(file.exists("snapshots"));
  EXPECT_EQ(snapshot_name(12), "0012");
}

}  // namespace
}  // namespace freecool::output
