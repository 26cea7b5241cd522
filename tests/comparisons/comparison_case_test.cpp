// The resolved cases of a comparison: keys set on a case read back (through the text a stage
// is given) to the same Case; the analysis clock's snapshot times against the clock's closed
// form; where that clock ends, against Haff's law.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "comparisons/case_keys.hpp"
#include "comparisons/comparison_case.hpp"
#include "small_case.hpp"

namespace fs = std::filesystem;
using namespace freecool;
using namespace freecool::comparisons;

namespace {

const std::string small_case = small_case_text;

Case user_case(const std::vector<std::string>& overrides = {}) {
  return parse_case(small_case, "cases/small.toml", overrides);
}

std::string without_snapshots(std::string text) {
  const auto at = text.find("\nsnapshots_tau = ");
  if (at != std::string::npos) text.erase(at, text.find('\n', at + 1) - at);
  return text;
}

}  // namespace

// First tau 1, one sample per decade: 1, 10, 100 (the last one the end itself).
TEST(ComparisonCase, SnapshotTausJoinTheCasesAndTheClock) {
  const auto c = user_case({"output.first_tau=1.0", "output.snapshots_tau=[3.0, 0.25]"});
  EXPECT_EQ(analysis_snapshot_taus(c, 1, 100.0),
            (std::vector<double>{0.0, 0.25, 1.0, 3.0, 10.0, 100.0}));
}

// 0.01 * 10^(1/5) = 0.015848931924611..., kept to 9 significant digits.
TEST(ComparisonCase, SnapshotTausHaveNineSignificantDigits) {
  const auto c = user_case({"output.snapshots_tau=[]"});
  EXPECT_EQ(analysis_snapshot_taus(c, 5, 0.02), (std::vector<double>{0.0, 0.01, 0.0158489319, 0.02}));
}

TEST(ComparisonCase, ResolvedTextReadsBackToTheSameCase) {
  const auto directory = fs::temp_directory_path() / ("freecool_case_" + std::to_string(getpid()));
  fs::create_directories(directory);
  const Case user = user_case({"system.restitution=0.8"});
  const Case resolved = comparison_case(user, 5);
  EXPECT_EQ(resolved.name, "small");
  // The case's own (0, 1.5) and the clock from 0.01 to the stop tau 2.
  EXPECT_EQ(resolved.output.snapshots_tau,
            (std::vector<double>{0.0, 0.01, 0.0158489319, 0.0251188643, 0.0398107171,
                                 0.0630957344, 0.1, 0.158489319, 0.251188643, 0.398107171,
                                 0.630957344, 1.0, 1.5, 1.58489319, 2.0}));
  EXPECT_EQ(resolved.system.restitution, 0.8);
  write_case_file(directory / "case.toml", resolved);
  const Case read = load_case(directory / "case.toml");
  EXPECT_EQ(read.text, resolved.text);
  EXPECT_EQ(read.output.snapshots_tau, resolved.output.snapshots_tau);
  EXPECT_EQ(read.system.restitution, 0.8);
  EXPECT_EQ(read.potential.phi, user.potential.phi);
  EXPECT_EQ(read.run.stop_tau, user.run.stop_tau);
  // Only the snapshot line differs from the user's case.
  EXPECT_EQ(without_snapshots(user.text), without_snapshots(resolved.text));
  fs::remove_all(directory);
}

TEST(ComparisonCase, ClockEndsAtTheStopTau) {
  EXPECT_EQ(analysis_clock_end(user_case()), 2.0);
}

// Hard spheres (phi = 0) cool by Haff's law, C = (2D/(1 - r^2)) ln(1 + tau): a stop after C
// collisions per particle is at tau = exp(C (1 - r^2)/(2D)) - 1.
TEST(ComparisonCase, WithoutStopTauTheClockEndsWhereTheTheoryStops) {
  std::string text = small_case;
  text.replace(text.find("stop_tau = 2.0"), 14, "stop_collisions_per_particle = 30.0");
  const Case c = parse_case(text, "small.toml", {"potential.phi=0.0"});
  const double r = 0.9, D = 2.0;
  EXPECT_NEAR(analysis_clock_end(c), std::expm1(30.0 * (1.0 - r * r) / (2.0 * D)), 1e-6);
}

TEST(ComparisonCase, HydroCaseStartsFromTheGivenFile) {
  const auto file = fs::temp_directory_path() / ("freecool_initial \"" + std::to_string(getpid()) + ".h5");
  const Case resolved = comparison_case(user_case(), 5);
  EXPECT_THROW(hydro_case(resolved, file), InputError);  // no such file yet
  std::ofstream(file) << "";
  const Case hydro = hydro_case(resolved, file);
  EXPECT_EQ(hydro.hydro.initial, "file");
  EXPECT_EQ(hydro.hydro.initial_file, file.string());
  EXPECT_EQ(hydro.output.snapshots_tau, resolved.output.snapshots_tau);
  EXPECT_EQ(parse_case(hydro.text, "hydro_case.toml").hydro.initial_file, file.string());
  fs::remove(file);
}

TEST(CaseKeys, SetsEachKindOfValueAndValidates) {
  const Case base = user_case();
  const Case changed = with_case_keys(
      base, {{"system.particles", std::int64_t{900}}, {"system.restitution", 0.7},
             {"hydro.mode", std::string("density")}, {"stability.temperatures", std::vector<double>{1e-2}}});
  EXPECT_EQ(changed.system.particles, 900);
  EXPECT_EQ(changed.system.restitution, 0.7);
  EXPECT_EQ(changed.hydro.mode, "density");
  EXPECT_EQ(changed.stability.temperatures, (std::vector<double>{1e-2}));
  EXPECT_EQ(changed.potential.phi, base.potential.phi);
  EXPECT_EQ(changed.name, base.name);
  EXPECT_THROW(with_case_keys(base, {{"system.restitution", 1.5}}), InputError);
  EXPECT_THROW(with_case_keys(base, {{"system.speed", 1.0}}), InputError);
  EXPECT_THROW(with_case_keys(base, {{"restitution", 0.5}}), InputError);
}
