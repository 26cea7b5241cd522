// Engine<D> members, cache hints: the records, cells and lists of the events a few buckets
// ahead of the queue (large N), or of the next few events (small N). Hints only, never results.
// Included by engine.cpp only, so that they inline into the event loop.
#pragma once

#include <algorithm>

#include "particles/engine.hpp"

namespace freecool::particles {

template <int D>
void Engine<D>::entering_heap(std::int32_t j) const {
  if (!prefetch_ahead_) {
    // These are the next few events: request their records (and lists) now, while the events
    // before them run (small N, where no lanes run ahead).
    __builtin_prefetch(&schedule_[j]);
    __builtin_prefetch(&particles_[j]);
    if (lists_) prefetch_list(j);
  }
}

template <int D>
void Engine<D>::prefetch_list(std::int32_t i) const {
  const std::int32_t* list = neighbours_.begin(i);
  const int reach = std::min(neighbours_.capacity(), 32);  // two cache lines at most
  for (int offset = 0; offset < reach; offset += 16) __builtin_prefetch(list + offset);
}

template <int D>
void Engine<D>::prefetch_step() {
  // Two lane visits per event: each lane comes round every four events, so a node requested
  // at one visit has arrived by the next.
  prefetch_advance();
  prefetch_advance();
}

template <int D>
void Engine<D>::prefetch_advance() {
  // The lanes walk the bucket lists of the next `prefetch_lanes` buckets side by side, one node
  // per visit and lane, round robin: a node's record is read a whole round (several events)
  // after it was requested, so no walk waits for memory. Each visit requests the records of the
  // node it reaches (and, on lists, its neighbour list), and the cells (on lists, the
  // neighbours' records) of the node reached at the visit before, whose schedule (list) has
  // arrived by now. Hints only, never results: a lane whose node has left its bucket starts
  // the bucket again, and a rebuilt queue (new bucket numbers) resets the lanes.
    constexpr std::int64_t lanes = prefetch_lanes;
  const std::size_t k = next_lane_;
  next_lane_ = next_lane_ + 1 == prefetch_lanes ? 0 : next_lane_ + 1;
  PrefetchLane& lane = lanes_[k];
  const std::int64_t base_bucket = queue_.base_bucket();
  if (lane.bucket <= base_bucket || lane.bucket > base_bucket + lanes) {
    // Its bucket has been reached (or the queue was rebuilt): the lane's next bucket in the
    // window (base, base + lanes], the one congruent to k.
    const std::int64_t first = base_bucket + 1;
    lane.bucket = first + ((std::int64_t(k) - first) % lanes + lanes) % lanes;
    lane.node = -1;
    lane.head_requested = true;
    __builtin_prefetch(&queue_.head(lane.bucket));
    return;
  }
  const std::int32_t slot = queue_.slot_of(lane.bucket);
  std::int32_t j;
  if (lane.head_requested) {
    j = queue_.head(lane.bucket);
    lane.head_requested = false;
  } else if (lane.node >= 0) {
    j = links(lane.node).slot == slot ? links(lane.node).next : queue_.head(lane.bucket);
  } else {
    j = -1;  // walked to the end
  }
  if (lane.node >= 0) {
    if (lists_)
      prefetch_neighbours(lane.node);
    else
      prefetch_cells(lane.node);
  }
  lane.node = j;
  if (j < 0) return;
  __builtin_prefetch(&particles_[j]);
  __builtin_prefetch(&schedule_[j]);
  if (lists_) prefetch_list(j);
}

template <int D>
void Engine<D>::prefetch_neighbours(std::int32_t i) const {
  // List mode, a visit after prefetch_list(i): the records of i's first neighbours (a dense
  // gas's list holds ~15).
  const std::int32_t* list = neighbours_.begin(i);
  const int n = std::min(neighbours_.size(i), 24);
  for (int k = 0; k < n; ++k) __builtin_prefetch(&particles_[list[k]]);
}

template <int D>
void Engine<D>::prefetch_cells(std::int32_t i) const {
  const Schedule& s = schedule_[i];
  const int n = grid_.cells_per_side();
  std::int16_t c[D];
  for (int d = 0; d < D; ++d) c[d] = s.cell[d];
  if (s.cross_time() < s.pair_time) {
    // A crossing: the neighbourhood of the cell it enters.
    const int axis = s.cross_axis;
    if (s.cross_time() < never)
      c[axis] = std::int16_t(step_cell(c[axis], particles_[i].velocity[axis] > 0.0 ? 1 : -1, n));
  } else if (s.partner >= 0) {
    __builtin_prefetch(&particles_[s.partner]);
    __builtin_prefetch(&schedule_[s.partner]);
  }
  std::int32_t coord[D][3];
  double shift[D][3];
  grid_.block_of(c, coord, shift);
  grid_.prefetch_block(c, coord);
}

}  // namespace freecool::particles
