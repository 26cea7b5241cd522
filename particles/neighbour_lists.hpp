// Engine<D> members, list mode: Verlet lists on anchors (Smallenburg 2022). i's list holds every
// j with |a_i - a_j| < range + skin, a the positions at i's last list update; a particle updates
// its list when it has moved skin/2 from its anchor, so no pair comes within range unseen.
// Included by engine.cpp only, so that the updates inline into the event loop.
#pragma once

#include "particles/engine.hpp"

namespace freecool::particles {

template <int D>
void Engine<D>::place_in_box(std::int32_t i) {
  // Positions are at most skin/2 outside the box (list mode), so one period suffices.
  Particle& p = particles_[i];
  for (int d = 0; d < D; ++d) {
    double x = p.position[d];
    if (x < 0.0) {
      x += box_side_;
      --image_[i][d];
    } else if (x >= box_side_) {
      x -= box_side_;
      ++image_[i][d];
    }
    if (!(x >= 0.0 && x < box_side_)) {  // -tiny + L rounded to L: the particle is at 0
      x = 0.0;
      ++image_[i][d];
    }
    p.position[d] = x;
    schedule_[i].cell[d] = std::int16_t(std::min(int(x / grid_.cell_side()), grid_.cells_per_side() - 1));
    if (lists_) anchor_[i][d] = x;
  }
}

template <int D>
template <class Visit>
void Engine<D>::for_each_within_list_range(std::int32_t i, Visit&& visit) const {
  const auto& a = anchor_[i];
  // The first particle of each cell is requested from memory before the walks start.
  constexpr int cells = D == 2 ? 9 : 27;
  std::int32_t heads[cells];
  double shifts[cells][D];
  int n = 0;
  grid_.for_each_neighbour_cell(schedule_[i].cell, [&](std::int32_t cell, const double* shift) {
    heads[n] = grid_.head(cell);
    const std::int32_t first = heads[n] & ~(heads[n] >> 31);  // an empty cell requests particle 0
    __builtin_prefetch(&particles_[first]);
    __builtin_prefetch(&anchor_[first]);
    for (int d = 0; d < D; ++d) shifts[n][d] = shift[d];
    ++n;
  });
  for (int k = 0; k < n; ++k)
    for (std::int32_t j = heads[k]; j >= 0; j = particles_[j].next_in_cell) {
      if (j == i) continue;
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) {
        const double r = a[d] - anchor_[j][d] - shifts[k][d];
        r2 += r * r;
      }
      if (r2 < list_range2_) visit(j);
    }
}

template <int D>
void Engine<D>::add_neighbours(std::int32_t i) {
  for_each_within_list_range(i, [&](std::int32_t j) { neighbours_.add(i, j); });
}

template <int D>
void Engine<D>::build_all_lists() {
  anchor_.resize(count_);
  list_mark_.assign(count_, 0);
  for (std::int32_t i = 0; i < count_; ++i) place_in_box(i);
  neighbours_ = PairLists<std::uint16_t>(count_, 16, "neighbours");
  // Each pair once: add_neighbours(i) enters both directions, so it must see only the
  // particles before i: they enter the cells one by one.
  grid_.clear();
  for (std::int32_t i = 0; i < count_; ++i) {
    add_neighbours(i);
    insert_in_cell(i);
  }
  // The cell lists now run in descending order; rebuild them ascending (determinism does not
  // depend on it, but the scans of the checker and of renumbering are cheaper in order).
  grid_.clear();
  for (std::int32_t i = count_; i-- > 0;) insert_in_cell(i);
}

template <int D>
void Engine<D>::handle_list_update(std::int32_t i) {
  Particle& p = particles_[i];
  now_ = schedule_[i].cross_time();
  advance_particle(p);
  remove_from_cell(i);
  place_in_box(i);
  insert_in_cell(i);
  // The new list from the anchor cells. Most neighbours stay (a particle moves skin/2 between
  // updates): only those that left or joined change the other lists.
  // The old neighbours are marked; a mark still set after the walk is a neighbour that left.
  // Every mark is cleared again before returning.
  const std::int32_t* old_list = neighbours_.begin(i);
  const int old_count = neighbours_.size(i);
  for (int k = 0; k < old_count; ++k) list_mark_[old_list[k]] = 1;
  fresh_list_.clear();
  for_each_within_list_range(i, [&](std::int32_t j) {
    fresh_list_.push_back(j);
    if (list_mark_[j])
      list_mark_[j] = 0;  // stays: j's list already holds i
    else
      neighbours_.add_one(j, i);
  });
  old_list = neighbours_.begin(i);  // add_one may have grown the storage
  for (int k = 0; k < old_count; ++k)
    if (list_mark_[old_list[k]]) {
      neighbours_.remove_one(old_list[k], i);
      list_mark_[old_list[k]] = 0;
    }
  neighbours_.set_own(i, fresh_list_.data(), int(fresh_list_.size()));
  ++counts_.list_updates;
  // A full search, bounded by the next update (events beyond the old bound were not kept).
  schedule_[i].pair_time = never;
  predict_crossing(i);
  scan_list(i);
  queue_.update(*this, i);
}

}  // namespace freecool::particles
