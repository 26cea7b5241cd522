// The particle run of a case, as `freecool particles` and the comparisons module use it:
// preparation (physics.md section 2), cooling with samples on the LogClock of core/clock.hpp,
// snapshots, checkpoints/resume and the result file DIR/particles.h5 (interface.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/case.hpp"
#include "particles/engine.hpp"

namespace freecool::particles {

struct RunOptions {
  bool resume = false;           // continue from DIR/particles.checkpoint (bit-identical)
  bool progress = true;          // progress line on stderr
  bool handle_signals = true;    // SIGINT/SIGTERM: checkpoint and return with interrupted = true
  EngineTuning tuning;           // engine cell side and neighbour skin (automatic by default)
  std::int64_t check_every_samples = 0;  // run the invariant checker every k samples (0: never)
};

struct RunSummary {
  std::filesystem::path result_file;      // DIR/particles.h5 (written when completed)
  std::filesystem::path checkpoint_file;  // DIR/particles.checkpoint (always written)
  bool completed = false;    // a stop condition was reached and the result file written
  bool interrupted = false;  // SIGINT/SIGTERM: only the checkpoint was written
  std::string stop_reason;   // "stop_tau", "stop_collisions_per_particle", ...
  double time = 0.0, tau = 0.0, granular_temperature = 1.0, collisions_per_particle = 0.0;
  double wall_seconds = 0.0;          // cooling phase, summed over resumed sessions
  double preparation_seconds = 0.0;   // lattice + equilibration
  double events_per_second = 0.0, collisions_per_second = 0.0;
  double bytes_per_particle = 0.0;
  EventCounts counts;
  std::size_t samples = 0, snapshots = 0;
  InvariantReport invariants;  // accumulated over the checks made (check_every_samples > 0)
};

// Runs a case and writes out_dir/particles.h5 (+ particles.xdmf, particles.checkpoint). The
// result file is written as the run goes (samples and snapshots when taken) under the name
// particles.h5.partial, renamed when the run completes; a resume continues it from the state
// its checkpoint recorded.
// Throws InputError for a case the engine cannot run (box too small, lattice does not fit, a
// checkpoint of a different case on resume) and std::runtime_error for failures.
//
// particles.h5: /timeseries/{time, tau, granular_temperature, kinetic_energy, potential_energy,
// energy_dissipated, collisions, events, kurtosis_component, kurtosis_speed, pressure,
// collisions_per_particle}; /snapshots/NNNN/{position, velocity} (attrs time, tau);
// /performance attributes (wall_seconds, events_per_second, collisions_per_second, one count
// per event kind, made_elastic_by_tc, bytes_per_particle, ...).
RunSummary run_particles(const Case& run_case, const std::filesystem::path& out_dir,
                         const RunOptions& options = {});

}  // namespace freecool::particles
