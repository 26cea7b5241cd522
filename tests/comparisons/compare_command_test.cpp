// `freecool compare` and `freecool sweep` end to end on small cases: the result files and the
// report exist and are complete (no NaN, figures embedded), the hydro run started from the
// coarse-grained particle state follows the particles' T(tau) while the gas is homogeneous,
// a killed sweep resumes without redoing finished points, 2 MPI ranks give the same phase
// diagram as 1, and a result of another case is never reused (compare --reuse, sweeps).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "comparisons/classification.hpp"
#include "core/h5.hpp"
#include "core/case.hpp"
#include "small_case.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path executable = FREECOOL_EXECUTABLE;
const fs::path source = FREECOOL_SOURCE_DIR;

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

fs::path fresh_directory(const std::string& name) {
  const auto directory = fs::temp_directory_path() / ("freecool_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(directory);
  fs::create_directories(directory);
  return directory;
}

// A 2D gas of 900 particles, r = 0.95 (below this box's r_c, so it leaves HC late), to tau = 3.
void write_small_case(const fs::path& file) {
  std::ofstream(file) << R"([system]
dimension = 2
particles = 900
packing_fraction = 0.0578
restitution = 0.95
[potential]
phi = 1e-3
[preparation]
seed = 3
equilibration_collisions = 20
[run]
stop_tau = 3.0
[output]
samples_per_decade = 10
[hydro]
cells = 24
)";
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

TEST(CompareCommand, WritesComparisonAndSelfContainedReport) {
  const auto directory = fresh_directory("compare");
  write_small_case(directory / "small.toml");
  const std::string command = executable.string() + " compare " + (directory / "small.toml").string() +
                              " --out " + (directory / "run").string() + " > " +
                              (directory / "log.txt").string() + " 2>&1";
  ASSERT_EQ(shell(command), 0) << read_text(directory / "log.txt");
  const auto run = directory / "run";
  for (const char* file : {"theory.h5", "stability.h5", "particles.h5", "hydro_initial.h5", "hydro.h5",
                           "comparison.h5", "report/index.html"})
    EXPECT_TRUE(fs::exists(run / file)) << file;

  freecool::h5::InputFile comparison(run / "comparison.h5");
  const auto classification = comparison.open_group("classification");
  const auto tau = classification.read_doubles("tau");
  const auto states = classification.read_strings("state");
  ASSERT_EQ(tau.size(), states.size());
  ASSERT_GE(tau.size(), 5u);  // tau = 0 and the log clock to tau = 3
  EXPECT_EQ(tau.front(), 0.0);
  for (const auto& s : states) EXPECT_NO_THROW(freecool::comparisons::state_from_label(s));
  for (const char* name : {"density_enhancement", "shear_enhancement", "band_fraction",
                           "shear_energy_fraction"})
    for (double v : classification.read_doubles(name)) EXPECT_TRUE(std::isfinite(v)) << name;
  EXPECT_TRUE(comparison.exists("clusters/0000/cumulative"));
  EXPECT_TRUE(comparison.exists("structure_factor/particles/density_kmin"));
  EXPECT_TRUE(comparison.exists("structure_factor/hydro/transverse_kmin"));
  EXPECT_TRUE(comparison.exists("structure_factor/linear/density_kmin"));
  EXPECT_TRUE(comparison.exists("onset/predicted_tau"));
  // The particles at the hydro's resolution: at tau = 0 they are the field the hydro started
  // from, so its density spectrum and its PDF are the hydro's (a tie between two cells' values
  // may move one cell of the KS statistic).
  const auto coarse = comparison.open_group("structure_factor/particles_coarse");
  const auto hydro_spectrum = comparison.open_group("structure_factor/hydro");
  EXPECT_EQ(coarse.read_doubles("tau").front(), 0.0);
  const double s_coarse = coarse.read_doubles("density_kmin").front();
  EXPECT_NEAR(s_coarse, hydro_spectrum.read_doubles("density_kmin").front(), 1e-9 * s_coarse);
  const auto pdf = comparison.open_group("density_pdf");
  EXPECT_EQ(pdf.read_doubles("tau").front(), 0.0);
  EXPECT_LT(pdf.read_doubles("kolmogorov_smirnov").front(), 2.0 / (24 * 24));
  EXPECT_NEAR(pdf.read_doubles("l1_distance").front(), 0.0, 1e-9);
  EXPECT_NEAR(pdf.read_doubles("particles_mean").front(), 0.0578, 1e-12);
  // A freshly prepared gas is homogeneous.
  EXPECT_EQ(states.front(), "HC");

  // Hydro from the coarse-grained particle state follows the particles' T(tau) while they
  // are homogeneous: both cool by Haff's law with the same Enskog rate; the particles'
  // T fluctuates by ~sqrt(2/(D N)) = 3% at N = 900, so allow 8%.
  const auto cooling = comparison.open_group("cooling");
  const double deviation = cooling.read_double_attribute("hydro_max_relative_deviation");
  EXPECT_GE(deviation, 0.0);
  EXPECT_LT(deviation, 0.08);
  EXPECT_GT(cooling.read_double_attribute("hydro_compared_until_tau"), 1.0);
  EXPECT_GT(cooling.read_double_attribute("homogeneous_until_tau"), 0.1);

  // The report is one offline page: figures embedded, nothing fetched.
  const auto page = read_text(run / "report" / "index.html");
  EXPECT_NE(page.find("data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);
  // No NaN in the text (the embedded images are left out: base64 may spell anything).
  std::string text;
  for (std::size_t at = 0; at < page.size();) {
    const auto image = page.find("base64,", at);
    text += page.substr(at, image == std::string::npos ? std::string::npos : image - at);
    if (image == std::string::npos) break;
    at = page.find('"', image);
  }
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find(">nan<"), std::string::npos);  // a table cell printed from NaN
  fs::remove_all(directory);
}

namespace {

// The case a result file was made from, parsed.
freecool::Case stored_case(const fs::path& file) {
  return freecool::parse_case(freecool::h5::InputFile(file).read_string_attribute("case"),
                              file.string());
}

}  // namespace

TEST(CompareCommand, ReuseRerunsTheStagesOfAnotherCase) {
  const auto directory = fresh_directory("compare_reuse");
  std::ofstream(directory / "small.toml") << small_case_text;
  const auto compare = [&](const std::string& options) {
    return shell(executable.string() + " compare " + (directory / "small.toml").string() +
                 " --no-hydro --no-report --no-stability --snapshots-per-decade 2 --set "
                 "preparation.equilibration_collisions=5 --out " + (directory / "run").string() +
                 " " + options + " > " + (directory / "log.txt").string() + " 2>&1");
  };
  ASSERT_EQ(compare(""), 0) << read_text(directory / "log.txt");
  ASSERT_EQ(compare("--reuse --set system.restitution=0.5"), 0) << read_text(directory / "log.txt");
  const auto log = read_text(directory / "log.txt");
  for (const char* file : {"theory.h5", "particles.h5"}) {
    EXPECT_NE(log.find(std::string("not reusing ") + file), std::string::npos) << log;
    EXPECT_EQ(stored_case(directory / "run" / file).system.restitution, 0.5) << file;
  }
  EXPECT_NE(log.find("system.restitution was 0.9, is now 0.5"), std::string::npos) << log;
  EXPECT_EQ(stored_case(directory / "run" / "comparison.h5").system.restitution, 0.5);
  // The same case again: everything is reused.
  ASSERT_EQ(compare("--reuse --set system.restitution=0.5"), 0) << read_text(directory / "log.txt");
  EXPECT_NE(read_text(directory / "log.txt").find("particles: reusing particles.h5"),
            std::string::npos);
  fs::remove_all(directory);
}

TEST(CompareCommand, RejectsAnElasticCaseWithStatusTwo) {
  const auto directory = fresh_directory("compare_elastic");
  write_small_case(directory / "small.toml");
  const std::string command = executable.string() + " compare " + (directory / "small.toml").string() +
                              " --set system.restitution=1.0 --out " + (directory / "run").string() +
                              " > /dev/null 2>&1";
  EXPECT_EQ(shell(command), 2);
  fs::remove_all(directory);
}

namespace {

void write_small_sweep(const fs::path& directory) {
  write_small_case(directory / "base.toml");
  std::ofstream(directory / "sweep.toml") << R"(case = "base.toml"
restitution = [0.7, 0.95]
phi = [-1e-3, 1e-3]
set = ["system.particles=400", "run.stop_tau=2", "preparation.equilibration_collisions=10"]
snapshots_per_decade = 3
[diagram]
critical_restitution = 0.97
)";
}

struct SweepResult {
  std::vector<std::string> final_state;
  std::vector<std::vector<std::string>> states;
};

SweepResult read_sweep(const fs::path& file) {
  freecool::h5::InputFile sweep(file);
  const auto points = sweep.open_group("points");
  SweepResult result;
  result.final_state = points.read_strings("final_state");
  for (const auto& name : points.read_strings("name"))
    result.states.push_back(points.open_group(name).read_strings("state"));
  return result;
}

}  // namespace

TEST(SweepCommand, KilledSweepResumesAndTwoRanksGiveTheSameDiagram) {
  const auto directory = fresh_directory("sweep");
  write_small_sweep(directory);
  const auto sweep_file = (directory / "sweep.toml").string();

  // Reference: one rank, uninterrupted.
  ASSERT_EQ(shell(executable.string() + " sweep " + sweep_file + " --out " +
                  (directory / "one").string() + " > " + (directory / "one.log").string() + " 2>&1"),
            0)
      << read_text(directory / "one.log");
  const auto reference = read_sweep(directory / "one" / "sweep.h5");
  ASSERT_EQ(reference.final_state.size(), 4u);
  EXPECT_TRUE(fs::exists(directory / "one" / "phase_diagram.html"));
  EXPECT_TRUE(fs::exists(directory / "one" / "phase_diagram_r_phi.png"));
  EXPECT_TRUE(fs::exists(directory / "one" / "phase_diagram_r_gamma.png"));

  // Killed: start in a new process group, wait for the first finished point, kill the group.
  const auto killed = directory / "killed";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    setpgid(0, 0);
    execl(executable.c_str(), executable.c_str(), "sweep", sweep_file.c_str(), "--out",
          killed.c_str(), "--no-draw", static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(child, child);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  auto finished = [&] {
    int count = 0;
    if (fs::exists(killed / "points"))
      for (const auto& entry : fs::directory_iterator(killed / "points"))
        count += fs::exists(entry.path() / "comparison.h5");
    return count;
  };
  while (finished() < 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(-child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  const int finished_at_kill = finished();
  ASSERT_GE(finished_at_kill, 1);
  ASSERT_LT(finished_at_kill, 4) << "the sweep ended before it could be killed";
  EXPECT_FALSE(fs::exists(killed / "sweep.h5"));
  // Remember the finished points' files: a resumed sweep must not redo them.
  std::vector<std::pair<fs::path, fs::file_time_type>> kept;
  for (const auto& entry : fs::directory_iterator(killed / "points"))
    if (fs::exists(entry.path() / "comparison.h5"))
      kept.emplace_back(entry.path() / "comparison.h5", fs::last_write_time(entry.path() / "comparison.h5"));

  // Resumed on two ranks.
  const std::string mpirun = "mpirun --allow-run-as-root --oversubscribe -n 2 ";
  ASSERT_EQ(shell(mpirun + executable.string() + " sweep " + sweep_file + " --out " + killed.string() +
                  " --no-draw > " + (directory / "resume.log").string() + " 2>&1"),
            0)
      << read_text(directory / "resume.log");
  const auto log = read_text(directory / "resume.log");
  EXPECT_NE(log.find(std::to_string(finished_at_kill) + " finished before"), std::string::npos) << log;
  EXPECT_NE(log.find("on 2 rank(s)"), std::string::npos) << log;
  for (const auto& [file, time] : kept) EXPECT_EQ(fs::last_write_time(file), time) << file;
  const auto resumed = read_sweep(killed / "sweep.h5");
  EXPECT_EQ(resumed.final_state, reference.final_state);
  EXPECT_EQ(resumed.states, reference.states);

  // A fresh two-rank sweep gives the same diagram as one rank.
  ASSERT_EQ(shell(mpirun + executable.string() + " sweep " + sweep_file + " --out " +
                  (directory / "two").string() + " --no-draw > " + (directory / "two.log").string() +
                  " 2>&1"),
            0)
      << read_text(directory / "two.log");
  const auto two = read_sweep(directory / "two" / "sweep.h5");
  EXPECT_EQ(two.final_state, reference.final_state);
  EXPECT_EQ(two.states, reference.states);
  fs::remove_all(directory);
}

namespace {

// The folder of a sweep's only point under OUT/points.
fs::path only_point(const fs::path& out) {
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(out / "points")) folders.push_back(entry.path());
  EXPECT_EQ(folders.size(), 1u);
  return folders.empty() ? out / "points" / "none" : folders.front();
}

// Writes DIR/sweep.toml (on DIR/base.toml, the small case, with `rest` appended) and runs
// it into DIR/out, its output in DIR/log.txt; returns the exit status.
int sweep_small_case(const fs::path& directory, const std::string& rest) {
  std::ofstream(directory / "base.toml") << small_case_text;
  std::ofstream(directory / "sweep.toml")
      << "case = \"base.toml\"\nphi = [0.0]\nsnapshots_per_decade = 2\n" << rest;
  return shell(executable.string() + " sweep " + (directory / "sweep.toml").string() +
               " --no-draw --out " + (directory / "out").string() + " > " +
               (directory / "log.txt").string() + " 2>&1");
}

}  // namespace

// A point's folder is named by its case: a changed `set` runs new points in new folders
// and leaves the finished ones of the old case as they were.
TEST(SweepCommand, ReuseRunsThePointsOfAnotherCaseInTheirOwnFolders) {
  const auto directory = fresh_directory("sweep_reuse");
  const auto sweep = [&](const std::string& set) {
    return sweep_small_case(directory, "restitution = [0.8, 0.9]\nset = [\"preparation."
                                       "equilibration_collisions=5\", " + set + "]\n");
  };
  ASSERT_EQ(sweep("\"run.stop_tau=1\""), 0) << read_text(directory / "log.txt");
  std::vector<std::pair<fs::path, fs::file_time_type>> old_points;
  for (const auto& entry : fs::directory_iterator(directory / "out" / "points"))
    old_points.emplace_back(entry.path() / "comparison.h5",
                            fs::last_write_time(entry.path() / "comparison.h5"));
  ASSERT_EQ(old_points.size(), 2u);
  ASSERT_EQ(sweep("\"run.stop_tau=0.5\", \"preparation.seed=7\""), 0)
      << read_text(directory / "log.txt");
  const auto log = read_text(directory / "log.txt");
  EXPECT_NE(log.find("0 finished before"), std::string::npos) << log;
  for (const auto& [file, time] : old_points) EXPECT_EQ(fs::last_write_time(file), time) << file;
  // Every point's result is of the new case, and sweep.h5 shows it.
  freecool::h5::InputFile collected(directory / "out" / "sweep.h5");
  const auto points = collected.open_group("points");
  for (const auto& name : points.read_strings("name")) {
    for (const auto& [file, time] : old_points) EXPECT_NE(file.parent_path().filename(), name);
    const auto c = stored_case(directory / "out" / "points" / name / "comparison.h5");
    EXPECT_EQ(c.preparation.seed, 7u) << name;
    EXPECT_EQ(c.run.stop_tau, 0.5) << name;
    const auto tau = points.open_group(name).read_doubles("tau");
    ASSERT_FALSE(tau.empty());
    EXPECT_LE(tau.back(), 0.5) << name;
  }
  // The same sweep again: both points are finished.
  ASSERT_EQ(sweep("\"run.stop_tau=0.5\", \"preparation.seed=7\""), 0);
  EXPECT_NE(read_text(directory / "log.txt").find("2 finished before"), std::string::npos);
  fs::remove_all(directory);
}

// A point finished without hydro is not finished for a sweep that runs hydro.
TEST(SweepCommand, ReuseRedoesAPointWithoutTheHydroItNowNeeds) {
  const auto directory = fresh_directory("sweep_reuse_hydro");
  const auto sweep = [&](const std::string& hydro) {
    return sweep_small_case(directory, "restitution = [0.9]\nset = [\"preparation.equilibration_"
                                       "collisions=5\", \"run.stop_tau=0.5\", \"hydro.cells=8\"]\n"
                                       "hydro = " + hydro + "\n");
  };
  ASSERT_EQ(sweep("false"), 0) << read_text(directory / "log.txt");
  ASSERT_EQ(sweep("true"), 0) << read_text(directory / "log.txt");
  const auto log = read_text(directory / "log.txt");
  EXPECT_NE(log.find("hydro was false, is now true"), std::string::npos) << log;
  freecool::h5::InputFile comparison(only_point(directory / "out") / "comparison.h5");
  EXPECT_TRUE(comparison.exists("hydro_classification"));
  fs::remove_all(directory);
}

// A point whose compare run fails keeps its output in its folder, and the sweep shows its end.
// The failing run is a stand-in executable ($FREECOOL_EXECUTABLE), so nothing is computed.
TEST(SweepCommand, AFailedPointKeepsItsLogAndShowsItsEnd) {
  const auto directory = fresh_directory("sweep_failed_point");
  std::ofstream(directory / "base.toml") << small_case_text;
  std::ofstream(directory / "sweep.toml") << "case = \"base.toml\"\nrestitution = [0.9]\nphi = [0.0]\n";
  std::ofstream(directory / "failing") << "#!/bin/sh\necho starting\necho 'the reason it failed' >&2\nexit 1\n";
  fs::permissions(directory / "failing", fs::perms::owner_all);
  EXPECT_EQ(shell("FREECOOL_EXECUTABLE=" + (directory / "failing").string() + " " +
                  executable.string() + " sweep " + (directory / "sweep.toml").string() +
                  " --no-draw --out " + (directory / "out").string() + " > " +
                  (directory / "log.txt").string() + " 2>&1"),
            1);
  const auto log = read_text(directory / "log.txt");
  EXPECT_NE(log.find("FAILED (status 1)"), std::string::npos) << log;
  EXPECT_NE(log.find("the reason it failed"), std::string::npos) << log;
  const auto point_log = only_point(directory / "out") / "compare.log";
  EXPECT_EQ(read_text(point_log), "starting\nthe reason it failed\n");
  fs::remove_all(directory);
}

TEST(SweepCommand, BadSweepFileIsInputError) {
  const auto directory = fresh_directory("sweep_bad");
  write_small_case(directory / "base.toml");
  std::ofstream(directory / "bad.toml") << "case = \"base.toml\"\nrestitution = [1.5]\nphi = [0.0]\n";
  EXPECT_EQ(shell(executable.string() + " sweep " + (directory / "bad.toml").string() +
                  " --out " + (directory / "out").string() + " > /dev/null 2>&1"),
            2);
  std::ofstream(directory / "unknown.toml") << "case = \"base.toml\"\nrestitution = [0.9]\nphi = [0.0]\nspeed = 3\n";
  EXPECT_EQ(shell(executable.string() + " sweep " + (directory / "unknown.toml").string() +
                  " --out " + (directory / "out").string() + " > /dev/null 2>&1"),
            2);
  fs::remove_all(directory);
}

// The paper's clear cases (its 2D system: N = 6400, nu = 0.0578): r = 0.99 with a weak
// shoulder phi = 1e-5 cools homogeneously (HC) - r is above the shear r_c of this box;
// r = 0.6 with a weak well phi = -1e-4 forms inelastic clusters (CL) long before the well
// acts (fig. 56). The heaviest test of the suite (~30 s): particles only, no hydro/report.
TEST(CompareCommand, PaperClearCasesAreClassifiedAsThePaperReports) {
  const auto directory = fresh_directory("paper_cases");
  std::ofstream(directory / "paper.toml") << R"([system]
dimension = 2
particles = 6400
packing_fraction = 0.0578
restitution = 0.99
[potential]
phi = 1e-5
[preparation]
seed = 1
equilibration_collisions = 20
[run]
stop_tau = 30.0
[hydro]
cells = 64
)";
  struct Expectation {
    const char* name;
    std::string overrides;
    const char* final_state;
  };
  for (const auto& expected :
       {Expectation{"hc", "--set system.restitution=0.99 --set potential.phi=1e-5", "HC"},
        Expectation{"cl", "--set system.restitution=0.6 --set potential.phi=-1e-4 --set run.stop_tau=10", "CL"}}) {
    const auto out = directory / expected.name;
    const std::string command = executable.string() + " compare " + (directory / "paper.toml").string() +
                                " " + expected.overrides + " --no-hydro --no-report --no-stability "
                                "--snapshots-per-decade 3 --out " + out.string() + " > " +
                                (directory / "log.txt").string() + " 2>&1";
    ASSERT_EQ(shell(command), 0) << read_text(directory / "log.txt");
    freecool::h5::InputFile comparison(out / "comparison.h5");
    EXPECT_EQ(comparison.read_string_attribute("final_state"), expected.final_state)
        << expected.name << "\n" << read_text(directory / "log.txt");
    const auto states = comparison.open_group("classification").read_strings("state");
    EXPECT_EQ(states.front(), "HC") << expected.name;  // both start homogeneous
  }
  fs::remove_all(directory);
}
