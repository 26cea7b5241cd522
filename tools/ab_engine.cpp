// Speed of this revision's engine against another revision's, in one process: both start from
// the same prepared state and run alternating segments of `pops` queue entries, so that both
// see the same phases of a shared host. Prints the medians of each and of the pair ratios, and
// the event counts after equal pops (equal when the two revisions' trajectories are the same).
// A shared host's speed swings by tens of per cent over minutes, so separate runs of two
// binaries cannot resolve a few per cent; alternating segments in one process can. Built with
// -DFREECOOL_AB_REVISION=REV (tools/CMakeLists.txt), best in a -DFREECOOL_NATIVE=ON build:
//   ab_engine D N nu r phi width SEGMENTS POPS [WARM_UP_POPS]
// e.g. ab_engine 2 6400 0.0578 0.99 -0.001 1.5 10 1000000 35000000 (the paper's case (a) in
// its clustered phase).
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/case.hpp"
#include "particles/engine.hpp"
#include "particles/preparation.hpp"

extern "C" {
void* ab_old_make(int dimension, double box_side, double restitution, double phi, double width,
                  double tc, const double* positions, const double* velocities, long count);
long ab_old_advance(int dimension, void* engine, long pops);
}

namespace {
using namespace freecool;
using namespace freecool::particles;

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

template <int D>
void compare(const Case& c, int segments, long pops, long warm_up) {
  const double tc = c.run.tc;
  Engine<D> prepared = prepare_engine<D>(c, EngineTuning{});
  std::vector<double> x, v;
  prepared.positions_at(prepared.current_time(), x);
  prepared.velocities(v);
  EngineParameters p;
  p.box_side = prepared.box_side();
  p.restitution = c.system.restitution;
  p.phi = c.potential.phi;
  p.width = c.potential.width;
  p.tc = tc;
  Engine<D> now(p, x, v);
  void* old = ab_old_make(D, p.box_side, p.restitution, p.phi, p.width, tc, x.data(), v.data(),
                          long(x.size() / D));
  AdvanceLimits first;
  first.max_queue_pops = pops + warm_up;
  now.advance(first);
  long old_events = ab_old_advance(D, old, pops + warm_up);
  std::vector<double> rate_old, rate_now;
  double seconds_old = 0.0, seconds_now = 0.0, events_old = 0.0, events_now = 0.0;
  for (int s = 0; s < segments; ++s)
    for (int k = 0; k < 2; ++k) {
      const bool run_now = (k + s) % 2 == 0;  // the order alternates too
      const auto t0 = std::chrono::steady_clock::now();
      double events;
      if (run_now) {
        const auto before = now.counts().events();
        AdvanceLimits limits;
        limits.max_queue_pops = pops;
        now.advance(limits);
        events = double(now.counts().events() - before);
      } else {
        const long after = ab_old_advance(D, old, pops);
        events = double(after - old_events);
        old_events = after;
      }
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      (run_now ? rate_now : rate_old).push_back(events / seconds / 1e6);
      (run_now ? seconds_now : seconds_old) += seconds;
      (run_now ? events_now : events_old) += events;
    }
  std::vector<double> ratio;
  for (std::size_t k = 0; k < rate_now.size(); ++k) ratio.push_back(rate_now[k] / rate_old[k]);
  fmt::print("events after equal pops: this {} other {}\n", now.counts().events(), old_events);
  fmt::print("other {:.3f}M, this {:.3f}M events/s (medians of {}); this/other median {:.3f} "
             "[{:.3f}-{:.3f}]\n",
             median(rate_old), median(rate_now), segments, median(ratio),
             *std::min_element(ratio.begin(), ratio.end()),
             *std::max_element(ratio.begin(), ratio.end()));
  // Over all segments (a run that changes character, like the paper's clustering case, is
  // better summarised by its total time than by the median segment).
  fmt::print("all segments: other {:.3f}M, this {:.3f}M events/s; this/other {:.3f}\n",
             events_old / seconds_old / 1e6, events_now / seconds_now / 1e6,
             (events_now / seconds_now) / (events_old / seconds_old));
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 9) {
    fmt::print(stderr, "usage: ab_engine D N nu r phi width segments pops [warm-up pops]\n");
    return 2;
  }
  const int dimension = std::atoi(argv[1]);
  const std::string text = fmt::format(
      "[system]\ndimension = {}\nparticles = {}\npacking_fraction = {}\nrestitution = {}\n"
      "[potential]\nphi = {}\nwidth = {}\n[preparation]\nseed = 7\nequilibration_collisions = 5\n"
      "[run]\nstop_collisions_per_particle = 1.0\ntc = 1e-5\n",
      argv[1], argv[2], argv[3], argv[4], argv[5], argv[6]);
  const Case c = parse_case(text, "ab_engine");
  const int segments = std::atoi(argv[7]);
  const long pops = std::atol(argv[8]), warm_up = argc > 9 ? std::atol(argv[9]) : 0;
  if (dimension == 2)
    compare<2>(c, segments, pops, warm_up);
  else
    compare<3>(c, segments, pops, warm_up);
  return 0;
}
