// The case: every input of a freecool run, read from a TOML file (+ --set overrides) and
// validated at load. Keys and their documentation: docs/interface.md "Case file" (the
// table `freecool keys --markdown` prints). To add a key: add the field here and one entry
// to the schema table in case.cpp (type, default, allowed range, one line of doc).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace freecool {

// Bad input from the user (case file, override, command line). Programs exit with status 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SystemSpec {
  int dimension = 2;              // system.dimension: 2 or 3
  std::int64_t particles = 0;     // system.particles: N >= 2
  double packing_fraction = 0.0;  // system.packing_fraction: nu
  double restitution = 1.0;       // system.restitution: r in (0, 1]
};

struct PotentialSpec {
  double phi = 0.0;    // potential.phi: step height / T0 (< 0 well, > 0 shoulder, 0 hard)
  double width = 1.5;  // potential.width: omega, step radius in diameters, > 1
};

struct PreparationSpec {
  std::uint64_t seed = 1;                   // preparation.seed
  double equilibration_collisions = 100.0;  // preparation.equilibration_collisions, per particle
};

struct RunSpec {
  // Any subset; the run stops at the first one reached. Unset = not a stop condition.
  std::optional<double> stop_tau;
  std::optional<double> stop_collisions_per_particle;
  std::optional<double> stop_temperature;
  std::optional<double> stop_wall_seconds;
  double tc = 1e-3;                        // run.tc: TC-model time (0 disables)
  std::string tc_units = "collision_time";  // run.tc_units: "collision_time" or "time"
  double tc_speed = 0.0;                   // run.tc_speed: in units of sqrt(T_g/m)
  double elastic_speed = 0.0;              // run.elastic_speed: in units of sqrt(T_g/m)
  double checkpoint_wall_seconds = 300.0;  // run.checkpoint_wall_seconds
};

struct OutputSpec {
  int samples_per_decade = 20;       // output.samples_per_decade (log clock in tau)
  double first_tau = 1e-2;           // output.first_tau: first nonzero sample of the log clock
  int elastic_samples = 50;          // output.elastic_samples: samples of an elastic (r = 1) run
  std::vector<double> snapshots_tau;  // output.snapshots_tau
};

struct TheorySpec {
  double relative_tolerance = 1e-10;  // theory.relative_tolerance (CVODE)
  double absolute_tolerance = 1e-14;  // theory.absolute_tolerance (CVODE, on ln T and C)
};

struct HydroSpec {
  int cells = 128;                     // hydro.cells per direction; 0 = "auto"
  double mean_free_paths_per_cell = 1.0;  // hydro.mean_free_paths_per_cell (with "auto")
  bool auto_cells() const { return cells == 0; }
  std::string initial = "random";      // hydro.initial: homogeneous | random | mode | file
  double perturbation = 1e-3;          // hydro.perturbation: relative amplitude
  std::string mode = "shear";          // hydro.mode: shear | density (with initial = "mode")
  std::string initial_file;            // hydro.initial_file (with initial = "file")
  std::string transport = "enskog";    // hydro.transport: enskog | garzo-dufty
  double cfl = 0.4;                    // hydro.cfl
};

struct StabilitySpec {
  double critical_restitution = 0.0;   // stability.critical_restitution: user r_c (0 = theory)
  std::vector<double> temperatures = {1e-3, 1e-4, 1e-5};  // stability.temperatures
  int restitution_points = 200;        // stability.restitution_points
  double growth_threshold = 10.0;      // stability.growth_threshold: amplification at onset
  int harmonics = 4;                   // stability.harmonics: k = n k_min, n = 1..harmonics
};

struct Case {
  SystemSpec system;
  PotentialSpec potential;
  PreparationSpec preparation;
  RunSpec run;
  OutputSpec output;
  TheorySpec theory;
  HydroSpec hydro;
  StabilitySpec stability;

  std::string name;  // the case file's stem ("demo" for cases/demo.toml)
  std::string text;  // the whole case as TOML text, after --set, with defaults filled in
  std::vector<std::string> defaulted_keys;  // keys neither in the file nor --set (default used)

  double box_side() const;         // L from N and nu
  double number_density() const;   // n = N / L^D
  double enskog_time() const;      // t_E at T0 = 1
  // Nearest-neighbour distance of the preparation lattice (square in 2D, FCC in 3D) that
  // holds N particles in the box (core/geometry.hpp); must exceed one diameter.
  double lattice_nearest_distance() const;
  bool dissipative() const { return system.restitution < 1.0; }
};

// Reads and validates a case. `overrides` are "dotted.key=value" strings (--set): the value
// is read as a TOML value (a bare word is taken as a string). Throws InputError naming the
// key, the value and what is allowed; a TOML syntax error names the line.
Case load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
Case parse_case(std::string_view toml_text, std::string_view source_name,
                const std::vector<std::string>& overrides = {});

// The documented key table (for `freecool keys` and the table of docs/interface.md).
struct KeyDoc {
  std::string key, type, default_value, allowed, doc;
};
std::vector<KeyDoc> case_key_docs();

}  // namespace freecool
