// Throughput of the event-driven engine (particles/engine.hpp) on its benchmark cases:
// events/s (all kinds, cell crossings included), core collisions/s and bytes/particle, each
// the median of several repeats after a warm-up from an equilibrated state (collisions/s also
// with the range over the repeats: on a shared host the spread is part of the figure).
// Case (e) cools the paper's clustered point to tau = 1000 and prints each decade instead.
// Usage: bench_particles [all | table | a | b | c | d | e | f | custom D N nu r phi width
//        [cell_side]] [--repeats K] [--collisions C (per particle, per repeat)] [--skin S
//        (neighbour lists; 0 cells only)] [--tau T (time a cooling run to tau T)]
//        [--seed S (preparation seed, default 7; (e): 1)] [--set key=value (case keys, e.g. run.tc)]
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <optional>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/kinetic.hpp"
#include "particles/preparation.hpp"

using namespace freecool;
using namespace freecool::particles;

namespace {

// CPU seconds of this process: on a shared, loaded machine the wall clock also counts the
// time other jobs held the core; both figures are printed.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct BenchCase {
  std::string label;
  int dimension;
  std::int64_t particles;
  double packing_fraction, restitution, phi, width;
  double cell_side = 0.0;
  double stop_tau = 0.0;  // > 0: time a cooling run to this tau instead of fixed collisions
  double neighbour_skin = -1.0;  // < 0 automatic
  std::uint64_t seed = 7;
  int equilibration_collisions = 5;
  bool decades = false;  // case (e): print each decade of tau instead of repeats
};

std::vector<std::string> case_overrides;  // --set

Case make_case(const BenchCase& b) {
  const std::string text = fmt::format(
      "[system]\ndimension = {}\nparticles = {}\npacking_fraction = {}\nrestitution = {}\n"
      "[potential]\nphi = {}\nwidth = {}\n[preparation]\nseed = {}\nequilibration_collisions = {}\n"
      "[run]\nstop_collisions_per_particle = 1.0\n",
      b.dimension, b.particles, b.packing_fraction, b.restitution, b.phi, b.width, b.seed,
      b.equilibration_collisions);
  return parse_case(text, b.label, case_overrides);
}

// Case (e): one cooling run through the decades of tau, each printed with its wall time,
// events/s, tau per wall second, collisions per particle so far and the share made elastic.
template <int D>
void run_decades(const BenchCase& b) {
  const Case c = make_case(b);
  Engine<D> engine = prepare_engine<D>(c, EngineTuning{b.cell_side, b.neighbour_skin});
  fmt::print("{} D={} N={} nu={} r={} phi={} seed={} tc={} ({})\n", b.label, D, b.particles,
             b.packing_fraction, b.restitution, b.phi, b.seed, c.run.tc, c.run.tc_units);
  double tau0 = 0.0, total = 0.0;
  for (double tau1 = 1.0; tau1 <= b.stop_tau * (1 + 1e-12); tau1 *= 10.0) {
    const EventCounts before = engine.counts();
    const auto start = std::chrono::steady_clock::now();
    AdvanceLimits limits;
    limits.true_time = kinetic::time_from_tau(tau1, D, b.packing_fraction, b.restitution);
    engine.advance(limits);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    total += wall;
    const EventCounts& after = engine.counts();
    const double core = double(after.core - before.core);
    fmt::print("  tau {:>6g}-{:<6g} {:7.2f} s | events/s {:6.3f}M | tau per wall s {:9.3g} | "
               "collisions per particle {:9.1f} | made elastic {:5.1f}% | T (1+tau)^2 {:.4g}\n",
               tau0, tau1, wall, double(after.events() - before.events()) / wall / 1e6,
               (tau1 - tau0) / wall, 2.0 * double(after.core) / double(b.particles),
               100.0 * double(after.made_elastic - before.made_elastic) / std::max(1.0, core),
               engine.granular_temperature() * (1 + tau1) * (1 + tau1));
    std::fflush(stdout);
    tau0 = tau1;
  }
  fmt::print("  total {:.1f} s to tau {}\n", total, b.stop_tau);
}

template <int D>
void run_bench(const BenchCase& b, int repeats, double collisions_per_particle) {
  const Case c = make_case(b);
  auto t0 = std::chrono::steady_clock::now();
  Engine<D> engine = prepare_engine<D>(c, EngineTuning{b.cell_side, b.neighbour_skin});
  const double preparation =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<double> event_rates, collision_rates, physical_rates, cpu_collision_rates,
      cpu_event_rates;
  std::vector<double> tau_walls;
  EventCounts final_counts;
  if (b.stop_tau > 0.0) {
    // Wall time of the whole cooling run to stop_tau (case a). The work to a given tau varies
    // strongly between realizations once the gas clusters (dense, cold clusters collide far
    // more often), so each repeat is another realization: seeds seed, seed + 1, ...
    const double t_stop = kinetic::time_from_tau(b.stop_tau, D, b.packing_fraction, b.restitution);
    for (int k = 0; k < repeats; ++k) {
      BenchCase other = b;
      other.seed = b.seed + std::uint64_t(k);
      Engine<D> copy = k == 0 ? engine
                              : prepare_engine<D>(make_case(other),
                                                  EngineTuning{b.cell_side, b.neighbour_skin});
      const auto start = std::chrono::steady_clock::now();
      const double cpu0 = cpu_seconds();
      AdvanceLimits limits;
      limits.true_time = t_stop;
      copy.advance(limits);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      cpu_collision_rates.push_back(double(copy.counts().core) / (cpu_seconds() - cpu0));
      cpu_event_rates.push_back(double(copy.counts().events()) / (cpu_seconds() - cpu0));
      event_rates.push_back(double(copy.counts().events()) / wall);
      physical_rates.push_back(double(copy.counts().pair_events()) / wall);
      collision_rates.push_back(double(copy.counts().core) / wall);
      tau_walls.push_back(wall);
      fmt::print(stderr, "  seed {}: {:.2f} s, {} events ({} core collisions), {} layout switches, "
                 "T = {:.4g}\n", other.seed, wall, copy.counts().events(), copy.counts().core,
                 copy.counts().layout_switches, copy.granular_temperature());
      if (k == repeats - 1) final_counts = copy.counts();
    }
  } else {
    const std::int64_t per_repeat =
        std::int64_t(0.5 * collisions_per_particle * double(b.particles));
    for (int k = 0; k < repeats; ++k) {
      const EventCounts before = engine.counts();
      AdvanceLimits limits;
      limits.core_collisions = before.core + per_repeat;
      const auto start = std::chrono::steady_clock::now();
      const double cpu0 = cpu_seconds();
      engine.advance(limits);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      cpu_collision_rates.push_back(double(engine.counts().core - before.core) / (cpu_seconds() - cpu0));
      const EventCounts after = engine.counts();
      event_rates.push_back(double(after.events() - before.events()) / wall);
      physical_rates.push_back(double(after.pair_events() - before.pair_events()) / wall);
      collision_rates.push_back(double(after.core - before.core) / wall);
      fmt::print(stderr, "  repeat {}: {:.3f}M events/s, {:.3f}M collisions/s\n", k + 1,
                 event_rates.back() / 1e6, collision_rates.back() / 1e6);
    }
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const EventCounts n = b.stop_tau > 0.0 ? final_counts : engine.counts();
  fmt::print("{:<34} D={} N={:<8} nu={:<7} r={:<5} phi={:<6} cells {}^{} (side {:.3g}, skin {:.2g}) | "
             "events/s {:6.3f}M  pair events/s {:6.3f}M  collisions/s {:6.3f}M [{:.3f}-{:.3f}] (per CPU s {:6.3f}M) | "
             "crossings+list updates/collision {:.2f}  stale/collision {:.2f} | {:.0f} B/particle | prep {:.1f} s",
             b.label, D, b.particles, b.packing_fraction, b.restitution, b.phi,
             engine.cells_per_side(), D, engine.cell_side(), engine.neighbour_skin(), median(event_rates) / 1e6,
             median(physical_rates) / 1e6, median(collision_rates) / 1e6,
             *std::min_element(collision_rates.begin(), collision_rates.end()) / 1e6,
             *std::max_element(collision_rates.begin(), collision_rates.end()) / 1e6,
             median(cpu_collision_rates) / 1e6,
             double(n.cell_crossing + n.list_updates) / std::max<double>(1, n.core),
             double(n.invalidated) / std::max<double>(1, n.core),
             double(engine.bytes()) / double(b.particles), preparation);
  if (n.layout_switches > 0) fmt::print(" | {} layout switches", n.layout_switches);
  if (b.stop_tau > 0.0) {
    std::sort(tau_walls.begin(), tau_walls.end());
    fmt::print(" | wall to tau={}: median {:.2f} s, range {:.2f}-{:.2f} s over {} seeds from {}; "
               "events/s of each:",
               b.stop_tau, median(tau_walls), tau_walls.front(), tau_walls.back(), repeats, b.seed);
    for (double rate : event_rates) fmt::print(" {:.3f}M", rate / 1e6);
  }
  fmt::print("\n");
  std::fflush(stdout);
}

void run(const BenchCase& b, int repeats, double collisions) {
  if (b.decades)
    b.dimension == 2 ? run_decades<2>(b) : run_decades<3>(b);
  else if (b.dimension == 2)
    run_bench<2>(b, repeats, collisions);
  else
    run_bench<3>(b, repeats, collisions);
}

}  // namespace

int main(int argc, char** argv) {
  std::string which = argc > 1 ? argv[1] : "all";
  int repeats = 5;
  double collisions = 20.0;
  double skin = -1.0;
  double stop_tau = 0.0;
  std::optional<std::uint64_t> seed;  // default: each case's own
  std::vector<std::string> rest;
  for (int k = 2; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--repeats") && k + 1 < argc) repeats = std::atoi(argv[++k]);
    else if (!std::strcmp(argv[k], "--collisions") && k + 1 < argc) collisions = std::atof(argv[++k]);
    else if (!std::strcmp(argv[k], "--skin") && k + 1 < argc) skin = std::atof(argv[++k]);
    else if (!std::strcmp(argv[k], "--tau") && k + 1 < argc) stop_tau = std::atof(argv[++k]);
    else if (!std::strcmp(argv[k], "--seed") && k + 1 < argc) seed = std::strtoull(argv[++k], nullptr, 10);
    else if (!std::strcmp(argv[k], "--set") && k + 1 < argc) case_overrides.push_back(argv[++k]);
    else rest.push_back(argv[k]);
  }
  std::vector<BenchCase> cases;
  if (which == "custom") {
    if (rest.size() < 6) {
      fmt::print(stderr, "custom needs D N nu r phi width [cell_side]\n");
      return 2;
    }
    BenchCase b{"custom", std::atoi(rest[0].c_str()), std::atoll(rest[1].c_str()),
                std::atof(rest[2].c_str()), std::atof(rest[3].c_str()), std::atof(rest[4].c_str()),
                std::atof(rest[5].c_str())};
    if (rest.size() > 6) b.cell_side = std::atof(rest[6].c_str());
    cases.push_back(b);
  }
  if (which == "all" || which == "table") {
    cases.push_back({"table 3D HS nu=0.0052 r=0.9", 3, 4000, 0.0052, 0.9, 0.0, 1.5});
    cases.push_back({"table 3D HS nu=0.1 elastic", 3, 4000, 0.1, 1.0, 0.0, 1.5});
    cases.push_back({"table 3D HS nu=0.3 elastic", 3, 4000, 0.3, 1.0, 0.0, 1.5});
    cases.push_back({"table 3D HS nu=0.5 N=32000 elastic", 3, 32000, 0.5, 1.0, 0.0, 1.5});
  }
  if (which == "all" || which == "a")
    cases.push_back({"(a) paper 2D well, to tau=100", 2, 6400, 0.0578, 0.99, -1e-3, 1.5, 0.0, 100.0});
  if (which == "all" || which == "b")
    cases.push_back({"(b) 3D HS N=32000 nu=0.3 elastic", 3, 32000, 0.3, 1.0, 0.0, 1.5});
  if (which == "all" || which == "c")
    cases.push_back({"(c) 3D shoulder N=8000 nu=0.0052", 3, 8000, 0.0052, 0.9, 1e-3, 1.5});
  if (which == "all" || which == "d")
    for (std::int64_t n : {1000, 10000, 100000, 1000000})
      cases.push_back({fmt::format("(d) 2D HD nu=0.1 N={}", n), 2, n, 0.1, 1.0, 0.0, 1.5});
  // The paper's clustered point (2D, r = 0.6, weak well), prepared as the paper's cases are.
  if (which == "all" || which == "e") {
    BenchCase e{"(e) paper 2D r=0.6 well, to tau=1000", 2, 6400, 0.0578, 0.6, -1e-4, 1.5, 0.0, 1000.0};
    e.equilibration_collisions = 100;
    e.decades = true;
    e.seed = 1;
    cases.push_back(e);
  }
  // Dense elastic disks: liquid (0.5), near the liquid-hexatic transition (0.7) and solid (0.8).
  if (which == "all" || which == "f")
    for (double nu : {0.5, 0.7, 0.8})
      cases.push_back({fmt::format("(f) 2D HD N=6400 nu={} elastic", nu), 2, 6400, nu, 1.0, 0.0, 1.5});
  if (cases.empty()) {
    fmt::print(stderr, "unknown selection '{}'\n", which);
    return 2;
  }
  for (auto& b : cases) {
    if (skin >= 0.0) b.neighbour_skin = skin;
    if (stop_tau > 0.0) b.stop_tau = stop_tau;
    if (seed) b.seed = *seed;
    // Fewer repeats for the big systems, so the whole benchmark stays within minutes.
    const int k = b.particles >= 1000000 ? std::min(repeats, 3) : repeats;
    const double c = b.particles >= 1000000 ? std::min(collisions, 5.0) : collisions;
    try {
      run(b, b.stop_tau > 0.0 ? std::min(k, 5) : k, c);
    } catch (const InputError& error) {  // a case the preparation cannot start
      fmt::print("{:<34} not run: {}\n", b.label, error.what());
      std::fflush(stdout);
    }
  }
  return 0;
}
