// The "auto" hydro grid (see hydro_grid.hpp): h = m lambda with lambda = <|v|>/omega_E (Enskog),
// refined until the shortest unstable wavelength 2 pi/k_c has cells_per_unstable_wavelength
// cells; k_c is the larger of the shear and heat critical wave numbers of stability/linear.hpp,
// taken over the temperatures of the run (psi(|phi|/T) moves k_c as the gas cools).
#include "comparisons/hydro_grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "comparisons/case_keys.hpp"
#include "core/kinetic.hpp"
#include "core/transport.hpp"
#include "stability/analysis.hpp"
#include "stability/linear.hpp"

namespace freecool::comparisons {

namespace {

constexpr int most_cells = 4096;

// The lowest temperature the run reaches by Haff's law (T0 = 1): at stop_tau or
// stop_temperature; T0 itself when the run stops only on collisions or wall time.
double final_temperature(const Case& c) {
  const double at_stop_tau = c.run.stop_tau ? kinetic::haff_temperature(*c.run.stop_tau) : 0.0;
  const double at_stop_temperature = c.run.stop_temperature.value_or(0.0);
  const double T = std::max(at_stop_tau, at_stop_temperature);
  return T > 0.0 ? T : 1.0;
}

// Largest critical wave number of shear and heat mode between T0 = 1 and the final T
// (logarithmically spaced; k_c depends on T only through psi(|phi|/T) and s_psi).
double largest_critical_wave_number(const Case& c) {
  stability::BaseState base = stability::base_state(c);
  const double T_end = final_temperature(c);
  const int points = c.potential.phi == 0.0 || T_end >= 1.0 ? 1 : 33;
  double k_c = 0.0;
  for (int q = 0; q < points; ++q) {
    base.granular_temperature = points == 1 ? 1.0 : std::pow(T_end, double(q) / (points - 1));
    for (auto criterion : {stability::Criterion::shear, stability::Criterion::heat})
      k_c = std::max(k_c, stability::critical_wave_number(criterion, base));
  }
  return k_c;
}

}  // namespace

std::string HydroGrid::description() const {
  return fmt::format("hydro.cells = \"auto\": {} cells per direction, h = {:.4g} = {:.3g} mean "
                     "free paths (lambda = {:.4g}), {:.3g} cells per shortest unstable "
                     "wavelength {:.4g}{}",
                     cells, cell_size, cell_size / mean_free_path, mean_free_path,
                     unstable_wavelength / cell_size, unstable_wavelength,
                     limited_by_instability ? " (set by the instability)" : "");
}

HydroGrid auto_hydro_grid(const Case& c) {
  const int D = c.system.dimension;
  const double nu = c.system.packing_fraction, L = c.box_side();
  HydroGrid grid;
  // The hydro's contact value (Torquato's dense form, = Henderson / Carnahan-Starling below
  // freezing), so that lambda here is the hydro's own Knudsen length.
  const double g =
      transport::contact_value(D, nu, transport::ContactCorrelation::dense).g;
  grid.mean_free_path = kinetic::mean_free_path(D, nu, g);
  const double knudsen_cells =
      std::floor(L / (c.hydro.mean_free_paths_per_cell * grid.mean_free_path));
  const double k_min = 2.0 * std::numbers::pi / L;
  const double k_c = largest_critical_wave_number(c);
  grid.unstable_wavelength = k_c > k_min ? 2.0 * std::numbers::pi / k_c : L;
  const double mode_cells = std::ceil(cells_per_unstable_wavelength * L / grid.unstable_wavelength -
                                      1e-9);
  grid.limited_by_instability = mode_cells > knudsen_cells;
  const double cells = std::max(knudsen_cells, mode_cells);
  if (cells > most_cells)
    throw InputError(fmt::format(
        "hydro.cells = \"auto\" with hydro.mean_free_paths_per_cell = {}: the grid would need "
        "{:.0f} cells per direction (L = {:.4g}, lambda = {:.4g}, shortest unstable wavelength "
        "{:.4g}); allowed at most {}: give hydro.cells or a larger mean_free_paths_per_cell",
        c.hydro.mean_free_paths_per_cell, cells, L, grid.mean_free_path,
        grid.unstable_wavelength, most_cells));
  grid.cells = int(cells);
  grid.cell_size = L / grid.cells;
  return grid;
}

Case with_resolved_cells(const Case& c) {
  if (!c.hydro.auto_cells()) return c;
  return with_case_keys(c, {{"hydro.cells", std::int64_t(auto_hydro_grid(c).cells)}});
}

}  // namespace freecool::comparisons
