// The HDF5 layer: round trips, provenance attributes, and atomic completion — a file that
// was not committed (an exception, or a process killed mid-write) never appears under its
// final name.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/h5.hpp"
#include "core/version.hpp"

namespace fs = std::filesystem;
using namespace freecool;

namespace {
fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("freecool_h5_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}
}  // namespace

TEST(H5, RoundTripOfDatasetsSeriesAndAttributes) {
  const auto path = scratch("round.h5");
  {
    auto file = h5::File::create(path, "[system]\ndimension = 2\n");
    auto group = file.create_group("timeseries/deep");
    const std::vector<double> values{1.0, 2.5, -3.0};
    group.write("values", values);
    const std::vector<std::int64_t> counts{1, 2, 3, 4};
    group.write("counts", counts);
    group.write("matrix", std::vector<double>{1, 2, 3, 4, 5, 6}, 3, 2);
    group.write("states", std::vector<std::string>{"HC", "CL", "SS"});
    auto series = group.create_series("series");
    for (int i = 0; i < 1000; ++i) series.append(double(i) * 0.5);
    auto rows = group.create_series("rows", 3);
    rows.append_row(std::vector<double>{1, 2, 3});
    rows.append_row(std::vector<double>{4, 5, 6});
    group.attribute("pi", 3.14159);
    group.attribute("count", std::int64_t{42});
    group.attribute("label", "hello");
    group.attribute("list", std::vector<double>{0.5, 0.25});
    EXPECT_FALSE(fs::exists(path)) << "visible before commit";
    file.commit();
  }
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
  h5::InputFile in(path);
  EXPECT_EQ(in.read_string_attribute("case"), "[system]\ndimension = 2\n");
  EXPECT_EQ(in.read_string_attribute("freecool_version"), freecool::version);
  EXPECT_EQ(in.read_string_attribute("created").size(), 20u);  // 2026-12-12T01:02:03Z
  auto group = in.open_group("timeseries/deep");
  EXPECT_EQ(group.read_doubles("values"), (std::vector<double>{1.0, 2.5, -3.0}));
  EXPECT_EQ(group.read_integers("counts"), (std::vector<std::int64_t>{1, 2, 3, 4}));
  EXPECT_EQ(group.shape("matrix"), (std::vector<hsize_t>{3, 2}));
  EXPECT_EQ(group.read_strings("states"), (std::vector<std::string>{"HC", "CL", "SS"}));
  const auto series = group.read_doubles("series");
  ASSERT_EQ(series.size(), 1000u);
  EXPECT_EQ(series[999], 499.5);
  EXPECT_EQ(group.shape("rows"), (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(group.read_doubles("rows")[4], 5.0);
  EXPECT_EQ(group.read_double_attribute("pi"), 3.14159);
  EXPECT_EQ(group.read_integer_attribute("count"), 42);
  EXPECT_EQ(group.read_string_attribute("label"), "hello");
  EXPECT_EQ(group.read_doubles_attribute("list"), (std::vector<double>{0.5, 0.25}));
  EXPECT_TRUE(in.exists("timeseries/deep/values"));
  EXPECT_FALSE(in.exists("timeseries/nothing/values"));
}

TEST(H5, AbandonedFileLeavesNothingBehind) {
  const auto path = scratch("abandoned.h5");
  try {
    auto file = h5::File::create(path, "case");
    file.create_group("a").write("x", std::vector<double>{1, 2});
    throw std::runtime_error("run failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
}

TEST(H5, KilledWriteLeavesNoFileThatReadsAsComplete) {
  const auto path = scratch("killed.h5");
  fs::remove(path);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto file = h5::File::create(path, "case");
    auto series = file.create_group("timeseries").create_series("tau");
    for (int i = 0; i < 100000; ++i) series.append(double(i));
    file.flush();
    raise(SIGKILL);  // dies mid-run, before commit()
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(fs::exists(path)) << "a killed writer left a file under the final name";
  EXPECT_TRUE(fs::exists(path.string() + ".partial"));  // only the marked partial file remains
  EXPECT_THROW(h5::InputFile{path}, h5::Error);
}

TEST(H5, AtomicTextFile) {
  const auto path = scratch("side.xdmf");
  h5::write_file_atomically(path, "<Xdmf/>");
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
  EXPECT_EQ(fs::file_size(path), 7u);
}

namespace {
// A victim file and a symbolic link to it planted under `path`.partial.
fs::path plant_partial_link(const fs::path& path) {
  const auto victim = scratch("victim_of_" + path.filename().string());
  std::ofstream(victim) << "precious";
  fs::remove(path.string() + ".partial");
  fs::create_symlink(victim, path.string() + ".partial");
  return victim;
}

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace

TEST(H5, CreateNeverWritesThroughASymlinkedPartialName) {
  const auto path = scratch("linked.h5");
  const auto victim = plant_partial_link(path);
  EXPECT_THROW(h5::File::create(path, "case", h5::File::Partial::keep), h5::Error);
  EXPECT_THROW(h5::File::create(path, "case"), h5::Error);
  EXPECT_EQ(text_of(victim), "precious");
  EXPECT_TRUE(fs::is_symlink(path.string() + ".partial"));  // reported, not removed
}

TEST(H5, ReopenRefusesASymlinkedPartialName) {
  const auto path = scratch("linked_reopen.h5");
  const auto victim = scratch("victim_reopen.h5");
  { h5::File::create(victim, "case", h5::File::Partial::keep); }  // an HDF5 victim
  const auto victim_partial = victim.string() + ".partial";
  const auto size = fs::file_size(victim_partial);
  fs::remove(path.string() + ".partial");
  fs::create_symlink(victim_partial, path.string() + ".partial");
  EXPECT_THROW(h5::File::reopen(path, "other case"), h5::Error);
  EXPECT_EQ(fs::file_size(victim_partial), size);
  EXPECT_EQ(h5::InputFile(victim_partial).read_string_attribute("case"), "case");
}

TEST(H5, CreateReplacesAStalePartialFileOfAKilledRun) {
  const auto path = scratch("stale.h5");
  std::ofstream(path.string() + ".partial") << "left by a killed run";
  auto file = h5::File::create(path, "case");
  file.commit();
  EXPECT_EQ(h5::InputFile(path).read_string_attribute("case"), "case");
}

TEST(H5, AtomicWriteNeverWritesThroughASymlinkedPartialName) {
  const auto path = scratch("linked.checkpoint");
  const auto victim = plant_partial_link(path);
  EXPECT_THROW(h5::write_file_atomically(path, "checkpoint bytes"), h5::Error);
  EXPECT_EQ(text_of(victim), "precious");
  EXPECT_FALSE(fs::exists(path));
  fs::remove(path.string() + ".partial");
  std::ofstream(path.string() + ".partial") << "stale";  // a killed writer's leftover
  h5::write_file_atomically(path, "checkpoint bytes");
  EXPECT_EQ(text_of(path), "checkpoint bytes");
}

TEST(H5, OpeningADirectoryOrMissingFileSaysWhich) {
  const auto dir = scratch("a_directory.h5");
  fs::create_directories(dir);
  try {
    h5::InputFile{dir};
    ADD_FAILURE() << "a directory opened as an HDF5 file";
  } catch (const h5::Error& error) {
    EXPECT_NE(std::string(error.what()).find("directory"), std::string::npos) << error.what();
  }
  try {
    h5::InputFile{scratch("never_there.h5")};
    ADD_FAILURE() << "a missing file opened";
  } catch (const h5::Error& error) {
    EXPECT_NE(std::string(error.what()).find("No such file"), std::string::npos) << error.what();
  }
}
