// The units table of the result files' datasets (units.hpp). Entries are matched against the
// dataset's path with snapshot numbers written "#": first the whole path, then its last two
// names, then its last name.
#include "core/units.hpp"

#include <cctype>
#include <map>
#include <vector>

namespace freecool::units {
namespace {

const std::string time_unit = "d sqrt(m/T0)";
const std::string velocity = "sqrt(T0/m)";
const std::string energy = "T0";
const std::string one = "1";
const std::string per_collision = "1/s (s: collisions per particle)";

const std::map<std::string, std::string, std::less<>>& table() {
  static const std::map<std::string, std::string, std::less<>> entries = {
      // Clocks and counters.
      {"time", time_unit},
      {"tau", one},
      {"collisions_per_particle", one},
      {"collisions", one},
      {"events", one},
      {"particles", one},
      // Temperatures and energies (per particle or of the whole system: interface.md).
      {"granular_temperature", energy},
      {"kinetic_temperature", energy},
      {"min_temperature", energy},
      {"kinetic_energy", energy},
      {"potential_energy", energy},
      {"energy_dissipated", energy},
      {"flow_kinetic_energy", energy},
      {"total_energy", energy},
      {"temperatures", energy},
      {"phi", energy},
      {"phi_c", energy},
      // Mechanics.
      {"pressure", "T0/d^D"},
      {"momentum", "sqrt(m T0)"},
      {"position", "d"},
      {"image", "L (box sides: the unwrapped position is position + image L)"},
      {"velocity", velocity},
      {"shear_mode_amplitude", velocity},
      {"width", "d"},
      {"wave_number", "1/d"},
      // Dimensionless fields and ratios.
      {"packing_fraction", one},
      {"min_packing_fraction", one},
      {"max_packing_fraction", one},
      {"density_variance", one},
      {"density_mode_amplitude", one},
      {"kurtosis_component", one},
      {"kurtosis_speed", one},
      {"q_haff", one},
      {"inverse_gamma", one},
      {"restitution", one},
      {"gamma_star", one},
      {"dimension", one},
      {"finished", one},
      // comparison.h5 and sweep.h5: classification, structure factors (normalised by N and
      // by N T), clusters, kurtosis, cooling, onset.
      {"density_enhancement", one},
      {"longitudinal_enhancement", one},
      {"shear_enhancement", one},
      {"band_fraction", one},
      {"band_anisotropy", one},
      {"shear_energy_fraction", one},
      {"density_growth", one},
      {"longitudinal_growth", one},
      {"shear_growth", one},
      {"start_tau", one},
      {"crossing_tau", one},
      {"harmonic", one},
      {"density", one},
      {"longitudinal", one},
      {"transverse", one},
      {"density_kmin", one},
      {"longitudinal_kmin", one},
      {"transverse_kmin", one},
      {"shear_rate_kmin", per_collision},
      {"density_rate_kmin", per_collision},
      {"clusters", one},
      {"largest", one},
      {"size", one},
      {"count", one},
      {"cumulative", one},
      {"normalised_size", one},
      {"kurtosis/component", one},
      {"kurtosis/speed", one},
      {"particles_tau", one},
      {"particles_q_haff", one},
      {"theory_tau", one},
      {"theory_q_haff", one},
      {"hydro_tau", one},
      {"hydro_q_haff", one},
      {"predicted_tau", one},
      // comparison.h5 /clusters shapes; sweep.h5 kinetic-energy bumps and kurtosis collapse.
      {"radius_of_gyration", "d"},
      {"largest_radius_of_gyration", "d"},
      {"shape_size", one},
      {"local_packing", one},
      {"percolating", one},
      {"largest_local_packing", one},
      {"largest_percolating", one},
      {"large_clusters_local_packing", one},
      {"mean_local_packing", one},
      {"local_packing_p90", one},
      {"fractal_dimension", one},
      {"fractal_minimum_size", one},
      {"fractal_maximum_size", one},
      {"fractal_clusters", one},
      {"fractal_bins", one},
      {"bump_found", one},
      {"bump_height", one},
      {"bump_onset_tau", one},
      {"bump_peak_tau", one},
      {"kurtosis_collapse/phi_sign", one},
      {"kurtosis_collapse/curves", one},
      {"kurtosis_collapse/spread_inverse_gamma", one},
      {"kurtosis_collapse/spread_tau", one},
      {"kurtosis_collapse/ratio", one},
      {"kurtosis_collapse/inverse_gamma_low", one},
      {"kurtosis_collapse/inverse_gamma_high", one},
      {"kurtosis_collapse/tau_low", one},
      {"kurtosis_collapse/tau_high", one},
      // comparison.h5 /density_pdf: histograms in the packing fraction and their distances.
      {"density_pdf/target_tau", one},
      {"density_pdf/edges", one},
      {"density_pdf/particles", one},
      {"density_pdf/hydro", one},
      {"density_pdf/kolmogorov_smirnov", one},
      {"density_pdf/l1_distance", one},
      {"density_pdf/particles_mean", one},
      {"density_pdf/hydro_mean", one},
      {"density_pdf/particles_deviation", one},
      {"density_pdf/hydro_deviation", one},
      // sweep.h5: realisations of a grid point and their state probabilities.
      {"seed", one},
      {"grid_index", one},
      {"realisations", one},
      {"probability_HC", one},
      {"probability_CL", one},
      {"probability_SS", one},
      {"probability_SB", one},
      {"classified", one},
      {"transient", one},
      {"transient_fraction", one},
      // hydro.h5: the local Knudsen number, mean free path over cell size.
      {"min_knudsen_number", one},
      {"max_knudsen_number", one},
      // stability.h5: rates per collision (scaled time s), velocities in thermal speeds.
      {"dispersion/shear", per_collision},
      {"dispersion/longitudinal_real", per_collision},
      {"dispersion/longitudinal_imag", per_collision},
      {"amplification", one},
      {"rate", per_collision},
  };
  return entries;
}

// `path` with each all-digit name replaced by "#", split into names.
std::vector<std::string> names_of(std::string_view path) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start <= path.size()) {
    auto end = path.find('/', start);
    if (end == std::string_view::npos) end = path.size();
    const std::string_view name = path.substr(start, end - start);
    bool digits = !name.empty();
    for (char c : name) digits = digits && std::isdigit(static_cast<unsigned char>(c));
    if (digits)
      names.emplace_back(1, '#');
    else if (!name.empty())
      names.emplace_back(name);
    start = end + 1;
  }
  return names;
}

}  // namespace

std::string of(std::string_view path) {
  const auto names = names_of(path);
  if (names.empty()) return {};
  std::string whole;
  for (const auto& name : names) {
    if (!whole.empty()) whole += '/';
    whole += name;
  }
  const auto& entries = table();
  if (auto found = entries.find(whole); found != entries.end()) return found->second;
  if (names.size() >= 2) {
    std::string last_two = names[names.size() - 2];
    last_two += '/';
    last_two += names.back();
    if (auto found = entries.find(last_two); found != entries.end()) return found->second;
  }
  if (auto found = entries.find(names.back()); found != entries.end()) return found->second;
  return {};
}

}  // namespace freecool::units
