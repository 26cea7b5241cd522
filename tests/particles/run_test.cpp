// The particle run end to end (particles/run.hpp and `freecool particles`): the result file's
// datasets (interface.md), the sampling clocks, snapshots, energy bookkeeping in the output,
// determinism (same seed, same trajectory), bit-identical resume and periodic checkpoints,
// bad input (InputError / exit status 2) and SIGINT (checkpoint, then --resume completes).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/h5.hpp"
#include "helpers.hpp"
#include "particles/run.hpp"

namespace freecool::particles {
namespace {

namespace fs = std::filesystem;

// Per process: two test processes (or two checkouts testing at once) never share a folder.
fs::path scratch_root() {
  return fs::temp_directory_path() / ("freecool_particles_tests_" + std::to_string(::getpid()));
}

fs::path scratch_path(const std::string& name) { return scratch_root() / name; }

// The process's scratch folder goes when its tests end.
struct RemoveScratch : ::testing::Environment {
  void TearDown() override { fs::remove_all(scratch_root()); }
};
const auto* const remove_scratch = ::testing::AddGlobalTestEnvironment(new RemoveScratch);

fs::path scratch(const std::string& name) {  // emptied
  const fs::path dir = scratch_path(name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string cooling_case_text(double stop_tau, std::uint64_t seed = 1, const std::string& extra = "") {
  return fmt::format(
      "[system]\ndimension = 2\nparticles = 400\npacking_fraction = 0.05\nrestitution = 0.9\n"
      "[potential]\nphi = -1e-3\nwidth = 1.5\n[preparation]\nseed = {}\n"
      "equilibration_collisions = 10\n[run]\nstop_tau = {}\ntc = 1e-5\n{}"
      "[output]\nsamples_per_decade = 10\nsnapshots_tau = [0, 0.5, 2]\n",
      seed, stop_tau, extra);
}

RunOptions quiet() {
  RunOptions o;
  o.progress = false;
  o.handle_signals = false;
  return o;
}

const std::vector<std::string> series_names = {
    "time", "tau", "granular_temperature", "kinetic_energy", "potential_energy",
    "energy_dissipated", "kurtosis_component", "kurtosis_speed", "pressure",
    "collisions_per_particle"};

void expect_identical_results(const fs::path& a, const fs::path& b) {
  h5::InputFile fa(a / "particles.h5"), fb(b / "particles.h5");
  auto ta = fa.open_group("timeseries"), tb = fb.open_group("timeseries");
  for (const auto& name : series_names) EXPECT_EQ(ta.read_doubles(name), tb.read_doubles(name)) << name;
  EXPECT_EQ(ta.read_integers("collisions"), tb.read_integers("collisions"));
  EXPECT_EQ(ta.read_integers("events"), tb.read_integers("events"));
  auto sa = fa.open_group("snapshots"), sb = fb.open_group("snapshots");
  ASSERT_EQ(sa.children(), sb.children());
  for (const auto& child : sa.children()) {
    EXPECT_EQ(sa.open_group(child).read_doubles("position"), sb.open_group(child).read_doubles("position"));
    EXPECT_EQ(sa.open_group(child).read_doubles("velocity"), sb.open_group(child).read_doubles("velocity"));
  }
}

// The case text(end) run in one go (directory `tag`_whole), and again (`tag`_split) stopped at
// text(middle) and resumed to text(end): both must end with identical results. Returns the
// uninterrupted run's summary.
RunSummary expect_resume_is_bit_identical(const std::function<std::string(double)>& text,
                                          double middle, double end, const std::string& tag) {
  const auto whole = scratch(tag + "_whole"), split = scratch(tag + "_split");
  const RunSummary uninterrupted = run_particles(parse_case(text(end), "whole"), whole, quiet());
  EXPECT_TRUE(uninterrupted.completed);
  EXPECT_TRUE(run_particles(parse_case(text(middle), "split"), split, quiet()).completed);
  RunOptions resume = quiet();
  resume.resume = true;
  EXPECT_TRUE(run_particles(parse_case(text(end), "split"), split, resume).completed);
  expect_identical_results(whole, split);
  // The file holds the case that completed it.
  EXPECT_EQ(h5::InputFile(whole / "particles.h5").read_string_attribute("case"),
            h5::InputFile(split / "particles.h5").read_string_attribute("case"));
  return uninterrupted;
}

TEST(ParticleRun, WritesTheInterfaceDatasetsOnTheLogClock) {
  const auto dir = scratch("datasets");
  const Case c = parse_case(cooling_case_text(2.0), "datasets");
  RunOptions options = quiet();
  options.check_every_samples = 3;
  const auto summary = run_particles(c, dir, options);
  ASSERT_TRUE(summary.completed);
  EXPECT_EQ(summary.stop_reason, "stop_tau");
  EXPECT_TRUE(summary.invariants.ok()) << summary.invariants.describe();
  EXPECT_TRUE(fs::exists(dir / "particles.xdmf"));
  EXPECT_TRUE(fs::exists(dir / "particles.checkpoint"));

  h5::InputFile file(dir / "particles.h5");
  EXPECT_TRUE(file.has_attribute("case"));
  auto ts = file.open_group("timeseries");
  const auto tau = ts.read_doubles("tau");
  // LogClock(1e-2, 10) below 2, plus tau = 0 and the stop: 0, 0.01 ... 1.58, 2.
  ASSERT_EQ(tau.size(), 2u + 24u);
  EXPECT_EQ(tau.front(), 0.0);
  EXPECT_DOUBLE_EQ(tau[1], 0.01);
  EXPECT_DOUBLE_EQ(tau.back(), 2.0);
  for (const auto& name : series_names) {
    const auto values = ts.read_doubles(name);
    EXPECT_EQ(values.size(), tau.size()) << name;
    for (double v : values) EXPECT_TRUE(std::isfinite(v)) << name;
  }
  EXPECT_EQ(ts.read_integers("collisions").size(), tau.size());
  EXPECT_EQ(ts.read_integers("events").size(), tau.size());
  // Bookkeeping: kinetic + potential + dissipated is the initial total energy.
  const auto K = ts.read_doubles("kinetic_energy"), U = ts.read_doubles("potential_energy"),
             Q = ts.read_doubles("energy_dissipated"), T = ts.read_doubles("granular_temperature");
  EXPECT_NEAR(T.front(), 1.0, 1e-13);
  for (std::size_t k = 0; k < K.size(); ++k)
    EXPECT_NEAR((K[k] + U[k] + Q[k]) / (K[0] + U[0]), 1.0, 1e-10);
  EXPECT_LT(T.back(), 0.25);  // cooled (Haff: 1/9 at tau = 2)
  // The first pressure is the kinetic part N T / V of the prepared state.
  const double L = c.box_side();
  EXPECT_NEAR(ts.read_doubles("pressure").front(), 400.0 / (L * L), 1e-12);

  auto snapshots = file.open_group("snapshots");
  ASSERT_EQ(snapshots.children().size(), 3u);
  const double expected_tau[] = {0.0, 0.5, 2.0};
  for (int k = 0; k < 3; ++k) {
    auto g = snapshots.open_group(fmt::format("{:04d}", k));
    EXPECT_DOUBLE_EQ(g.read_double_attribute("tau"), expected_tau[k]);
    EXPECT_EQ(g.shape("position"), (std::vector<hsize_t>{400, 2}));
    for (double x : g.read_doubles("position")) {
      EXPECT_GE(x, 0.0);
      EXPECT_LT(x, L);
    }
  }
  // The tau = 0 snapshot is the prepared state: T_g = 1 and zero momentum.
  const auto v0 = snapshots.open_group("0000").read_doubles("velocity");
  double sum2 = 0.0, px = 0.0;
  for (std::size_t k = 0; k < v0.size(); ++k) {
    sum2 += v0[k] * v0[k];
    if (k % 2 == 0) px += v0[k];
  }
  EXPECT_NEAR(sum2 / 800.0, 1.0, 1e-12);
  EXPECT_NEAR(px, 0.0, 1e-11);
  auto perf = file.open_group("performance");
  for (const char* name : {"wall_seconds", "events_per_second", "collisions_per_second"})
    EXPECT_TRUE(perf.has_attribute(name)) << name;
  EXPECT_EQ(perf.read_integer_attribute("core_collisions"), ts.read_integers("collisions").back());
}

TEST(ParticleRun, ElasticRunSamplesEvenlyInCollisionsPerParticle) {
  const auto dir = scratch("elastic");
  const Case c = parse_case(
      "[system]\ndimension = 3\nparticles = 500\npacking_fraction = 0.1\nrestitution = 1.0\n"
      "[potential]\nphi = 0.2\n[preparation]\nequilibration_collisions = 5\n"
      "[run]\nstop_collisions_per_particle = 10\n[output]\nelastic_samples = 10\n",
      "elastic");
  const auto summary = run_particles(c, dir, quiet());
  ASSERT_TRUE(summary.completed);
  h5::InputFile file(dir / "particles.h5");
  auto ts = file.open_group("timeseries");
  const auto C = ts.read_doubles("collisions_per_particle");
  ASSERT_EQ(C.size(), 11u);
  for (std::size_t k = 0; k < C.size(); ++k) EXPECT_NEAR(C[k], double(k), 2.0 / 500);
  for (double tau : ts.read_doubles("tau")) EXPECT_EQ(tau, 0.0);
  const auto K = ts.read_doubles("kinetic_energy"), U = ts.read_doubles("potential_energy");
  for (std::size_t k = 0; k < K.size(); ++k) EXPECT_NEAR((K[k] + U[k]) / (K[0] + U[0]), 1.0, 1e-12);
}

TEST(ParticleRun, SameSeedSameTrajectoryOtherSeedOtherTrajectory) {
  const auto a = scratch("seed_a"), b = scratch("seed_b"), c = scratch("seed_c");
  run_particles(parse_case(cooling_case_text(1.0, 5), "a"), a, quiet());
  run_particles(parse_case(cooling_case_text(1.0, 5), "b"), b, quiet());
  run_particles(parse_case(cooling_case_text(1.0, 6), "c"), c, quiet());
  expect_identical_results(a, b);
  h5::InputFile fa(a / "particles.h5"), fc(c / "particles.h5");
  EXPECT_NE(fa.open_group("timeseries").read_doubles("granular_temperature"),
            fc.open_group("timeseries").read_doubles("granular_temperature"));
}

TEST(ParticleRun, ResumeAndPeriodicCheckpointsAreBitIdentical) {
  // Stop at tau = 0.7 (off the clock), then resume to tau = 2.
  expect_resume_is_bit_identical([](double tau) { return cooling_case_text(tau); }, 0.7, 2.0,
                                 "cooling");
  // Checkpointing after every batch of events does not perturb the trajectory.
  const auto whole = scratch_path("cooling_whole"), often = scratch("often");
  run_particles(parse_case(cooling_case_text(2.0, 1, "checkpoint_wall_seconds = 1e-9\n"), "often"),
                often, quiet());
  expect_identical_results(whole, often);
}

// Snapshots go to the result file (under its partial name until the run commits it) as they
// are taken: the checkpoint records only their number and times, so it does not grow with them.
TEST(ParticleRun, CheckpointsDoNotCarryTheSnapshots) {
  const auto with = scratch("spool_with"), without = scratch("spool_without");
  auto text = cooling_case_text(2.0);
  run_particles(parse_case(text, "with"), with, quiet());
  text.replace(text.find("snapshots_tau = [0, 0.5, 2]"), 27, "snapshots_tau = []");
  run_particles(parse_case(text, "without"), without, quiet());
  const auto grown = double(fs::file_size(with / "particles.checkpoint")) -
                     double(fs::file_size(without / "particles.checkpoint"));
  EXPECT_LT(grown, 400.0 * 2 * 8);  // less than one snapshot's positions (N D doubles)
  for (const auto& dir : {with, without}) {
    EXPECT_FALSE(fs::exists(dir / "particles.h5.partial"));
    EXPECT_FALSE(fs::exists(dir / "particles.snapshots"));
  }
  EXPECT_EQ(h5::InputFile(with / "particles.h5").open_group("snapshots").children().size(), 3u);
  EXPECT_FALSE(h5::InputFile(without / "particles.h5").exists("snapshots"));
}

TEST(ParticleRun, ResumeIsBitIdenticalForALargeRenumberedSystem) {
  // N >= 16384: the engine renumbers particles along the cells at each maintenance step;
  // the checkpoint must carry that (and the output keep the input order). N > 65536: it also
  // defers insertions far ahead in the queue to a log, which the checkpoint must carry too.
  constexpr int n = 70000;
  auto text = [n](double stop_tau) {
    return fmt::format(
        "[system]\ndimension = 2\nparticles = {}\npacking_fraction = 0.1\nrestitution = 0.95\n"
        "[potential]\nphi = -0.01\n[preparation]\nseed = 3\nequilibration_collisions = 5\n"
        "[run]\nstop_tau = {}\n[output]\nsamples_per_decade = 5\nsnapshots_tau = [0.1, 0.25]\n",
        n, stop_tau);
  };
  const auto a = expect_resume_is_bit_identical(text, 0.12, 0.25, "large");
  EXPECT_GT(a.counts.events() + a.counts.invalidated, 3 * 8 * n);  // several renumberings
}

// The 3D schedule line differs from the 2D one (its TC memory is an array of its own): a resume
// in 3D, on cells (a shoulder) and on neighbour lists (dense hard spheres), must also end as
// the uninterrupted run.
TEST(ParticleRun, ResumeIsBitIdenticalIn3DOnCellsAndOnLists) {
  for (const char* system : {"packing_fraction = 0.05\nrestitution = 0.9\n[potential]\nphi = 1e-3\n",
                             "packing_fraction = 0.45\nrestitution = 0.95\n"}) {
    auto text = [system](double stop_tau) {
      return fmt::format(
          "[system]\ndimension = 3\nparticles = 500\n{}[preparation]\nseed = 4\n"
          "equilibration_collisions = 5\n[run]\nstop_tau = {}\ntc = 1e-5\n"
          "[output]\nsamples_per_decade = 10\nsnapshots_tau = [0.5]\n",
          system, stop_tau);
    };
    expect_resume_is_bit_identical(text, 0.37, 1.0, "resume3d");
  }
}

TEST(ParticleRun, ResumeRefusesADifferentCase) {
  const auto dir = scratch("refuse");
  run_particles(parse_case(cooling_case_text(0.3), "refuse"), dir, quiet());
  RunOptions resume = quiet();
  resume.resume = true;
  std::string text = cooling_case_text(1.0);
  text.replace(text.find("restitution = 0.9"), 17, "restitution = 0.8");
  EXPECT_THROW(run_particles(parse_case(text, "refuse"), dir, resume), InputError);
  EXPECT_THROW(run_particles(parse_case(cooling_case_text(1.0), "none"), scratch("none"), resume),
               InputError);
}

TEST(ParticleRun, BadGeometryIsAnInputErrorNamingTheKey) {
  auto expect_message = [](const std::string& text, const std::string& key) {
    try {
      run_particles(parse_case(text, "bad"), scratch("bad"), quiet());
      ADD_FAILURE() << "no InputError for " << key;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(key), std::string::npos) << error.what();
    }
  };
  // Denser than the triangular lattice allows (0.8667 for N = 400).
  expect_message("[system]\ndimension = 2\nparticles = 400\npacking_fraction = 0.9\n"
                 "restitution = 0.9\n[run]\nstop_tau = 1\n",
                 "system.packing_fraction");
  // Denser than FCC allows (0.7405 for N = 4 m^3).
  expect_message("[system]\ndimension = 3\nparticles = 500\npacking_fraction = 0.75\n"
                 "restitution = 0.9\n[run]\nstop_tau = 1\n",
                 "system.packing_fraction");
  // A box narrower than three interaction ranges.
  expect_message("[system]\ndimension = 2\nparticles = 4\npacking_fraction = 0.3\n"
                 "restitution = 0.9\n[potential]\nphi = -0.1\n[run]\nstop_tau = 1\n",
                 "system.particles");
}

// ---- the command line -----------------------------------------------------------------------

int run_shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
int run_command(const std::string& arguments) {
  return run_shell(std::string(FREECOOL_EXECUTABLE) + " " + arguments);
}

fs::path write_case(const fs::path& dir, const std::string& text) {
  const auto path = dir / "case.toml";
  std::ofstream(path) << text;
  return path;
}

TEST(ParticlesCommand, RunsACaseAndRejectsBadInputWithStatus2) {
  const auto dir = scratch("cli");
  const auto file = write_case(dir, cooling_case_text(0.5));
  EXPECT_EQ(run_command("particles " + file.string() + " --quiet --out " + (dir / "ok").string() +
                        " > /dev/null"),
            0);
  EXPECT_TRUE(fs::exists(dir / "ok" / "particles.h5"));
  const std::string base = "particles " + file.string() + " --quiet --out " + (dir / "bad").string();
  EXPECT_EQ(run_command(base + " --set system.packing_fraction=0.9 2> /dev/null"), 2);
  EXPECT_EQ(run_command(base + " --set system.no_such_key=1 2> /dev/null"), 2);
  EXPECT_EQ(run_command(base + " --set system.particles=4 --set system.packing_fraction=0.3 2> /dev/null"), 2);
  EXPECT_EQ(run_command(base + " --resume 2> /dev/null"), 2);  // no checkpoint there
  EXPECT_EQ(run_command("particles " + (dir / "missing.toml").string() + " 2> /dev/null"), 2);
}

TEST(ParticlesCommand, SigintWritesACheckpointAndResumeCompletes) {
  const auto dir = scratch("sigint");
  const auto file = write_case(
      dir, "[system]\ndimension = 2\nparticles = 2000\npacking_fraction = 0.1\nrestitution = 1.0\n"
           "[preparation]\nequilibration_collisions = 1\n[run]\nstop_wall_seconds = 60\n");
  const std::string run = "particles " + file.string() + " --quiet --out " + dir.string();
  // timeout --preserve-status returns the command's own status: 128 + SIGINT = 130.
  EXPECT_EQ(run_shell("timeout --preserve-status -s INT 1.5 " + std::string(FREECOOL_EXECUTABLE) +
                      " " + run + " 2> /dev/null"),
            130);
  EXPECT_TRUE(fs::exists(dir / "particles.checkpoint"));
  EXPECT_FALSE(fs::exists(dir / "particles.h5"));
  EXPECT_EQ(run_command(run + " --resume --set run.stop_wall_seconds=2.5 > /dev/null"), 0);
  EXPECT_TRUE(fs::exists(dir / "particles.h5"));
}

// A run killed (SIGKILL: no last checkpoint) after a checkpoint, with samples and snapshots
// in its partial result file past that checkpoint, and resumed: the same file as a run that
// was never stopped.
TEST(ParticlesCommand, KilledRunResumedGivesTheUninterruptedResult) {
  const auto dir = scratch("killed");
  const std::string text =
      "[system]\ndimension = 2\nparticles = 3000\npacking_fraction = 0.05\nrestitution = 0.9\n"
      "[potential]\nphi = -1e-3\n[preparation]\nequilibration_collisions = 2\n"
      "[run]\nstop_tau = 6\ncheckpoint_wall_seconds = 0.2\n"
      "[output]\nsamples_per_decade = 40\nsnapshots_tau = [0, 0.2, 0.5, 1, 1.5, 2, 3, 4, 5, 6]\n";
  const auto file = write_case(dir, text);
  const std::string killed = (dir / "killed").string(), whole = (dir / "whole").string();
  EXPECT_EQ(run_command("particles " + file.string() + " --quiet --out " + whole + " > /dev/null"),
            0);
  // Killed 0.5 s after its first checkpoint (or after it ended, if it is that quick).
  const std::string exe = FREECOOL_EXECUTABLE;
  run_shell("(" + exe + " particles " + file.string() + " --quiet --out " + killed +
            " > /dev/null 2>&1 & pid=$!; while [ ! -e " + killed +
            "/particles.checkpoint ] && kill -0 $pid 2> /dev/null; do sleep 0.02; done; "
            "sleep 0.5; kill -KILL $pid 2> /dev/null; wait $pid) 2> /dev/null");
  ASSERT_TRUE(fs::exists(fs::path(killed) / "particles.checkpoint"));
  if (!fs::exists(fs::path(killed) / "particles.h5")) {
    EXPECT_TRUE(fs::exists(fs::path(killed) / "particles.h5.partial"));
  }
  EXPECT_EQ(run_command("particles " + file.string() + " --quiet --resume --out " + killed +
                        " > /dev/null"),
            0);
  expect_identical_results(whole, killed);
  EXPECT_FALSE(fs::exists(fs::path(killed) / "particles.h5.partial"));
}

}  // namespace
}  // namespace freecool::particles
