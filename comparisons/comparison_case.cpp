// The resolved cases of a comparison (see comparison_case.hpp).
#include "comparisons/comparison_case.hpp"

#include <fmt/format.h>

#include <set>
#include <string>

#include "comparisons/case_keys.hpp"
#include "comparisons/hydro_grid.hpp"
#include "core/clock.hpp"
#include "stability/analysis.hpp"
#include "stability/cooling.hpp"

namespace freecool::comparisons {

namespace {

double nine_significant_digits(double value) {
  return std::stod(fmt::format("{:.9g}", value));
}

}  // namespace

double analysis_clock_end(const Case& user_case) {
  if (user_case.run.stop_tau) return *user_case.run.stop_tau;
  const auto theory = stability::integrate_cooling(user_case);
  return theory.tau.empty() ? 100.0 : theory.tau.back();
}

std::vector<double> analysis_snapshot_taus(const Case& user_case, int per_decade, double end_tau) {
  std::set<double> taus(user_case.output.snapshots_tau.begin(),
                        user_case.output.snapshots_tau.end());
  for (double tau : LogClock(user_case.output.first_tau, per_decade).until(end_tau))
    taus.insert(tau);
  std::vector<double> rounded;
  for (double tau : taus) rounded.push_back(nine_significant_digits(tau));
  return rounded;
}

void require_comparable(const Case& user_case) {
  if (!user_case.dissipative())
    throw InputError(fmt::format(
        "system.restitution = {}: compare needs a cooling gas (restitution < 1)",
        user_case.system.restitution));
  stability::base_state(user_case);
}

void require_hydro_start(const Case& user_case) {
  if (user_case.hydro.initial == "homogeneous")
    throw InputError(
        "hydro.initial = \"homogeneous\": the hydro alone (compare --no-particles, a sweep's "
        "particle_runs = false) needs a perturbed start to classify growth against; allowed: "
        "\"random\" (with hydro.perturbation > 0), \"mode\" or \"file\"");
  if (user_case.hydro.initial != "file" && user_case.hydro.perturbation <= 0.0)
    throw InputError(fmt::format(
        "hydro.perturbation = {}: the hydro alone (compare --no-particles, a sweep's "
        "particle_runs = false) needs a perturbed start; allowed: > 0",
        user_case.hydro.perturbation));
}

Case comparison_case(const Case& user_case, int snapshots_per_decade) {
  const auto taus =
      analysis_snapshot_taus(user_case, snapshots_per_decade, analysis_clock_end(user_case));
  // hydro.cells = "auto" becomes its count, so a stored comparison (and a sweep's check of
  // its finished points) compares the grid the stages used.
  return with_case_keys(with_resolved_cells(user_case), {{"output.snapshots_tau", taus}});
}

Case hydro_case(const Case& comparison_case, const std::filesystem::path& initial_file) {
  return with_case_keys(comparison_case, {{"hydro.initial", std::string("file")},
                                          {"hydro.initial_file", initial_file.string()}});
}

}  // namespace freecool::comparisons
