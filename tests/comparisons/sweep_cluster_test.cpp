// A sweep on a cluster: the points run as `--point I` tasks, in any order, and then collected
// give the same sweep.h5 and diagrams as `mpirun -n 2 freecool sweep`; `--list` names every
// point; each point folder is locked on its own; the seeds axis is summarised as state
// probabilities that match a count by hand; inserting a grid value keeps the finished points;
// bad flags exit 2 naming the flag; the documented sweep-key table is the printed one.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/h5.hpp"
#include "small_case.hpp"
#include "support/command.hpp"

namespace fs = std::filesystem;
using freecool::testing::run_freecool;
using freecool::testing::run_freecool_with;

namespace {

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// 2 x 2 grid points x 2 seeds of the small case, a few tenths of a second each.
fs::path write_sweep(const fs::path& directory, const std::string& phi = "[-1e-3, 0.0]") {
  std::ofstream(directory / "base.toml") << small_case_text;
  std::ofstream(directory / "sweep.toml")
      << "case = \"base.toml\"\nrestitution = [0.8, 0.9]\nphi = " << phi
      << "\nseeds = 2\nsnapshots_per_decade = 2\n"
         "set = [\"preparation.equilibration_collisions=5\", \"run.stop_tau=1\"]\n";
  return directory / "sweep.toml";
}

// Every dataset of /points (and of each point's group) and /grid, as text, for comparison.
std::string sweep_datasets(const fs::path& file) {
  freecool::h5::InputFile sweep(file);
  std::ostringstream text;
  auto doubles = [&](const freecool::h5::Group& g, const std::string& name) {
    text << name << ":";
    for (double v : g.read_doubles(name)) text << " " << v;
    text << "\n";
  };
  auto integers = [&](const freecool::h5::Group& g, const std::string& name) {
    text << name << ":";
    for (auto v : g.read_integers(name)) text << " " << v;
    text << "\n";
  };
  auto strings = [&](const freecool::h5::Group& g, const std::string& name) {
    text << name << ":";
    for (const auto& v : g.read_strings(name)) text << " " << v;
    text << "\n";
  };
  const auto points = sweep.open_group("points");
  for (const char* name :
       {"restitution", "phi", "width", "packing_fraction", "particles", "dimension", "finished"})
    doubles(points, name);
  for (const char* name : {"seed", "grid_index"}) integers(points, name);
  for (const char* name : {"name", "final_state", "state_sequence"}) strings(points, name);
  for (const auto& name : points.read_strings("name")) {
    const auto point = points.open_group(name);
    text << name << "\n";
    for (const char* series : {"tau", "granular_temperature", "density_enhancement",
                               "shear_enhancement", "band_fraction", "band_anisotropy"})
      doubles(point, series);
    strings(point, "state");
    strings(point, "persistent_state");
    strings(point.open_group("temperature_lines"), "state");
  }
  const auto grid = sweep.open_group("grid");
  for (const char* name : {"restitution", "phi", "probability_HC", "probability_CL",
                           "probability_SS", "probability_SB"})
    doubles(grid, name);
  for (const char* name : {"realisations", "finished"}) integers(grid, name);
  strings(grid, "most_probable_state");
  for (const auto& line : grid.open_group("at_temperature").children())
    strings(grid.open_group("at_temperature/" + line), "most_probable_state");
  doubles(sweep.open_group("lines/r_phi/well"), "phi");
  return text.str();
}

}  // namespace

TEST(SweepCluster, PointTasksInAnyOrderGiveTheSameSweepAndDiagramsAsTwoRanks) {
  const auto directory = freecool::testing::scratch_directory("freecool_sweep_cluster");
  const auto sweep = write_sweep(directory).string();
  const auto mpi = directory / "mpi", tasks = directory / "tasks";
  const auto two_ranks = run_freecool_with("mpirun --allow-run-as-root --oversubscribe -n 2",
                                           "sweep " + sweep + " --out " + mpi.string());
  ASSERT_EQ(two_ranks.status, 0) << two_ranks.output;
  EXPECT_NE(two_ranks.output.find("8 to run on 2 rank(s)"), std::string::npos) << two_ranks.output;
  EXPECT_NE(two_ranks.output.find("sweep: 8/8 points done"), std::string::npos) << two_ranks.output;

  // --list: one line per point, index then folder.
  const auto list = run_freecool("sweep " + sweep + " --list");
  ASSERT_EQ(list.status, 0) << list.output;
  std::istringstream lines(list.output);
  std::vector<std::string> folders;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::size_t index = 0;
    std::string folder;
    fields >> index >> folder;
    EXPECT_EQ(index, folders.size()) << line;
    EXPECT_NE(line.find("system.restitution="), std::string::npos) << line;
    EXPECT_NE(line.find("preparation.seed="), std::string::npos) << line;
    EXPECT_NE(line.find(" MB"), std::string::npos) << line;
    folders.push_back(folder);
  }
  ASSERT_EQ(folders.size(), 8u) << list.output;
  for (const auto& folder : folders)
    EXPECT_TRUE(fs::exists(mpi / "points" / folder / "comparison.h5"));

  // The tasks of an array, last first; then the plain sweep only collects and draws.
  for (std::size_t i = folders.size(); i-- > 0;) {
    const auto task = run_freecool("sweep " + sweep + " --out " + tasks.string() + " --point " +
                                   std::to_string(i));
    ASSERT_EQ(task.status, 0) << task.output;
    EXPECT_TRUE(fs::exists(tasks / "points" / folders[i] / "comparison.h5")) << i;
  }
  EXPECT_FALSE(fs::exists(tasks / "sweep.h5"));  // a task collects nothing
  const auto again = run_freecool("sweep " + sweep + " --out " + tasks.string() + " --point 3");
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("is finished"), std::string::npos) << again.output;
  const auto collect = run_freecool("sweep " + sweep + " --out " + tasks.string());
  ASSERT_EQ(collect.status, 0) << collect.output;
  EXPECT_NE(collect.output.find("8 finished before, 0 to run"), std::string::npos)
      << collect.output;

  EXPECT_EQ(sweep_datasets(tasks / "sweep.h5"), sweep_datasets(mpi / "sweep.h5"));
  for (const char* figure :
       {"phase_diagram_r_phi.png", "phase_diagram_r_gamma.png", "sweep_cooling_kurtosis.png"}) {
    ASSERT_TRUE(fs::exists(mpi / figure)) << figure;
    EXPECT_EQ(read_bytes(tasks / figure), read_bytes(mpi / figure)) << figure;
  }
  fs::remove_all(directory);
}

// /grid: each grid point's probabilities are the fractions of its realisations (the /points
// with its grid_index) in each final persistent state, counted here by hand. Strongly inelastic
// gases (r = 0.3, 0.6) of 400 disks to tau = 10 end in different states from seed to seed.
TEST(SweepCluster, GridStateProbabilitiesCountTheRealisations) {
  const auto directory = freecool::testing::scratch_directory("freecool_sweep_seeds");
  std::ofstream(directory / "base.toml") << small_case_text;
  std::ofstream(directory / "seeds.toml")
      << "case = \"base.toml\"\nrestitution = [0.3, 0.6]\nphi = [0.0]\nseeds = 4\n"
         "snapshots_per_decade = 2\nset = [\"run.stop_tau=10\"]\n";
  const auto result = run_freecool("sweep " + (directory / "seeds.toml").string() +
                                   " --no-draw --out " + (directory / "out").string());
  ASSERT_EQ(result.status, 0) << result.output;
  freecool::h5::InputFile file(directory / "out" / "sweep.h5");
  const auto points = file.open_group("points"), grid = file.open_group("grid");
  const auto final_state = points.read_strings("final_state");
  const auto grid_index = points.read_integers("grid_index");
  ASSERT_EQ(final_state.size(), 8u);
  EXPECT_EQ(points.read_integers("seed"), (std::vector<std::int64_t>{1, 2, 3, 4, 1, 2, 3, 4}));
  EXPECT_EQ(grid.read_integers("realisations"), (std::vector<std::int64_t>{4, 4}));
  EXPECT_EQ(grid.read_integers("finished"), (std::vector<std::int64_t>{4, 4}));
  int mixed = 0;
  for (const char* state : {"HC", "CL", "SS", "SB"}) {
    const auto probability = grid.read_doubles(std::string("probability_") + state);
    ASSERT_EQ(probability.size(), 2u);
    for (std::size_t g = 0; g < 2; ++g) {
      int count = 0, classified = 0;
      for (std::size_t p = 0; p < final_state.size(); ++p)
        if (grid_index[p] == std::int64_t(g)) {
          classified += final_state[p] != "none";
          count += final_state[p] == state;
        }
      ASSERT_GT(classified, 0) << "grid point " << g;
      EXPECT_EQ(grid.read_integers("classified")[g], classified);
      EXPECT_EQ(probability[g], double(count) / classified) << state << " grid point " << g;
      mixed += probability[g] > 0.0 && probability[g] < 1.0;
    }
  }
  EXPECT_GT(mixed, 0) << "every realisation of each grid point ended alike: the count shows little";
  fs::remove_all(directory);
}

// Inserting a phi value keeps every finished point: only the new grid point's realisations run.
TEST(SweepCluster, InsertingAGridValueKeepsTheFinishedPoints) {
  const auto directory = freecool::testing::scratch_directory("freecool_sweep_insert");
  const auto sweep = write_sweep(directory, "[-1e-3]").string();
  const auto out = " --no-draw --out " + (directory / "out").string();
  const auto first = run_freecool("sweep " + sweep + out);
  ASSERT_EQ(first.status, 0) << first.output;
  std::vector<std::pair<fs::path, fs::file_time_type>> kept;
  for (const auto& entry : fs::directory_iterator(directory / "out" / "points"))
    kept.emplace_back(entry.path() / "comparison.h5",
                      fs::last_write_time(entry.path() / "comparison.h5"));
  ASSERT_EQ(kept.size(), 4u);
  write_sweep(directory, "[-1e-3, 0.0]");
  // --collect runs nothing: the new grid point's realisations are in sweep.h5, unfinished.
  const auto collected = run_freecool("sweep " + sweep + out + " --collect");
  ASSERT_EQ(collected.status, 0) << collected.output;
  EXPECT_NE(collected.output.find("4 finished before, 4 unfinished, not run (--collect)"),
            std::string::npos)
      << collected.output;
  {
    freecool::h5::InputFile file(directory / "out" / "sweep.h5");
    const auto finished = file.open_group("points").read_doubles("finished");
    EXPECT_EQ(std::count(finished.begin(), finished.end(), 0.0), 4) << collected.output;
    const auto states = file.open_group("grid").read_strings("most_probable_state");
    ASSERT_EQ(states.size(), 4u);  // (r, phi) = (0.8, -1e-3), (0.8, 0), (0.9, -1e-3), (0.9, 0)
    for (std::size_t g = 0; g < 4; ++g) EXPECT_EQ(states[g] == "none", g % 2 == 1) << g;
  }
  const auto inserted = run_freecool("sweep " + sweep + out);
  ASSERT_EQ(inserted.status, 0) << inserted.output;
  EXPECT_NE(inserted.output.find("8 points (4 grid points x 2 seeds), 4 finished before, 4 to run"),
            std::string::npos)
      << inserted.output;
  for (const auto& [file, time] : kept) EXPECT_EQ(fs::last_write_time(file), time) << file;
  fs::remove_all(directory);
}

TEST(SweepCluster, BadFlagsExitTwoNamingTheFlagAndWhatIsAllowed) {
  const auto directory = freecool::testing::scratch_directory("freecool_sweep_flags");
  const auto sweep = write_sweep(directory).string();
  const auto out = " --out " + (directory / "out").string();
  for (const char* point : {"8", "-1"}) {
    const auto r = run_freecool("sweep " + sweep + out + " --point " + point);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(std::string("--point ") + point + ": allowed 0..7"), std::string::npos)
        << r.output;
  }
  const auto not_a_number = run_freecool("sweep " + sweep + out + " --point x");
  EXPECT_EQ(not_a_number.status, 2) << not_a_number.output;
  EXPECT_NE(not_a_number.output.find("--point"), std::string::npos) << not_a_number.output;
  // One process of `mpirun -n 2` (its launcher variable) running --point is refused: both
  // ranks would run the same point.
  const auto under_mpirun =
      freecool::testing::run_freecool_with("OMPI_COMM_WORLD_SIZE=2", "sweep " + sweep + out + " --point 1");
  EXPECT_EQ(under_mpirun.status, 2) << under_mpirun.output;
  EXPECT_NE(under_mpirun.output.find("--point 1: runs one point alone, but this process is one "
                                     "of 2 started by mpirun"),
            std::string::npos)
      << under_mpirun.output;
  const auto both = run_freecool("sweep " + sweep + out + " --list --point 1");
  EXPECT_EQ(both.status, 2) << both.output;
  EXPECT_NE(both.output.find("--list, --point and --collect exclude each other"), std::string::npos)
      << both.output;
  std::ofstream(directory / "seeds.toml") << "case = \"base.toml\"\nrestitution = [0.9]\n"
                                             "phi = [0.0]\nseeds = 0\n";
  const auto seeds = run_freecool("sweep " + (directory / "seeds.toml").string() + " --list");
  EXPECT_EQ(seeds.status, 2) << seeds.output;
  EXPECT_NE(seeds.output.find("seeds = 0: allowed: a count 1..10000"), std::string::npos)
      << seeds.output;
  EXPECT_FALSE(fs::exists(directory / "out" / "points"));
  fs::remove_all(directory);
}

// The sweep-file table of docs/interface.md is the one `freecool keys --sweep --markdown`
// prints (the lines after its marker up to the first blank line), and the reader accepts
// exactly the top-level keys of that table.
TEST(SweepKeyTable, TheDocumentedTableIsTheOneFreecoolPrints) {
  std::ifstream in(std::string(FREECOOL_SOURCE_DIR) + "/docs/interface.md");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string marker = "<!-- generated by: freecool keys --sweep --markdown -->\n";
  const auto start = text.find(marker);
  ASSERT_NE(start, std::string::npos);
  const auto table = start + marker.size();
  const auto documented = text.substr(table, text.find("\n\n", table) + 1 - table);
  const auto printed = run_freecool("keys --sweep --markdown");
  ASSERT_EQ(printed.status, 0) << printed.output;
  EXPECT_EQ(documented, printed.output)
      << "regenerate the table with `build/apps/freecool keys --sweep --markdown`";
  const auto directory = freecool::testing::scratch_directory("freecool_sweep_keys");
  std::ofstream(directory / "base.toml") << small_case_text;
  std::ofstream(directory / "unknown.toml") << "case = \"base.toml\"\nrestitution = [0.9]\n"
                                               "phi = [0.0]\nseed = 3\n";
  const auto unknown = run_freecool("sweep " + (directory / "unknown.toml").string() + " --list");
  EXPECT_EQ(unknown.status, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("unknown key 'seed' (allowed: case, restitution, phi, particles, "
                                "packing_fraction, dimension, width, seeds, set, hydro, "
                                "particle_runs, snapshots_per_decade, quick, diagram"),
            std::string::npos)
      << unknown.output;
  fs::remove_all(directory);
}

// Each point folder is locked on its own: while a `--point I` task runs point I, a second task
// on it exits 2 naming the holder, and a whole sweep skips it (status 1) but runs the others.
TEST(SweepCluster, APointHeldByATaskIsRefusedOrSkipped) {
  const auto directory = freecool::testing::scratch_directory("freecool_sweep_lock");
  std::ofstream(directory / "base.toml") << small_case_text;
  // Point 0: 40000 disks to tau = 1e4, which the wall-time stop ends after 8 s; point 1 small.
  std::ofstream(directory / "sweep.toml")
      << "case = \"base.toml\"\nrestitution = [0.99]\nphi = [0.0]\nparticles = [40000, 400]\n"
         "snapshots_per_decade = 1\nset = [\"preparation.equilibration_collisions=2\", "
         "\"run.stop_tau=1e4\", \"run.stop_wall_seconds=8\"]\n";
  const auto sweep = (directory / "sweep.toml").string();
  const auto out = " --out " + (directory / "out").string();
  const auto list = run_freecool("sweep " + sweep + " --list");
  ASSERT_EQ(list.status, 0) << list.output;
  const auto folder = list.output.substr(7, list.output.find(' ', 7) - 7);
  const auto held = directory / "out" / "points" / folder;
  const std::string background = std::string(FREECOOL_EXECUTABLE) + " sweep " + sweep + out +
                                 " --point 0 > " + (directory / "task.log").string() + " 2>&1 &";
  ASSERT_EQ(std::system(background.c_str()), 0);
  for (int i = 0; i < 600 && !fs::exists(held / "particles.h5.partial"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(held / "particles.h5.partial")) << folder;

  const auto second = run_freecool("sweep " + sweep + out + " --point 0");
  EXPECT_EQ(second.status, 2) << second.output;
  EXPECT_NE(second.output.find("is in use by another freecool run"), std::string::npos)
      << second.output;
  const auto whole = run_freecool("sweep " + sweep + out + " --no-draw");
  EXPECT_EQ(whole.status, 1) << whole.output;
  EXPECT_NE(whole.output.find("point " + folder + " skipped: another freecool run holds"),
            std::string::npos)
      << whole.output;
  EXPECT_NE(whole.output.find("sweep: 2/2 points done (1 failed)"), std::string::npos)
      << whole.output;
  // The task ends (its wall-time stop) and the point is then finished for every later run.
  for (int i = 0; i < 3000 && !fs::exists(held / "comparison.h5"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  for (int i = 0; i < 500 && fs::exists(held / ".freecool.lock"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const auto after = run_freecool("sweep " + sweep + out + " --no-draw");
  EXPECT_EQ(after.status, 0) << after.output;
  EXPECT_NE(after.output.find("2 finished before, 0 to run"), std::string::npos) << after.output;
  fs::remove_all(directory);
}
