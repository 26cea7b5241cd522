// Fingerprint of a particle trajectory: prepares one of the benchmark cases (a)-(d), advances
// it by a fixed number of queue pops (or to a tau), and prints the event counts and an FNV-1a
// hash of the bits of every final position and velocity. Two builds that print the same line
// follow the same trajectory bit for bit: the check that a restructuring of the engine changed
// no physics and no rounding.
// Usage: trajectory_hash [a | b | c | d | all] [--pops P]
#include <fmt/core.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/kinetic.hpp"
#include "particles/preparation.hpp"

using namespace freecool;
using namespace freecool::particles;

namespace {

struct HashCase {
  std::string label;
  int dimension;
  std::int64_t particles;
  double packing_fraction, restitution, phi, width;
  double stop_tau;  // > 0: run to this tau; otherwise a fixed number of queue pops
};

std::uint64_t fnv1a(std::uint64_t hash, const std::vector<double>& values) {
  for (double v : values) {
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &v, sizeof v);
    for (unsigned char b : bytes) hash = (hash ^ b) * 1099511628211ull;
  }
  return hash;
}

template <int D>
void run(const HashCase& h, std::int64_t pops) {
  const Case c = parse_case(
      fmt::format("[system]\ndimension = {}\nparticles = {}\npacking_fraction = {}\n"
                  "restitution = {}\n[potential]\nphi = {}\nwidth = {}\n[preparation]\nseed = 7\n"
                  "equilibration_collisions = 5\n[run]\nstop_collisions_per_particle = 1.0\n"
                  "tc = 1e-5\ntc_units = \"time\"\n",
                  h.dimension, h.particles, h.packing_fraction, h.restitution, h.phi, h.width),
      h.label);
  Engine<D> engine = prepare_engine<D>(c);
  AdvanceLimits limits;
  if (h.stop_tau > 0.0)
    limits.true_time = kinetic::time_from_tau(h.stop_tau, D, h.packing_fraction, h.restitution);
  else
    limits.max_queue_pops = pops;
  engine.advance(limits);
  std::vector<double> positions, velocities;
  engine.positions_at(engine.current_time(), positions);
  engine.velocities(velocities);
  const std::uint64_t hash = fnv1a(fnv1a(14695981039346656037ull, positions), velocities);
  const EventCounts& n = engine.counts();
  fmt::print("{:<36} core {} capture {} escape {} bounce {} crossings {} list_updates {} "
             "invalidated {} made_elastic {} | T {:.17g} | hash {:016x}\n",
             h.label, n.core, n.capture, n.escape, n.bounce, n.cell_crossing, n.list_updates,
             n.invalidated, n.made_elastic, engine.granular_temperature(), hash);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::string which = "all";
  std::int64_t pops = 2000000;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--pops") && k + 1 < argc) pops = std::atoll(argv[++k]);
    else which = argv[k];
  }
  std::vector<HashCase> cases;
  if (which == "all" || which == "a")
    cases.push_back({"(a) paper 2D well, to tau=100", 2, 6400, 0.0578, 0.99, -1e-3, 1.5, 100.0});
  if (which == "all" || which == "b")
    cases.push_back({"(b) 3D HS N=32000 nu=0.3 elastic", 3, 32000, 0.3, 1.0, 0.0, 1.5, 0.0});
  if (which == "all" || which == "c")
    cases.push_back({"(c) 3D shoulder N=8000 nu=0.0052", 3, 8000, 0.0052, 0.9, 1e-3, 1.5, 0.0});
  if (which == "all" || which == "d")
    for (std::int64_t n : {1000, 10000, 100000})
      cases.push_back({fmt::format("(d) 2D HD nu=0.1 N={}", n), 2, n, 0.1, 1.0, 0.0, 1.5, 0.0});
  if (cases.empty()) {
    fmt::print(stderr, "trajectory_hash: unknown case '{}' (a, b, c, d or all)\n", which);
    return 2;
  }
  for (const HashCase& h : cases) {
    if (h.dimension == 2)
      run<2>(h, pops);
    else
      run<3>(h, pops);
  }
  return 0;
}
