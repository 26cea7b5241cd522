// How the engine lays out its data for speed (never for physics): cells or neighbour lists and
// when to switch, when to renumber particles and when to fetch records ahead of the queue.
// The numbers are measured optima of bench_particles.
#pragma once

#include <cstdint>

namespace freecool::particles {

// The automatic neighbour-list skin (0: cells only) for the packing fraction of the interaction
// range (nu range^D; nu for hard particles): lists pay off once a scan of the 3^D cells holds
// several times more candidates than the range sphere. A wide well in a dense gas (3D
// nu = 0.157, width 3: 4.2) meets hundreds of candidates per cell scan, tens in its list.
inline double automatic_skin(int dimension, double packing_fraction) {
  if (dimension == 3) return packing_fraction < 0.25 ? 0.0 : (packing_fraction < 0.4 ? 0.8 : 0.6);
  return packing_fraction < 0.55 ? 0.0 : 0.8;
}
// Automatic layout in runs that cluster: cells -> lists when the searches meet on average more
// candidates than this many times what a full search of the homogeneous gas would (the paper's
// 2D gas: ~2.2, its clusters ~20), lists -> cells when there are more list updates than this
// per pair event (particles flying through a dilute gas).
inline constexpr double cluster_candidates_per_scan = 3.5;  // x the homogeneous full-scan count
inline constexpr double gas_updates_per_pair_event = 3.0;
inline constexpr double cluster_skin = 0.4;
// Cell coordinates are 16-bit (the 3D schedule fits one cache line): at most this many cells
// per side (a larger box gets larger cells).
inline constexpr int max_cells_per_side = 32767;
// Systems this large are renumbered along the cells at every maintenance (memory locality).
inline constexpr std::int64_t reorder_threshold = 16384;
// Above this many particles the data no longer fit in the caches, and the engine fetches the
// records of the coming events ahead of time.
inline constexpr std::int64_t prefetch_threshold = 65536;
// Neighbour-list scans request their candidates' records first from this many particles on
// (below, the records stay in the cache and the requests only cost).
inline constexpr std::int64_t list_prefetch_threshold = 16384;

}  // namespace freecool::particles
