// Helpers shared by the hydro tests: a case from TOML text (+ overrides) and small field
// utilities. The physics references live in each test, next to the law they check.
#pragma once

#include <string>
#include <vector>

#include "core/case.hpp"
#include "hydro/solver.hpp"

namespace freecool::hydro::testing {

// A 2D, N = 6400, nu = 0.057 gas (the paper's system) with the given extra TOML lines and
// --set style overrides. Stop: run.stop_tau = 1 unless overridden.
inline Case make_case(const std::vector<std::string>& overrides) {
  const std::string text = R"(
[system]
dimension = 2
particles = 6400
packing_fraction = 0.057
restitution = 0.9
[potential]
phi = 0.0
[run]
stop_tau = 1.0
[output]
samples_per_decade = 10
first_tau = 0.01
[hydro]
cells = 8
initial = "homogeneous"
perturbation = 1e-3
)";
  return parse_case(text, "test case", overrides);
}

inline RunOptions quiet_options() {
  RunOptions options;
  options.write_files = false;
  options.keep_final_fields = true;
  options.progress = false;
  return options;
}

}  // namespace freecool::hydro::testing
