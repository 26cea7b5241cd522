// The engine's per-particle records: what a neighbour search reads of every candidate, and the
// particle's own schedule (its one event, cell, queue links), each sized to cache lines.
#pragma once

#include <cstdint>
#include <type_traits>

#include "particles/calendar_queue.hpp"
#include "particles/pair_events.hpp"

namespace freecool::particles {

struct NoTime {};

// Per particle, in two arrays: what a neighbour scan reads of every candidate (position,
// velocity, time, counter, next in cell: 48 bytes in 2D, one 64-byte line in 3D), and the
// particle's own schedule and bookkeeping, read only when the particle itself is touched. The
// scans' working set is then half the particle data (cache, large N).
template <int D>
struct alignas(D == 3 ? 64 : 16) ParticleRecord {
  double position[D];
  double velocity[D];
  double time;                    // internal time at which `position` holds
  std::uint32_t counter;          // changes whenever this particle's velocity changes
  std::int32_t next_in_cell;
};
template <int D>
struct alignas(64) ScheduleRecord {  // exactly one cache line, 2D and 3D
  double pair_time;       // predicted pair event (internal time), `never` if none
  // Cell mode: internal time of the next face crossing along each axis (`never` at rest). A
  // crossing changes only its own axis, so its successor costs one division. List mode:
  // axis_time[0] is the next list update. The next crossing / list update is
  // axis_time[cross_axis] (not stored twice, so that the record fits one line in 3D).
  double axis_time[D];
  std::int32_t partner;
  std::uint32_t partner_counter;  // partner's collision counter at prediction
  std::int32_t previous_in_cell;
  std::int16_t cell[D];           // cell coordinates (cells per side <= max_cells_per_side)
  std::uint8_t cross_axis;        // axis of the next crossing (list mode: 0); its direction
                                  // is that of the velocity along it
  PairEventKind pair_kind;
  // The queue links, in the line every event of the particle reads anyway (and which holds
  // its event time).
  QueueLinks links;
  // 2D: the TC model's memory (internal time of the last core collision) fits the line too;
  // 3D has no room, the engine keeps it apart.
  [[no_unique_address]] std::conditional_t<D == 2, double, NoTime> last_core_time;
  double cross_time() const { return axis_time[cross_axis]; }
};
static_assert(sizeof(ScheduleRecord<2>) == 64 && sizeof(ScheduleRecord<3>) == 64);

}  // namespace freecool::particles
