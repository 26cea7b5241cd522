// Where the events of a clustering run go (docs/collapse.md): a case is cooled to a ladder of
// tau values (1, 2, 5, 10, ...), and each window between two rungs is summarised by the
// engine's event counts and by a pair-event hook: collisions per particle per unit tau inside
// and outside clusters (a cluster: >= 20 particles closer than 1.1 d, comparisons/clusters.hpp),
// by local packing fraction (disks within 2.5 d at the window's end), the share made elastic,
// the depth of collapse sequences (each particle's shortest interval between its core
// collisions against its mean interval) and bound pairs in wells (inside the well with a
// relative kinetic energy below |phi|).
// With --summary FILE, the state at tau = 10, 100 and 1000 is appended to FILE as one JSON line
// each (T (1+tau)^2, the kurtosis, the cluster sizes), for the convergence study of
// docs/collapse.md.
// Usage: collapse_probe CASE.toml [--set key=value ...] [--tau-stop T] [--wall-stop S]
//        [--summary FILE]
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "comparisons/clusters.hpp"
#include "core/case.hpp"
#include "core/kinetic.hpp"
#include "particles/preparation.hpp"

using namespace freecool;
using namespace freecool::particles;

namespace {

// Per-particle record of the window's core collisions, filled by the hook.
struct WindowLog {
  std::vector<std::int64_t> collisions;
  std::vector<double> last, shortest;
  std::int64_t short_intervals = 0;  // collisions less than `tc` after the particle's previous
  double tc = 0.0;
  void reset(std::size_t n) {
    collisions.assign(n, 0);
    shortest.assign(n, 1e300);
    short_intervals = 0;
    if (last.size() != n) last.assign(n, -1e300);
  }
  void note(std::int32_t i, double t) {
    ++collisions[std::size_t(i)];
    const double interval = t - last[std::size_t(i)];
    if (interval < shortest[std::size_t(i)]) shortest[std::size_t(i)] = interval;
    if (interval < tc) ++short_intervals;
    last[std::size_t(i)] = t;
  }
};

void on_pair_event(void* context, const PairEventRecord& event) {
  if (event.outcome != PairOutcome::core) return;
  auto* log = static_cast<WindowLog*>(context);
  log->note(event.i, event.true_time);
  log->note(event.j, event.true_time);
}

// visit(i, j, r) for every pair i < j closer than `radius` (minimum image, r = x_i - x_j), by
// a periodic cell grid of side >= radius.
template <int D, class Visit>
void for_each_close_pair(const std::vector<double>& x, double box, double radius, Visit&& visit) {
  const std::size_t n = x.size() / D;
  const int cells = std::max(1, int(box / radius));
  const double side = box / cells;
  auto cell_of = [&](std::size_t i, int d) { return std::min(cells - 1, int(x[i * D + d] / side)); };
  std::vector<std::vector<std::int32_t>> grid(std::size_t(std::pow(cells, D)));
  auto flat = [&](const int* c) {
    std::size_t k = 0;
    for (int d = 0; d < D; ++d) k = k * std::size_t(cells) + std::size_t(c[d]);
    return k;
  };
  for (std::size_t i = 0; i < n; ++i) {
    int c[D];
    for (int d = 0; d < D; ++d) c[d] = cell_of(i, d);
    grid[flat(c)].push_back(std::int32_t(i));
  }
  const int reach = cells >= 3 ? 1 : 0;  // fewer than 3 cells: the one cell holds everything
  for (std::size_t i = 0; i < n; ++i) {
    int offset[D];
    std::fill(offset, offset + D, -reach);
    while (true) {
      int c[D];
      for (int d = 0; d < D; ++d) c[d] = (cell_of(i, d) + offset[d] + cells) % cells;
      for (std::int32_t j : grid[flat(c)]) {
        if (std::size_t(j) <= i) continue;
        double r[D], r2 = 0.0;
        for (int d = 0; d < D; ++d) {
          r[d] = x[i * D + d] - x[std::size_t(j) * D + d];
          r[d] -= box * std::round(r[d] / box);
          r2 += r[d] * r[d];
        }
        if (r2 < radius * radius) visit(i, std::size_t(j), r, r2);
      }
      int d = 0;
      while (d < D && ++offset[d] > reach) offset[d++] = -reach;
      if (d == D) break;
    }
  }
}

// Number of other centres within `radius` of each particle.
template <int D>
std::vector<int> neighbours_within(const std::vector<double>& x, double box, double radius) {
  std::vector<int> count(x.size() / D, 0);
  for_each_close_pair<D>(x, box, radius, [&](std::size_t i, std::size_t j, const double*, double) {
    ++count[i];
    ++count[j];
  });
  return count;
}

struct PairCounts { std::int64_t inside = 0, bound = 0; };

// Pairs inside the step and, for a well, those that cannot escape (relative kinetic energy
// mu v_n^2 / 2 with mu = 1/2 below |phi|: the radial part decides escape).
template <int D>
PairCounts step_pairs(const std::vector<double>& x, const std::vector<double>& v, double box,
                      double width, double phi) {
  PairCounts result;
  for_each_close_pair<D>(x, box, width, [&](std::size_t i, std::size_t j, const double* r, double r2) {
    ++result.inside;
    double rv = 0.0;
    for (int d = 0; d < D; ++d) rv += r[d] * (v[i * D + d] - v[j * D + d]);
    const double vn = rv / std::sqrt(r2);
    if (phi < 0.0 && 0.25 * vn * vn < -phi) ++result.bound;
  });
  return result;
}

template <int D>
void write_summary(const std::string& file, const Case& c, const Engine<D>& engine, double tau,
                   const comparisons::ClusterAnalysis& clusters, double wall) {
  std::FILE* out = std::fopen(file.c_str(), "a");
  if (!out) throw std::runtime_error("cannot open " + file);
  const auto moments = engine.velocity_moments();
  fmt::print(out, "{{\"seed\": {}, \"tc\": {}, \"tc_units\": \"{}\", \"tc_speed\": {}, \"elastic_speed\": {}, "
             "\"restitution\": {}, \"phi\": {}, \"tau\": {}, \"wall\": {:.2f}, "
             "\"scaled_temperature\": {:.8g}, \"kurtosis_component\": {:.8g}, "
             "\"kurtosis_speed\": {:.8g}, \"collisions\": {}, \"made_elastic\": {}, "
             "\"events\": {}, \"sizes\": [",
             c.preparation.seed, c.run.tc, c.run.tc_units, c.run.tc_speed, c.run.elastic_speed,
             c.system.restitution, c.potential.phi, tau, wall,
             engine.granular_temperature() * (1 + tau) * (1 + tau), moments.kurtosis_component,
             moments.kurtosis_speed, engine.counts().core, engine.counts().made_elastic,
             engine.counts().events());
  for (std::size_t k = 0; k < clusters.sizes.size(); ++k)
    fmt::print(out, "{}{}", k ? ", " : "", clusters.sizes[k]);
  fmt::print(out, "]}}\n");
  std::fclose(out);
}

template <int D>
void probe(const Case& c, double tau_stop, double wall_stop, const std::string& summary) {
  Engine<D> engine = prepare_engine<D>(c);
  const std::size_t n = std::size_t(engine.particles());
  WindowLog log;
  log.tc = c.run.tc;
  engine.set_pair_event_hook(on_pair_event, &log);
  const double nu = c.system.packing_fraction, r = c.system.restitution;
  const double phi = c.potential.phi;
  fmt::print("# N={} nu={} r={} phi={} width={} tc={} ({}) tc_speed={} elastic_speed={}\n", n, nu,
             r, phi, c.potential.width, c.run.tc, c.run.tc_units, c.run.tc_speed,
             c.run.elastic_speed);
  fmt::print("# tau_end wall_s Mev/s pairev/s coll/(N tau) in_cl out_cl cl_share elastic% "
             "short<tc% bounce/(N tau) capt+esc/(N tau) cross+list/(N tau) stale/coll cand/scan "
             "lists scans/event noops/event | coll share by nu_loc [<.1 .1-.3 .3-.5 .5-.7 >.7] | min/mean interval "
             "(median, 10th pct) | inside bound pairs | T(1+tau)^2\n");
  const double ladder[] = {1, 2, 5};
  double tau0 = 0.0;
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> x, v;
  for (double decade = 1.0; tau0 < tau_stop; decade *= 10.0) {
    for (double step : ladder) {
      const double tau1 = std::min(step * decade, tau_stop);
      if (tau1 <= tau0) continue;
      log.reset(n);
      // The TC time in true units over this window (in collision times: at its start).
      log.tc = c.run.tc_units == "collision_time"
                   ? c.run.tc * kinetic::enskog_time(D, nu, engine.granular_temperature())
                   : c.run.tc;
      const EventCounts before = engine.counts();
      const auto w0 = std::chrono::steady_clock::now();
      AdvanceLimits limits;
      limits.true_time = kinetic::time_from_tau(tau1, D, nu, r);
      limits.max_queue_pops = 1 << 22;  // batches, so that the wall-time limit is checked
      while (engine.advance(limits) == AdvanceResult::budget_spent)
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
            wall_stop) {
          fmt::print("# wall-time limit {} s reached inside the window to tau {}\n", wall_stop, tau1);
          return;
        }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      const EventCounts& after = engine.counts();
      engine.positions_at(limits.true_time, x);
      engine.velocities(v);
      comparisons::ParticleConfiguration configuration;
      configuration.dimension = D;
      configuration.box_side = engine.box_side();
      configuration.positions = x;
      const auto clusters = comparisons::find_clusters(configuration);
      const auto nearby = neighbours_within<D>(x, engine.box_side(), 2.5);
      double in = 0, out = 0, in_particles = 0;
      double by_nu[5] = {0, 0, 0, 0, 0};
      std::vector<double> depth;
      for (std::size_t i = 0; i < n; ++i) {
        const bool clustered = clusters.sizes[clusters.label[i]] >= 20;
        (clustered ? in : out) += double(log.collisions[i]);
        in_particles += clustered;
        const double local = (D == 2 ? 0.25 : 1.0 / 6.0) * (nearby[i] + 1) /
                             (D == 2 ? 2.5 * 2.5 : 2.5 * 2.5 * 2.5 * 4.0 / 3.0);
        const int bin = local < 0.1 ? 0 : local < 0.3 ? 1 : local < 0.5 ? 2 : local < 0.7 ? 3 : 4;
        by_nu[bin] += double(log.collisions[i]);
        if (log.collisions[i] >= 20)
          depth.push_back(log.shortest[i] * double(log.collisions[i]) /
                          (limits.true_time - kinetic::time_from_tau(tau0, D, nu, r)));
      }
      std::sort(depth.begin(), depth.end());
      const double dtau = tau1 - tau0;
      const double core = double(after.core - before.core);
      const double total = std::max(1.0, in + out);
      const PairCounts pairs = step_pairs<D>(x, v, engine.box_side(), c.potential.width, phi);
      const double nt = double(n) * dtau;
      const double events = std::max<double>(1, double(after.events() - before.events()));
      fmt::print("{:7.0f} {:7.1f} {:5.2f} {:5.2f} {:9.2f} {:9.2f} {:8.2f} {:5.3f} {:5.1f} {:5.1f} "
                 "{:8.2f} {:7.2f} {:8.2f} {:5.2f} {:5.1f} {} {:5.2f} {:5.2f} | {:.2f} {:.2f} {:.2f} {:.2f} {:.2f} | "
                 "{:.2e} {:.2e} | {} {} | {:.3f}\n",
                 tau1, wall, double(after.events() - before.events()) / wall / 1e6,
                 double(after.pair_events() - before.pair_events()) / wall / 1e6, core / nt,
                 in_particles > 0 ? 0.5 * in / (in_particles * dtau) : 0.0,
                 in_particles < double(n) ? 0.5 * out / ((double(n) - in_particles) * dtau) : 0.0,
                 in_particles / double(n),
                 100.0 * double(after.made_elastic - before.made_elastic) / std::max(1.0, core),
                 100.0 * double(log.short_intervals) / total,
                 double(after.bounce - before.bounce) / nt,
                 double(after.capture - before.capture + after.escape - before.escape) / nt,
                 double(after.cell_crossing - before.cell_crossing + after.list_updates -
                        before.list_updates) / nt,
                 double(after.invalidated - before.invalidated) / std::max(1.0, core),
                 double(after.candidates - before.candidates) /
                     std::max<double>(1, double(after.scans - before.scans)),
                 engine.uses_neighbour_lists() ? "L" : "C",
                 double(after.scans - before.scans) / events,
                 double(after.grazing - before.grazing) / events, by_nu[0] / total, by_nu[1] / total,
                 by_nu[2] / total, by_nu[3] / total, by_nu[4] / total,
                 depth.empty() ? 0.0 : depth[depth.size() / 2],
                 depth.empty() ? 0.0 : depth[depth.size() / 10], pairs.inside, pairs.bound,
                 engine.granular_temperature() * (1 + tau1) * (1 + tau1));
      std::fflush(stdout);
      const double elapsed_now =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (!summary.empty() && (tau1 == 10.0 || tau1 == 100.0 || tau1 == 1000.0))
        write_summary<D>(summary, c, engine, tau1, clusters, elapsed_now);
      tau0 = tau1;
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (elapsed > wall_stop || tau0 >= tau_stop) return;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    fmt::print(stderr, "usage: collapse_probe CASE.toml [--set key=value ...] [--tau-stop T] "
                       "[--wall-stop S]\n");
    return 2;
  }
  std::vector<std::string> overrides;
  double tau_stop = 1000.0, wall_stop = 600.0;
  std::string summary;
  for (int k = 2; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--set") && k + 1 < argc) overrides.push_back(argv[++k]);
    else if (!std::strcmp(argv[k], "--tau-stop") && k + 1 < argc) tau_stop = std::atof(argv[++k]);
    else if (!std::strcmp(argv[k], "--wall-stop") && k + 1 < argc) wall_stop = std::atof(argv[++k]);
    else if (!std::strcmp(argv[k], "--summary") && k + 1 < argc) summary = argv[++k];
    else {
      fmt::print(stderr, "collapse_probe: unknown argument '{}'\n", argv[k]);
      return 2;
    }
  }
  try {
    const Case c = load_case(argv[1], overrides);
    if (c.system.dimension == 2)
      probe<2>(c, tau_stop, wall_stop, summary);
    else
      probe<3>(c, tau_stop, wall_stop, summary);
  } catch (const std::exception& error) {
    fmt::print(stderr, "collapse_probe: {}\n", error.what());
    return 2;
  }
  return 0;
}
