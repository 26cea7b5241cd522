// The engine of another revision behind a small C interface, so that ab_engine.cpp can run it
// side by side with this tree's engine in one process. Compiled by tools/CMakeLists.txt with
// that revision's tree first on the include path and -Dfreecool=fcold, so its engine lives in
// the namespace fcold.
#include "particles/engine.hpp"

#include <span>

extern "C" {
void* ab_old_make(int dimension, double box_side, double restitution, double phi, double width,
                  double tc, const double* positions, const double* velocities, long count) {
  fcold::particles::EngineParameters p;
  p.box_side = box_side;
  p.restitution = restitution;
  p.phi = phi;
  p.width = width;
  p.tc = tc;
  const std::span<const double> x(positions, count * dimension), v(velocities, count * dimension);
  if (dimension == 2) return new fcold::particles::Engine<2>(p, x, v);
  return new fcold::particles::Engine<3>(p, x, v);
}

// Processes `pops` queue entries; returns the events counted so far.
long ab_old_advance(int dimension, void* engine, long pops) {
  fcold::particles::AdvanceLimits limits;
  limits.max_queue_pops = pops;
  if (dimension == 2) {
    auto* e = static_cast<fcold::particles::Engine<2>*>(engine);
    e->advance(limits);
    return e->counts().events();
  }
  auto* e = static_cast<fcold::particles::Engine<3>*>(engine);
  e->advance(limits);
  return e->counts().events();
}
}
