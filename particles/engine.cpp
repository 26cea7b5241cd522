// The event-driven engine (see engine.hpp): cells or neighbour lists (switched automatically),
// one-event-per-particle lazy scheduling in a calendar queue, collision rules of
// pair_events.hpp, velocity/clock rescaling, the invariant checker and checkpoint
// serialisation. Physics: physics.md section 1.
#include "particles/engine.hpp"

#include "particles/layout_policy.hpp"
#include "particles/pair_events_vector.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace freecool::particles {

std::string InvariantReport::describe() const {
  return fmt::format("{} overlapping pairs, {} pairs on the wrong side of their step, {} list or "
                     "queue inconsistencies, smallest distance {:.17g}",
                     overlapping_pairs, wrong_side_pairs, inconsistent_lists, smallest_distance);
}

namespace {
// Rescale internal velocities when the internal temperature leaves [1e-2, 1e2].
constexpr double rescale_below = 1e-2, rescale_above = 1e2;
// Squared-distance margin beyond which a pair's explicit step state must be "outside".
constexpr double state_lookup_margin = 1e-6;
// Bounces closer to the tangent than this angle (radians) are reflected at this angle, so that
// the reflected normal velocity is far above round-off (see handle_pair_event).
constexpr double grazing_bounce_floor = 1e-5;
constexpr double grazing_bounce_floor2 = grazing_bounce_floor * grazing_bounce_floor;
// Relative margin on the squared list range: a particle is re-anchored when round-off may have
// carried it a hair beyond skin/2.
constexpr double list_range_margin = 1e-9;

}  // namespace

template <int D>
Engine<D>::Engine(const EngineParameters& parameters, std::span<const double> positions,
                  std::span<const double> velocities)
    : parameters_(parameters) {
  if (positions.size() != velocities.size() || positions.size() % D != 0 || positions.empty())
    throw std::invalid_argument("Engine: positions and velocities must hold N*D values");
  count_ = std::int64_t(positions.size() / D);
  if (count_ > std::numeric_limits<std::int32_t>::max())
    throw std::invalid_argument("Engine: too many particles");
  box_side_ = parameters.box_side;
  build_cells();
  reserve_on_huge_pages(particles_, std::size_t(count_));
  particles_.resize(count_);
  reserve_on_huge_pages(schedule_, std::size_t(count_));
  schedule_.resize(count_);
  last_core_.resize(D == 3 ? count_ : 0);
  for (std::int64_t i = 0; i < count_; ++i) {
    Particle& p = particles_[i];
    Schedule& s = schedule_[i];
    std::memset(&p, 0, sizeof(Particle));
    std::memset(&s, 0, sizeof(Schedule));
    for (int d = 0; d < D; ++d) {
      double x = std::fmod(positions[i * D + d], box_side_);
      if (x < 0.0) x += box_side_;
      if (x >= box_side_) x = 0.0;
      p.position[d] = x;
      p.velocity[d] = velocities[i * D + d];
      s.cell[d] = std::int16_t(std::min(int(x / grid_.cell_side()), grid_.cells_per_side() - 1));
    }
    p.time = 0.0;
    s.pair_time = never;
    last_core(std::int32_t(i)) = -never;
    for (int d = 0; d < D; ++d) s.axis_time[d] = never;
    s.partner = -1;
    p.next_in_cell = s.previous_in_cell = -1;
    insert_in_cell(std::int32_t(i));
  }
  original_id_.resize(count_);
  for (std::int32_t i = 0; i < count_; ++i) original_id_[i] = i;
  velocity_scale_ = 1.0;
  internal_phi_ = parameters_.phi;
  internal_tc_ = parameters_.tc;
  partners_ = PairLists<std::uint8_t>(count_, 4, "partners inside the step");
  // Step states from the geometry.
  if (has_step_) {
    for (std::int32_t i = 0; i < count_; ++i) {
      const Particle& p = particles_[i];
      // Neighbour cells (all 3^D), pairs j > i.
      grid_.for_each_neighbour_cell(schedule_[i].cell, [&](std::int32_t cell, const double* shift) {
        for (std::int32_t j = grid_.head(cell); j >= 0; j = particles_[j].next_in_cell) {
          if (j <= i) continue;
          double r2 = 0.0;
          for (int d = 0; d < D; ++d) {
            const double r = p.position[d] - particles_[j].position[d] - shift[d];
            r2 += r * r;
          }
          if (r2 < width2_) set_inside(i, j, true);
        }
      });
    }
  }
  internal_sum_v2_ = 0.0;
  for (const Particle& p : particles_)
    for (int d = 0; d < D; ++d) internal_sum_v2_ += p.velocity[d] * p.velocity[d];
  maintenance_interval_ = std::max<std::int64_t>(8 * count_, 1 << 16);
  prefetch_ahead_ = count_ > prefetch_threshold;
  rebuild_all_events();
}

template <int D>
void Engine<D>::build_cells() {
  const auto& P = parameters_;
  if (!(box_side_ > 0.0)) throw std::invalid_argument("Engine: box side must be positive");
  set_interaction();
  if (has_step_ && !(P.width > 1.0)) throw std::invalid_argument("Engine: step width must be > 1");
  set_layout(P.neighbour_skin < 0.0 ? automatic_skin(D, packing_fraction()) : P.neighbour_skin);
}

template <int D>
void Engine<D>::set_interaction() {
  has_step_ = parameters_.phi != 0.0;
  width2_ = parameters_.width * parameters_.width;
  const double range = has_step_ ? parameters_.width : 1.0;
  range2_ = range * range;
}

template <int D>
double Engine<D>::packing_fraction() const {
  return double(count_) / std::pow(box_side_, D) * (D == 2 ? M_PI / 4.0 : M_PI / 6.0);
}

template <int D>
void Engine<D>::set_list_geometry() {
  const double range = has_step_ ? parameters_.width : 1.0;
  half_skin2_ = 0.25 * skin_ * skin_;
  list_range2_ = (range + skin_) * (range + skin_) * (1.0 + list_range_margin);
}

template <int D>
void Engine<D>::set_layout(double skin) {
  const auto& P = parameters_;
  const double range = has_step_ ? P.width : 1.0;
  const double density = double(count_) / std::pow(box_side_, D);
  // Lists need at least 3 anchor cells of side range + skin per box side.
  lists_ = skin > 0.0 && std::floor(box_side_ / (range + skin)) >= 3.0;
  skin_ = lists_ ? skin : 0.0;
  set_list_geometry();
  double side = range;
  if (lists_) {
    side = std::max(range + skin_, P.cell_side);
  } else if (P.cell_side > 0.0) {
    side = std::max(P.cell_side, range);
  } else {
    // Cells of the interaction range in dense systems; in dilute ones larger cells, so that
    // cell crossings do not swamp the collisions (issue 3). Per distance travelled, crossings
    // cost ~ 1/side and the searches after pair events ~ (pair events per distance, which grow
    // as range^(D-1)) x side^D, so the best side goes as range^(-(D-1)/(D+1)): the occupancy
    // as range^(-D(D-1)/(D+1)). The prefactor, 0.25 particles per cell for hard particles, is
    // a measured optimum of bench_particles (3D nu = 0.0052 ... 0.5); the range dependence
    // matched the measured optimum of the 3D shoulder case (c) (0.14 per cell at range 1.5).
    const double occupancy = 0.25 * std::pow(range, -double(D * (D - 1)) / double(D + 1));
    const double side_for_occupancy = std::pow(occupancy / density, 1.0 / D);
    side = std::max(range, std::min(side_for_occupancy, box_side_ / 3.0));
  }
  int cells_per_side = int(std::min(std::floor(box_side_ / side), double(max_cells_per_side)));
  if (cells_per_side < 3)
    throw std::invalid_argument(fmt::format(
        "Engine: the box side {:.6g} must be at least 3 interaction ranges ({:.6g})", box_side_,
        range));
  // Keep the cell grid within a few cells per particle (memory).
  while (std::pow(double(cells_per_side), D) > 8.0 * double(count_) + 64.0 && cells_per_side > 3)
    --cells_per_side;
  grid_.resize(box_side_, cells_per_side);
}

template <int D>
void Engine<D>::insert_in_cell(std::int32_t i) {
  Particle& p = particles_[i];
  Schedule& s = schedule_[i];
  const std::int32_t c = grid_.index(s.cell);
  s.previous_in_cell = -1;
  p.next_in_cell = grid_.head(c);
  if (p.next_in_cell >= 0)
    schedule_[p.next_in_cell].previous_in_cell = i;
  else
    grid_.set_occupied(s.cell, true);
  grid_.head(c) = i;
}

template <int D>
void Engine<D>::remove_from_cell(std::int32_t i) {
  const Particle& p = particles_[i];
  const Schedule& s = schedule_[i];
  if (s.previous_in_cell >= 0) {
    particles_[s.previous_in_cell].next_in_cell = p.next_in_cell;
  } else {
    grid_.head(grid_.index(s.cell)) = p.next_in_cell;
    if (p.next_in_cell < 0) grid_.set_occupied(s.cell, false);
  }
  if (p.next_in_cell >= 0) schedule_[p.next_in_cell].previous_in_cell = s.previous_in_cell;
}

// ---- explicit step state ------------------------------------------------------------------

template <int D>
void Engine<D>::set_inside(std::int32_t i, std::int32_t j, bool inside) {
  if (inside) {
    partners_.add(i, j);
    ++inside_pairs_;
  } else {
    partners_.remove(i, j);
    --inside_pairs_;
  }
}

// ---- neighbour lists (list mode) -----------------------------------------------------------

template <int D>
void Engine<D>::place_in_box(std::int32_t i) {
  // Positions are at most skin/2 outside the box (list mode), so one period suffices.
  Particle& p = particles_[i];
  for (int d = 0; d < D; ++d) {
    double x = p.position[d];
    if (x < 0.0) x += box_side_;
    else if (x >= box_side_) x -= box_side_;
    if (!(x >= 0.0 && x < box_side_)) x = 0.0;  // -tiny + L rounded to L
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

// ---- prediction ------------------------------------------------------------------------------

template <int D>
void Engine<D>::advance_particle(Particle& p) const {
  const double dt = now_ - p.time;
  for (int d = 0; d < D; ++d) p.position[d] = p.position[d] + p.velocity[d] * dt;
  p.time = now_;
}

template <int D>
std::array<double, D> Engine<D>::position_now(const Particle& p) const {
  std::array<double, D> x;
  const double dt = now_ - p.time;
  for (int d = 0; d < D; ++d) x[d] = p.position[d] + p.velocity[d] * dt;
  return x;
}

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
  // The candidates' records are requested first where they no longer stay in the cache (3D
  // nu = 0.5, N = 32000: without it -6%); in small systems they do, and the requests only cost
  // (the paper's case (a), N = 6400, in its clusters: +4% without them).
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
      vm jv;
      for (int l = 0; l < lanes; ++l) jv[l] = j[l];
      for (int m = 0; m < partner_count; ++m) near_inside |= jv == partners[m];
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

template <int D>
void Engine<D>::rebuild_all_events() {
  for (std::int32_t i = 0; i < count_; ++i) advance_particle(particles_[i]);
  if (lists_) build_all_lists();
  for (std::int32_t i = 0; i < count_; ++i) {
    Schedule& s = schedule_[i];
    s.pair_time = never;
    s.partner = -1;
    s.pair_kind = PairEventKind::none;
    predict_crossing(i);  // first: in list mode it bounds the search
    scan_neighbours(i, true, 0, 0);
  }
  queue_.build(*this, std::int32_t(count_), now_, prefetch_ahead_);
}

// ---- event processing -----------------------------------------------------------------------

template <int D>
void Engine<D>::handle_pair_event(std::int32_t i) {
  Particle& p = particles_[i];
  Schedule& ps = schedule_[i];
  const std::int32_t j = ps.partner;
  Particle& q = particles_[j];
  Schedule& qs = schedule_[j];
  now_ = ps.pair_time;
  if (q.counter != ps.partner_counter) {
    // The partner changed course after this prediction: predict again (lazy invalidation).
    ++counts_.invalidated;
    advance_particle(p);
    ps.pair_time = never;
    scan_neighbours(i, true, 0, 0);
    queue_.update(*this, i);
    return;
  }
  advance_particle(p);
  advance_particle(q);
  // Relative position exactly as scan_neighbours computed it (same expression, same image),
  // so the sign of r.v here is the sign the prediction saw.
  double r[D], v[D];
  double r2 = 0.0, approach = 0.0;
  for (int d = 0; d < D; ++d) {
    const double dx = p.position[d] - q.position[d];
    const double shift = dx > 0.5 * box_side_ ? box_side_ : (dx < -0.5 * box_side_ ? -box_side_ : 0.0);
    r[d] = p.position[d] - q.position[d] - shift;
    v[d] = p.velocity[d] - q.velocity[d];
    r2 += r[d] * r[d];
    approach += r[d] * v[d];
  }
  const double distance = std::sqrt(r2);
  const double normal_velocity = approach / distance;
  PairResolution result;
  bool elastic_by_tc = false;
  switch (ps.pair_kind) {
    case PairEventKind::core: {
      double restitution = parameters_.restitution;
      if (internal_tc_ > 0.0 && restitution < 1.0 &&
          (now_ - last_core(i) < internal_tc_ || now_ - last_core(j) < internal_tc_)) {
        restitution = 1.0;
        elastic_by_tc = true;
      }
      result = resolve_core(normal_velocity, restitution);
      break;
    }
    case PairEventKind::step_inward:
      result = resolve_step(normal_velocity, true, internal_phi_);
      break;
    case PairEventKind::step_outward:
      result = resolve_step(normal_velocity, false, internal_phi_);
      break;
    default:
      break;
  }
  double speed2 = 0.0;
  for (int d = 0; d < D; ++d) speed2 += v[d] * v[d];
  // A step event at a grazing angle (|v_n| < grazing_bounce_floor |v|): reversing a normal
  // velocity of order 1e-17 |v| lies below the round-off of the velocities, and a pair that
  // round-off has put a hair past its rim while skimming along it never gets back: either way
  // the same event recurs at the same instant forever (a zero-time storm of bounces or no-ops,
  // seen in cold clusters where bound pairs skim the rim of their well). Such an event is a
  // bounce reflected as if the angle to the tangent were grazing_bounce_floor, towards the
  // side the pair's explicit state says it is on.
  const bool grazing_reflection =
      (ps.pair_kind == PairEventKind::step_inward || ps.pair_kind == PairEventKind::step_outward) &&
      (result.outcome == PairOutcome::bounce || result.outcome == PairOutcome::none) &&
      normal_velocity * normal_velocity < grazing_bounce_floor2 * speed2;
  if (grazing_reflection) {
    result = PairResolution{};
    result.outcome = PairOutcome::bounce;
  }
  if (result.outcome == PairOutcome::none) {
    // Round-off turned a grazing prediction into a no-op; nothing changed, predict again.
    ++counts_.grazing;
    ps.pair_time = never;
    scan_neighbours(i, true, 0, 0);
    queue_.update(*this, i);
    return;
  }
  // Kinetic part of the pressure up to now, with the velocities before the event.
  window_kinetic_ += velocity_scale_ * internal_sum_v2_ * (now_ - window_last_time_);
  window_last_time_ = now_;
  double before = 0.0, after = 0.0;
  if (grazing_reflection) {
    // The relative velocity is rotated in the (n, t) plane, keeping |v| (kinetic energy and
    // momentum are conserved), so that v_n' points back to the side of the explicit state.
    const double new_normal = (ps.pair_kind == PairEventKind::step_outward ? -1.0 : 1.0) *
                              std::sqrt(grazing_bounce_floor2 * speed2);
    double tangent[D], tangent2 = 0.0;
    for (int d = 0; d < D; ++d) {
      tangent[d] = v[d] - normal_velocity * r[d] / distance;
      tangent2 += tangent[d] * tangent[d];
    }
    const double tangent_scale =
        tangent2 > 0.0 ? std::sqrt((speed2 - new_normal * new_normal) / tangent2) : 0.0;
    for (int d = 0; d < D; ++d) {
      const double change =
          0.5 * (new_normal * r[d] / distance + tangent_scale * tangent[d] - v[d]);
      before += p.velocity[d] * p.velocity[d] + q.velocity[d] * q.velocity[d];
      p.velocity[d] += change;
      q.velocity[d] -= change;
      after += p.velocity[d] * p.velocity[d] + q.velocity[d] * q.velocity[d];
    }
    result.normal_velocity_change = new_normal - normal_velocity;
    ++counts_.grazing_bounces;
  } else {
    const double factor = 0.5 * result.normal_velocity_change / distance;
    for (int d = 0; d < D; ++d) {
      before += p.velocity[d] * p.velocity[d] + q.velocity[d] * q.velocity[d];
      p.velocity[d] += factor * r[d];
      q.velocity[d] -= factor * r[d];
      after += p.velocity[d] * p.velocity[d] + q.velocity[d] * q.velocity[d];
    }
  }
  internal_sum_v2_ += after - before;
  // r_ij . dp_i with dp_i = (dv_n / 2) n (physics.md section 7).
  window_virial_ += velocity_scale_ * 0.5 * result.normal_velocity_change * distance;
  switch (result.outcome) {
    case PairOutcome::core:
      ++counts_.core;
      if (elastic_by_tc) ++counts_.made_elastic;
      last_core(i) = last_core(j) = now_;
      dissipated_ -= result.kinetic_energy_change * velocity_scale_ * velocity_scale_;
      break;
    case PairOutcome::capture: ++counts_.capture; break;
    case PairOutcome::escape: ++counts_.escape; break;
    case PairOutcome::bounce: ++counts_.bounce; break;
    default: break;
  }
  if (result.toggles_state) set_inside(i, j, ps.pair_kind == PairEventKind::step_inward);
  ++p.counter;
  ++q.counter;
  ps.pair_time = never;
  qs.pair_time = never;
  predict_crossing(i);  // first: in list mode it bounds the search
  predict_crossing(j);
  scan_pair(i, j);
  queue_.update(*this, i);
  queue_.update(*this, j);
}

template <int D>
void Engine<D>::handle_cell_crossing(std::int32_t i) {
  Particle& p = particles_[i];
  Schedule& s = schedule_[i];
  const int axis = s.cross_axis;
  now_ = s.axis_time[axis];
  advance_particle(p);
  remove_from_cell(i);
  // Put the particle exactly on the face it crosses, so cell and position always agree: the
  // new cell's lower face going up (0 after wrapping), its upper face going down (the box side
  // after wrapping). By arithmetic: the direction is unpredictable.
  const int up = p.velocity[axis] > 0.0;
  const int side = 2 * up - 1;
  const int n = grid_.cells_per_side();
  const int cell = step_cell(s.cell[axis], side, n);
  s.cell[axis] = std::int16_t(cell);
  p.position[axis] = (cell + 1 - up) * grid_.cell_side();
  insert_in_cell(i);
  ++counts_.cell_crossing;
  // Only the slab of cells that has just come into range can hold new partners.
  scan_neighbours(i, false, axis, side);
  // On the face now, so the next face along this axis is one cell side away; the other axes'
  // crossings are unchanged.
  s.axis_time[axis] = now_ + grid_.cell_side() / std::abs(p.velocity[axis]);
  select_cell_crossing(i);
  queue_.update(*this, i);
}

template <int D>
void Engine<D>::process_next() {
  if (prefetch_ahead_) {
    prefetch_step();
  } else if (lists_) {
    // Small systems on lists: the next events' particles are among the root's children, and
    // the first loads of their searches are their neighbour lists (they miss the L2 cache in
    // dense systems): requested one event ahead (3D nu = 0.5, N = 32000: about +4%, median of
    // 14 paired runs).
    const auto& heap = queue_.heap();
    const std::size_t last = std::min<std::size_t>(heap.size(), 1 + queue_.heap_arity);
    for (std::size_t k = 1; k < last; ++k) prefetch_list(heap[k].particle);
  }
  const std::int32_t i = queue_.top();
  const Schedule& s = schedule_[i];
  if (s.pair_time <= s.cross_time())
    handle_pair_event(i);
  else if (lists_)
    handle_list_update(i);
  else
    handle_cell_crossing(i);
  if (++pops_since_maintenance_ >= maintenance_interval_) maintenance();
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
  // at one visit has arrived by the next (4 visits per event measured no faster).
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

template <int D>
void Engine<D>::reorder_by_cell() {
  std::vector<std::int32_t> order;
  order.reserve(count_);
  for (std::int32_t c : grid_.morton_order())
    for (std::int32_t j = grid_.head(c); j >= 0; j = particles_[j].next_in_cell) order.push_back(j);
  std::vector<std::int32_t> rank(count_);
  for (std::int32_t k = 0; k < count_; ++k) rank[order[k]] = k;
  // Fresh arrays, on huge pages like the first ones (random access at large N).
  std::vector<Particle> renumbered;
  std::vector<Schedule> schedules;
  reserve_on_huge_pages(renumbered, std::size_t(count_));
  reserve_on_huge_pages(schedules, std::size_t(count_));
  renumbered.resize(count_);
  schedules.resize(count_);
  std::vector<std::int32_t> ids(count_);
  std::vector<double> last_core(last_core_.size());  // 3D (2D: in the schedules)
  std::vector<std::array<double, D>> anchors(anchor_.size());
  for (std::int32_t k = 0; k < count_; ++k) {
    const std::int32_t old = order[k];
    if (lists_) anchors[k] = anchor_[old];
    renumbered[k] = particles_[old];
    schedules[k] = schedule_[old];
    if constexpr (D == 3) last_core[k] = last_core_[old];
    if (schedules[k].partner >= 0) schedules[k].partner = rank[schedules[k].partner];
    ids[k] = original_id_[old];
  }
  particles_.swap(renumbered);
  schedule_.swap(schedules);
  original_id_.swap(ids);
  last_core_.swap(last_core);
  partners_.renumber(order, rank);
  if (lists_) neighbours_.renumber(order, rank);
  anchor_.swap(anchors);
  grid_.clear();
  for (std::int32_t k = count_; k-- > 0;) insert_in_cell(k);  // lists in ascending order
}

template <int D>
void Engine<D>::maintenance() {
  pops_since_maintenance_ = 0;
  // Rebase the internal clock to 0 so that time differences keep full precision.
  const double shift = now_;
  time_offset_ += shift / velocity_scale_;
  for (Particle& p : particles_) p.time -= shift;
  for (Schedule& s : schedule_) {
    s.pair_time -= shift;
    for (int d = 0; d < D; ++d) s.axis_time[d] -= shift;
  }
  for (std::int32_t i = 0; i < count_; ++i) last_core(i) -= shift;
  window_last_time_ -= shift;
  now_ = 0.0;
  if (count_ >= reorder_threshold) reorder_by_cell();
  internal_sum_v2_ = 0.0;
  for (const Particle& p : particles_)
    for (int d = 0; d < D; ++d) internal_sum_v2_ += p.velocity[d] * p.velocity[d];
  const double internal_temperature = internal_sum_v2_ / (D * double(count_));
  bool rebuild = false;
  if (internal_temperature > 0.0 &&
      (internal_temperature < rescale_below || internal_temperature > rescale_above)) {
    // v_int -> lambda v_int with T_int -> 1; internal durations shrink by 1/lambda.
    window_kinetic_ += velocity_scale_ * internal_sum_v2_ * (now_ - window_last_time_);
    window_last_time_ = 0.0;
    const double lambda = 1.0 / std::sqrt(internal_temperature);
    for (Particle& p : particles_) {
      advance_particle(p);
      for (int d = 0; d < D; ++d) p.velocity[d] *= lambda;
      ++p.counter;
    }
    for (std::int32_t i = 0; i < count_; ++i) last_core(i) /= lambda;
    velocity_scale_ /= lambda;
    internal_phi_ = parameters_.phi / (velocity_scale_ * velocity_scale_);
    internal_tc_ = parameters_.tc * velocity_scale_;
    internal_sum_v2_ = 0.0;
    for (const Particle& p : particles_)
      for (int d = 0; d < D; ++d) internal_sum_v2_ += p.velocity[d] * p.velocity[d];
    ++counts_.rescales;
    rebuild = true;
  }
  bool lists = lists_;
  if (layout_wanted(lists) && lists != lists_) {
    for (Particle& p : particles_) advance_particle(p);
    set_layout(lists ? cluster_skin : 0.0);
    if (!lists_) {
      neighbours_ = {};
      anchor_ = {};
      list_mark_ = {};
      fresh_list_ = {};
      relayout_cells();
    }
    // Every velocity is kept, but the pair events are all predicted again.
    ++counts_.layout_switches;
    rebuild = true;
  }
  counts_at_maintenance_ = counts_;
  if (rebuild)
    rebuild_all_events();
  else
    queue_.build(*this, std::int32_t(count_), now_, prefetch_ahead_);  // new bucket indices
}

template <int D>
bool Engine<D>::layout_wanted(bool& lists) const {
  if (parameters_.neighbour_skin >= 0.0) return false;             // fixed by the user
  if (automatic_skin(D, packing_fraction()) > 0.0) return false;   // dense: lists throughout
  const double range = has_step_ ? parameters_.width : 1.0;
  if (std::floor(box_side_ / (range + cluster_skin)) < 3.0) return false;  // too small for lists
  const EventCounts& now = counts_;
  const EventCounts& then = counts_at_maintenance_;
  if (!lists_) {
    const double scans = double(now.scans - then.scans);
    // A full search of a homogeneous gas meets n (3 cell side)^D candidates (slab searches
    // fewer); only clusters, denser than the mean, push the average well above it.
    const double homogeneous =
        double(count_) / std::pow(box_side_, D) * std::pow(3.0 * grid_.cell_side(), D);
    lists = scans > 0.0 && double(now.candidates - then.candidates) >
                               cluster_candidates_per_scan * homogeneous * scans;
  } else {
    const double pair_events = double(now.pair_events() - then.pair_events());
    lists = !(double(now.list_updates - then.list_updates) >
              gas_updates_per_pair_event * std::max(pair_events, 1.0));
  }
  return true;
}

template <int D>
void Engine<D>::relayout_cells() {
  grid_.clear();
  for (std::int32_t i = count_; i-- > 0;) {
    place_in_box(i);
    insert_in_cell(i);
  }
}

template <int D>
AdvanceResult Engine<D>::advance(const AdvanceLimits& limits) {
  const double temperature_factor = 1.0 / (D * double(count_));
  for (std::int64_t pops = 0; pops < limits.max_queue_pops; ++pops) {
    const double limit = (limits.true_time - time_offset_) * velocity_scale_;
    const double next = queue_.top_time();
    if (next > limit || next == never) return AdvanceResult::time_reached;
    process_next();
    if (counts_.core >= limits.core_collisions) return AdvanceResult::collisions_reached;
    if (limits.min_temperature > 0.0 &&
        velocity_scale_ * velocity_scale_ * internal_sum_v2_ * temperature_factor <
            limits.min_temperature)
      return AdvanceResult::temperature_reached;
  }
  return AdvanceResult::budget_spent;
}

template <int D>
void Engine<D>::restart_clock(double temperature) {
  // Everything to a common time, then a clean start at t = 0 with T_g = temperature.
  for (Particle& p : particles_) advance_particle(p);
  double sum_v2 = 0.0;
  for (const Particle& p : particles_)
    for (int d = 0; d < D; ++d) sum_v2 += p.velocity[d] * p.velocity[d];
  const double current = velocity_scale_ * velocity_scale_ * sum_v2 / (D * double(count_));
  const double factor = current > 0.0 ? std::sqrt(temperature / current) * velocity_scale_ : 1.0;
  for (Particle& p : particles_) {
    for (int d = 0; d < D; ++d) p.velocity[d] *= factor;
    p.time = 0.0;
    ++p.counter;
  }
  for (std::int32_t i = 0; i < count_; ++i) last_core(i) = -never;
  now_ = 0.0;
  velocity_scale_ = 1.0;
  time_offset_ = 0.0;
  internal_phi_ = parameters_.phi;
  internal_tc_ = parameters_.tc;
  internal_sum_v2_ = 0.0;
  for (const Particle& p : particles_)
    for (int d = 0; d < D; ++d) internal_sum_v2_ += p.velocity[d] * p.velocity[d];
  window_start_ = window_kinetic_ = window_virial_ = window_last_time_ = 0.0;
  dissipated_ = 0.0;
  counts_ = EventCounts{};
  counts_at_maintenance_ = EventCounts{};
  pops_since_maintenance_ = 0;
  rebuild_all_events();
}

// ---- observables -----------------------------------------------------------------------------

template <int D>
double Engine<D>::current_time() const {
  return time_offset_ + now_ / velocity_scale_;
}

template <int D>
double Engine<D>::next_event_time() const {
  return time_offset_ + queue_.top_time() / velocity_scale_;
}

template <int D>
double Engine<D>::kinetic_energy() const {
  double sum = 0.0;
  for (const Particle& p : particles_)
    for (int d = 0; d < D; ++d) sum += p.velocity[d] * p.velocity[d];
  return 0.5 * velocity_scale_ * velocity_scale_ * sum;
}

template <int D>
std::array<double, D> Engine<D>::total_momentum() const {
  std::array<double, D> sum{};
  for (const Particle& p : particles_)
    for (int d = 0; d < D; ++d) sum[d] += p.velocity[d];
  for (int d = 0; d < D; ++d) sum[d] *= velocity_scale_;
  return sum;
}

template <int D>
void Engine<D>::positions_at(double true_time, std::vector<double>& out) const {
  out.resize(std::size_t(count_) * D);
  const double t = (true_time - time_offset_) * velocity_scale_;
  for (std::int64_t i = 0; i < count_; ++i) {
    const Particle& p = particles_[i];
    for (int d = 0; d < D; ++d) {
      double x = p.position[d] + p.velocity[d] * (t - p.time);
      x -= box_side_ * std::floor(x / box_side_);
      if (x >= box_side_) x = 0.0;
      out[std::size_t(original_id_[i]) * D + d] = x;
    }
  }
}

template <int D>
void Engine<D>::velocities(std::vector<double>& out) const {
  out.resize(std::size_t(count_) * D);
  for (std::int64_t i = 0; i < count_; ++i)
    for (int d = 0; d < D; ++d)
      out[std::size_t(original_id_[i]) * D + d] = velocity_scale_ * particles_[i].velocity[d];
}

template <int D>
typename Engine<D>::VelocityMoments Engine<D>::velocity_moments() const {
  // Kurtosis of a component: <v_c^4>/<v_c^2>^2 pooled over all D components; of the speed:
  // central moments mu4/mu2^2 of |v| (physics.md section 4).
  double s2 = 0.0, s4 = 0.0, speed_sum = 0.0;
  for (const Particle& p : particles_) {
    double v2 = 0.0;
    for (int d = 0; d < D; ++d) {
      const double c2 = p.velocity[d] * p.velocity[d];
      s2 += c2;
      s4 += c2 * c2;
      v2 += c2;
    }
    speed_sum += std::sqrt(v2);
  }
  const double samples = double(count_) * D;
  VelocityMoments m{};
  m.kurtosis_component = s2 > 0.0 ? samples * s4 / (s2 * s2) : 0.0;
  const double mean_speed = speed_sum / double(count_);
  double m2 = 0.0, m4 = 0.0;
  for (const Particle& p : particles_) {
    double v2 = 0.0;
    for (int d = 0; d < D; ++d) v2 += p.velocity[d] * p.velocity[d];
    const double deviation2 = (std::sqrt(v2) - mean_speed) * (std::sqrt(v2) - mean_speed);
    m2 += deviation2;
    m4 += deviation2 * deviation2;
  }
  m2 /= double(count_);
  m4 /= double(count_);
  m.kurtosis_speed = m2 > 0.0 ? m4 / (m2 * m2) : 0.0;
  return m;
}

template <int D>
double Engine<D>::pressure_at(double true_time) const {
  const double volume = std::pow(box_side_, D);
  const double t_internal = (true_time - time_offset_) * velocity_scale_;
  const double kinetic =
      window_kinetic_ + velocity_scale_ * internal_sum_v2_ * (t_internal - window_last_time_);
  const double window = true_time - window_start_;
  if (window > 0.0) return (kinetic + window_virial_) / (D * volume * window);
  // An empty window (the first sample): the kinetic part N T / V alone.
  return velocity_scale_ * velocity_scale_ * internal_sum_v2_ / (D * volume);
}

template <int D>
double Engine<D>::take_pressure(double true_time) {
  const double pressure = pressure_at(true_time);
  window_start_ = true_time;
  window_kinetic_ = 0.0;
  window_virial_ = 0.0;
  window_last_time_ = (true_time - time_offset_) * velocity_scale_;
  return pressure;
}

// ---- checker ---------------------------------------------------------------------------------

template <int D>
InvariantReport Engine<D>::check_invariants(double tolerance) const {
  InvariantReport report;
  std::int64_t inside_seen = 0;
  for (std::int32_t i = 0; i < count_; ++i) {
    const Particle& p = particles_[i];
    const auto xi = position_now(p);
    // Cell membership: the particle (list mode: its anchor) lies in its cell (to round-off).
    for (int d = 0; d < D; ++d) {
      const double x = lists_ ? anchor_[i][d] : xi[d];
      if (x < schedule_[i].cell[d] * grid_.cell_side() - tolerance * grid_.cell_side() ||
          x > (schedule_[i].cell[d] + 1) * grid_.cell_side() + tolerance * grid_.cell_side())
        ++report.inconsistent_lists;
    }
    // The next crossing (cell mode) is the earliest face along any axis, in the direction of
    // motion; list mode keeps its next update in axis_time[0].
    const Schedule& s = schedule_[i];
    if (lists_ ? s.cross_axis != 0 : s.cross_axis >= D) ++report.inconsistent_lists;
    if (!lists_ && s.cross_axis < D) {
      for (int d = 0; d < D; ++d)
        if (s.axis_time[d] < s.cross_time()) ++report.inconsistent_lists;
    }
    const auto listed = [&](std::int32_t a, std::int32_t b) { return neighbours_.contains(a, b); };
    if (lists_) {
      const std::int32_t* list = neighbours_.begin(i);
      // The particle has not left the sphere of radius skin/2 around its anchor, and its list
      // is symmetric.
      double d2 = 0.0;
      for (int d = 0; d < D; ++d) d2 += (xi[d] - anchor_[i][d]) * (xi[d] - anchor_[i][d]);
      if (d2 > half_skin2_ * (1.0 + tolerance)) ++report.inconsistent_lists;
      for (int k = 0; k < neighbours_.size(i); ++k)
        if (list[k] < 0 || list[k] >= count_ || list[k] == i || !listed(list[k], i))
          ++report.inconsistent_lists;
    }
    grid_.for_each_neighbour_cell(schedule_[i].cell, [&](std::int32_t cell, const double* shift) {
      for (std::int32_t j = grid_.head(cell); j >= 0; j = particles_[j].next_in_cell) {
        if (j <= i) continue;
        const auto xj = position_now(particles_[j]);
        double r2 = 0.0;
        for (int d = 0; d < D; ++d) {
          const double r = xi[d] - xj[d] - shift[d];
          r2 += r * r;
        }
        const double distance = std::sqrt(r2);
        report.smallest_distance = std::min(report.smallest_distance, distance);
        // Every pair within the interaction range is in both lists.
        if (lists_ && r2 < range2_ * (1.0 + tolerance) && !(listed(i, j) && listed(j, i)))
          ++report.inconsistent_lists;
        if (distance < 1.0 - tolerance) ++report.overlapping_pairs;
        if (has_step_) {
          const bool inside = is_inside(i, j);
          if (inside) ++inside_seen;
          if (inside && distance > parameters_.width * (1.0 + tolerance)) ++report.wrong_side_pairs;
          if (!inside && distance < parameters_.width * (1.0 - tolerance)) ++report.wrong_side_pairs;
        }
      }
    });
    for (int k = 0; k < partners_.size(i); ++k) {
      const std::int32_t j = partners_.begin(i)[k];
      if (j < 0 || j >= count_ || !is_inside(j, i)) ++report.inconsistent_lists;
    }
  }
  if (inside_seen != inside_pairs_) ++report.inconsistent_lists;
  report.inconsistent_lists += grid_.inconsistencies();
  report.inconsistent_lists += queue_.inconsistencies(*this, std::int32_t(count_));
  return report;
}

template <int D>
std::size_t Engine<D>::bytes() const {
  return particles_.capacity() * sizeof(Particle) + schedule_.capacity() * sizeof(Schedule) +
         queue_.bytes() +
         original_id_.capacity() * sizeof(std::int32_t) +
         last_core_.capacity() * sizeof(double) +
         grid_.bytes() + partners_.bytes() + neighbours_.bytes() +
         anchor_.capacity() * sizeof(std::array<double, D>) +
         list_mark_.capacity() + fresh_list_.capacity() * sizeof(std::int32_t) + sizeof(*this);
}

template class Engine<2>;
template class Engine<3>;

}  // namespace freecool::particles
