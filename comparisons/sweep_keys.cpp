// The sweep-file key table (sweep_keys.hpp).
#include "comparisons/sweep_keys.hpp"

namespace freecool::comparisons {

std::vector<KeyDoc> sweep_key_docs() {
  return {
      {"case", "string", "required", "a case file", "the base case, relative to the sweep file"},
      {"restitution", "array of floats", "required", "0 < r < 1, distinct", "axis: restitution r"},
      {"phi", "array of floats", "required", "distinct",
       "axis: step height phi (< 0 well, > 0 shoulder)"},
      {"particles", "array of integers", "the base case's", "as system.particles, distinct",
       "axis: number of particles N"},
      {"packing_fraction", "array of floats", "the base case's",
       "as system.packing_fraction, distinct", "axis: packing fraction nu"},
      {"dimension", "array of integers", "the base case's", "2 or 3, distinct",
       "axis: dimension D"},
      {"width", "array of floats", "the base case's", "as potential.width, distinct",
       "axis: step radius omega"},
      {"seeds", "integer or array of integers", "the base case's seed",
       "a count 1..10000, or distinct seeds 0..2^63-1",
       "realisations of each grid point: a count (the base case's preparation.seed and the next "
       "ones) or the seeds; sweep.h5 /grid gives their state probabilities"},
      {"set", "array of strings", "[]", "\"KEY=VALUE\" of case keys", "overrides for every point"},
      {"hydro", "boolean", "false", "true, false", "run the hydro stage at every point"},
      {"particle_runs", "boolean", "true", "true, false",
       "run the particles at every point; false: the hydro alone, from each point's "
       "hydro.initial (not \"homogeneous\"), as compare --no-particles"},
      {"snapshots_per_decade", "integer", "5", "1..100", "as compare --snapshots-per-decade"},
      {"diagram.critical_restitution", "float", "0", "0 <= r_c < 1",
       "r_c of the r-phi lines (0: the theory's shear r_c of the base case)"},
      {"diagram.gamma_critical_restitutions", "array of floats", "[0.9, 0.6]", "0 < r_c < 1",
       "the r_c of the r-Gamma* lines"},
      {"diagram.temperatures", "array of floats", "[1e-3, 1e-4, 1e-5]", "T_g > 0",
       "temperatures of the swept r-phi lines phi_c = Gamma*_c T_g"},
      {"quick", "table", "none", "any top-level key but quick and diagram",
       "keys replacing the top-level ones under --quick"},
  };
}

std::vector<std::string> sweep_top_keys() {
  std::vector<std::string> keys;
  for (const auto& key : sweep_key_docs())
    if (key.key.find('.') == std::string::npos) keys.push_back(key.key);
  keys.push_back("diagram");
  return keys;
}

}  // namespace freecool::comparisons
