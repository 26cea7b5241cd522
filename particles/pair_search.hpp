// Engine<D> members, pair search: each particle's next cell crossing (or list update) and the
// search of its neighbours (the 3^D cells, a slab of them after a crossing, or its neighbour
// list in vector blocks) for its earliest pair event. Included by engine.cpp only, so that the
// searches inline into the event loop.
#pragma once

#include <algorithm>
#include <cmath>

#include "particles/engine.hpp"
#include "particles/layout_policy.hpp"
#include "particles/pair_events_vector.hpp"

namespace freecool::particles {

// Squared-distance margin beyond which a pair's explicit step state must be "outside".
inline constexpr double state_lookup_margin = 1e-6;
// Above this many partners inside the step a list scan marks them (one load per candidate)
// rather than comparing each block of candidates with every partner.
inline constexpr int marked_partners = 8;

template <int D>
void Engine<D>::predict_cell_crossing(std::int32_t i) {
  const Particle& p = particles_[i];
  auto& axis_time = schedule_[i].axis_time;
  for (int d = 0; d < D; ++d) {
    const double v = p.velocity[d];
    const int forward = v > 0.0;
    const double face = (schedule_[i].cell[d] + forward) * grid_.cell_side();
    // face - x forward, x - face backward (a negation is exact); by arithmetic, as the
    // direction is unpredictable.
    double distance = (face - p.position[d]) * double(2 * forward - 1);
    distance = distance < 0.0 ? 0.0 : distance;
    const double speed = std::abs(v);
    axis_time[d] = speed > 0.0 ? p.time + distance / speed : never;
  }
  select_cell_crossing(i);
}

template <int D>
void Engine<D>::select_cell_crossing(std::int32_t i) {
  // By selects and arithmetic rather than branches: which axis wins is unpredictable.
  Schedule& s = schedule_[i];
  const auto& axis_time = s.axis_time;
  double best = axis_time[0];
  int axis = 0;
  for (int d = 1; d < D; ++d) {
    const bool earlier = axis_time[d] < best;
    best = earlier ? axis_time[d] : best;
    axis += (d - axis) & -int(earlier);
  }
  s.cross_axis = std::uint8_t(axis);
}

template <int D>
void Engine<D>::predict_crossing(std::int32_t i) {
  const Particle& p = particles_[i];
  if (!lists_) {
    predict_cell_crossing(i);
    return;
  }
  // |x + v t - a| = skin/2 (p is at now_), the root without cancellation.
  const auto& a = anchor_[i];
  double along = 0.0, v2 = 0.0, d2 = 0.0;
  for (int d = 0; d < D; ++d) {
    const double s = p.position[d] - a[d];
    along += s * p.velocity[d];
    v2 += p.velocity[d] * p.velocity[d];
    d2 += s * s;
  }
  const double room = half_skin2_ - d2;
  double dt = never;
  if (room <= 0.0) {
    dt = 0.0;
  } else if (v2 > 0.0) {
    const double root = std::sqrt(along * along + v2 * room);
    dt = along > 0.0 ? room / (along + root) : (root - along) / v2;
  }
  schedule_[i].axis_time[0] = p.time + dt;
  schedule_[i].cross_axis = 0;
}

template <int D>
inline void Engine<D>::consider_pair(std::int32_t i, const std::array<double, D>& position_i,
                                     std::int32_t j, const double* shift, Best& best) {
  const Particle& p = particles_[i];
  const Particle& q = particles_[j];
  const double bound = best.bound;
  const double dt = now_ - q.time;
  double r2 = 0.0, approach = 0.0, speed2 = 0.0;
  for (int d = 0; d < D; ++d) {
    const double r = position_i[d] - (q.position[d] + q.velocity[d] * dt) - shift[d];
    const double v = p.velocity[d] - q.velocity[d];
    r2 += r * r;
    approach += r * v;
    speed2 += v * v;
  }
  const bool inside = has_step_ && r2 < width2_ * (1.0 + state_lookup_margin) && is_inside(i, j);
  if (!may_beat(bound, r2, approach, speed2, inside)) return;
  const PairPrediction next = predict_pair(r2, approach, speed2, inside, has_step_, width2_);
  if (next.kind == PairEventKind::none) return;
  const double time = now_ + next.delay;
  if (time < bound) best = {time, j, next.kind};
}

template <int D>
inline bool Engine<D>::may_beat(double bound, double r2, double approach, double speed2,
                                bool inside) const {
  // Outside every boundary, a separating pair has no event, and an approaching one cannot reach
  // the boundary ahead (core, or the step when there is one) before gap / (2 |r.v|) (the root's
  // denominator is at most 2 |r.v|): skip pairs that cannot beat the best event found so far
  // without a square root. One branch on the combined test (its parts are unpredictable).
  const double window = bound - now_;
  const double gap = r2 - (has_step_ ? width2_ : 1.0);
  bool candidate = (approach < 0.0) & (gap <= -2.0 * approach * window);
  if (has_step_ && r2 < width2_ * (1.0 + state_lookup_margin)) {
    // Inside the step the pair meets the core (not before (r2 - 1) / (2 |r.v|), as above) or
    // the step from inside; |r(t)|^2 is convex in t, so if it is still below omega^2 at the end
    // of the window the step is not reached within it.
    const bool core_possible = (approach < 0.0) & (r2 - 1.0 <= -2.0 * approach * window);
    const bool step_possible = !(r2 + window * (2.0 * approach + window * speed2) < width2_);
    candidate = inside ? (core_possible | step_possible) : candidate;
  }
  return candidate;
}

template <int D>
void Engine<D>::scan_list(std::int32_t i) {
  ++counts_.scans;
  const Particle& p = particles_[i];
  std::array<double, D> xi;
  for (int d = 0; d < D; ++d) xi[d] = p.position[d];  // p is at now_
  const std::int32_t* list = neighbours_.begin(i);
  const int n = neighbours_.size(i);
  // The candidates' records are requested first where they no longer stay in the cache; in
  // small systems they do, and the requests would only cost.
  if (count_ >= list_prefetch_threshold)
    for (int k = 0; k < n; ++k) __builtin_prefetch(&particles_[list[k]]);
  // Each candidate's relative state, `pair_lanes` candidates at a time in vector form, with
  // the minimum image handle_pair_event will use (same expressions, same rounding). Then a
  // filter: the test of may_beat (the early rejection), with the pair state of each (a compare
  // against the particle's partners) and the bound at the start of the block, which is only
  // later than the bound each candidate meets in may_beat. The candidates it passes are
  // offered in list order, so the result is exactly that of offering every candidate; the
  // others cost no unpredictable branch.
  constexpr int lanes = pair_lanes;
  using vd = LaneDoubles;
  using vm = LaneMask;
  const double half = 0.5 * box_side_;
  const double boundary2 = has_step_ ? width2_ : 1.0;
  const double near2 = width2_ * (1.0 + state_lookup_margin);
  const std::int32_t* partners = partners_.begin(i);
  const int partner_count = partners_.size(i);
  // Many partners (wide wells in dense clusters: tens): marked once, so that a candidate's step
  // state is one load instead of a compare against every partner. Cleared before returning.
  const bool marked = has_step_ && partner_count > marked_partners;
  if (marked)
    for (int m = 0; m < partner_count; ++m) list_mark_[partners[m]] = 1;
  for (int k = 0; k < n; k += lanes) {
    // A last, partial block repeats its last candidate in the missing lanes, masked off below.
    std::int32_t j[lanes];
    const Particle* q[lanes];
    const vd zero{};
    vd dt;
    for (int l = 0; l < lanes; ++l) {
      j[l] = list[std::min(k + l, n - 1)];
      q[l] = &particles_[j[l]];
      dt[l] = q[l]->time;
    }
    // The bound at the start of the block: the filter's window, and the accept loop's bound.
    Best best{search_bound(i), -1, PairEventKind::none};
    const double window = best.bound - now_;
    dt = now_ - dt;
    vd r2 = zero, approach = zero, speed2 = zero;
    for (int d = 0; d < D; ++d) {
      vd qx, qv;
      for (int l = 0; l < lanes; ++l) {
        qx[l] = q[l]->position[d];
        qv[l] = q[l]->velocity[d];
      }
      const vd dx = xi[d] - (qx + qv * dt);
      const vd s = dx > half ? zero + box_side_ : (dx < -half ? zero - box_side_ : zero);
      const vd r = dx - s;
      const vd v = p.velocity[d] - qv;
      r2 += r * r;
      approach += r * v;
      speed2 += v * v;
    }
    vm pass = (approach < 0.0) & (r2 - boundary2 <= -2.0 * approach * window);
    vm near_inside{};
    if (has_step_) {
      if (marked) {
        for (int l = 0; l < lanes; ++l) near_inside[l] = -static_cast<long long>(list_mark_[j[l]]);
      } else {
        vm jv;
        for (int l = 0; l < lanes; ++l) jv[l] = j[l];
        for (int m = 0; m < partner_count; ++m) near_inside |= jv == partners[m];
      }
      near_inside &= r2 < near2;
      const vm core_possible = (approach < 0.0) & (r2 - 1.0 <= -2.0 * approach * window);
      const vm step_possible = ~(r2 + window * (2.0 * approach + window * speed2) < width2_);
      pass = near_inside ? (core_possible | step_possible) : pass;
    }
    unsigned bits = lane_bits(pass);
    bits &= (1u << std::min(lanes, n - k)) - 1u;
    if (bits == 0) continue;
    // The predictions of the whole block in vector form (in clusters ~92% of the candidates
    // that pass become the new best, so nearly every one is predicted).
    const LanePredictions predicted =
        predict_pair_lanes(r2, approach, speed2, near_inside, has_step_, width2_);
    // The bound and the best event so far stay in registers through the block (accepting an
    // event makes its time the bound: search_bound is min(pair_time, next update)); the
    // schedule is written once, at the end of the block.
    while (bits != 0) {
      const int l = __builtin_ctz(bits);
      bits &= bits - 1u;
      const bool inside = (near_inside[l] & 1) != 0;
      if (!may_beat(best.bound, r2[l], approach[l], speed2[l], inside)) continue;
      const PairPrediction next =
          (predicted.scalar[l] & 1)
              ? predict_pair(r2[l], approach[l], speed2[l], inside, has_step_, width2_)
              : predicted.lane(l);
      if (next.kind == PairEventKind::none) continue;
      const double time = now_ + next.delay;
      if (time < best.bound) best = {time, j[l], next.kind};
    }
    commit_best(i, best);
  }
  if (marked)
    for (int m = 0; m < partner_count; ++m) list_mark_[partners[m]] = 0;
  counts_.candidates += n;
}

template <int D>
void Engine<D>::scan_neighbours(std::int32_t i, bool full, int axis, int side) {
  if (lists_)
    scan_list(i);
  else
    scan_cells<false>(i, -1, full, axis, side);
}

template <int D>
void Engine<D>::scan_pair(std::int32_t i, std::int32_t j) {
  bool same_cell = !lists_;
  for (int d = 0; d < D; ++d) same_cell &= schedule_[i].cell[d] == schedule_[j].cell[d];
  if (same_cell) {
    // The same 3^D cells for both: gathered once, each candidate read once for the two (the
    // predictions are those of two separate scans, made in the same order).
    scan_cells<true>(i, j, true, 0, 0);
  } else {
    if (lists_) prefetch_list(j);  // while i's search runs (first loads miss when dense)
    scan_neighbours(i, true, 0, 0);
    scan_neighbours(j, true, 0, 0);
  }
}

template <int D>
template <bool pair>
void Engine<D>::scan_cells(std::int32_t i, std::int32_t other, bool full, int axis, int side) {
  counts_.scans += pair ? 2 : 1;
  const Particle& p = particles_[i];
  std::array<double, D> xi, xo{};
  for (int d = 0; d < D; ++d) xi[d] = p.position[d];  // p is at now_
  if constexpr (pair)
    for (int d = 0; d < D; ++d) xo[d] = particles_[other].position[d];  // at now_ too
  const int n = grid_.cells_per_side();
  const std::int16_t* cell = schedule_[i].cell;
  std::int32_t coord[D][3];
  double shift[D][3];
  grid_.block_of(cell, coord, shift);
  // Gather the occupied cells first, then visit the set bits only (at the occupancies of
  // dilute gases, "is this cell empty" is a coin toss the branch predictor keeps losing, and
  // most cells are); these bits are in the cache, or requested ahead by prefetch_cells.
  constexpr int most = D == 2 ? 9 : 27;
  std::uint32_t occupied = grid_.occupied_block(cell, coord, full, axis, side);
  std::int32_t heads[most];
  std::uint8_t bit_of[most];
  int found = 0;
  while (occupied != 0) {
    const int k = __builtin_ctz(occupied);
    occupied &= occupied - 1u;
    const std::uint8_t* a = cell_places[k].data();
    std::int32_t index = coord[D - 1][a[D - 1]];
    for (int d = D - 2; d >= 0; --d) index = index * n + coord[d][a[d]];
    heads[found] = grid_.head(index);
    __builtin_prefetch(&particles_[heads[found]]);  // occupied: a particle, not -1
    bit_of[found] = std::uint8_t(k);
    ++found;
  }
  std::int64_t candidates = 0;  // counted here, in a register (layout decisions)
  // The bounds and best events so far in registers (accepting an event makes its time the
  // bound: search_bound is the pair time in cell mode), written to the schedules at the end.
  Best best_i{search_bound(i), -1, PairEventKind::none}, best_other{};
  if constexpr (pair) best_other = {search_bound(other), -1, PairEventKind::none};
  for (int k = 0; k < found; ++k) {
    double s[D];
    for (int d = 0; d < D; ++d) s[d] = shift[d][cell_places[bit_of[k]][d]];
    std::int32_t j = heads[k];
    do {
      if (j != i) consider_pair(i, xi, j, s, best_i);
      candidates += j != i;
      if constexpr (pair) {
        if (j != other) consider_pair(other, xo, j, s, best_other);
        candidates += j != other;
      }
      j = particles_[j].next_in_cell;
    } while (j >= 0);
  }
  commit_best(i, best_i);
  if constexpr (pair) commit_best(other, best_other);
  counts_.candidates += candidates;
}

template <int D>
inline void Engine<D>::commit_best(std::int32_t i, const Best& best) {
  if (best.partner < 0) return;
  Schedule& ps = schedule_[i];
  ps.pair_time = best.bound;
  ps.partner = best.partner;
  ps.partner_counter = particles_[best.partner].counter;
  ps.pair_kind = best.kind;
}

}  // namespace freecool::particles
