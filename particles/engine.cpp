// The event-driven engine (engine.hpp): construction, the event loop and its handlers (pair
// events with the collision rules of pair_events.hpp, cell crossings), and the maintenance that
// rebases the clock and rescales velocities (physics.md section 1). The hot components are
// included here, so that the whole event loop is one translation unit.
#include "particles/engine.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "particles/layout_policy.hpp"
#include "particles/neighbour_lists.hpp"
#include "particles/pair_search.hpp"
#include "particles/prefetch.hpp"

namespace freecool::particles {

namespace {
// Rescale internal velocities when the internal temperature leaves [1e-2, 1e2].
constexpr double rescale_below = 1e-2, rescale_above = 1e2;
// Bounces closer to the tangent than this angle (radians) are reflected at this angle, so that
// the reflected normal velocity is far above round-off (see handle_pair_event).
constexpr double grazing_bounce_floor = 1e-5;
constexpr double grazing_bounce_floor2 = grazing_bounce_floor * grazing_bounce_floor;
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
  image_.resize(count_);
  for (std::int64_t i = 0; i < count_; ++i) {
    Particle& p = particles_[i];
    Schedule& s = schedule_[i];
    std::memset(&p, 0, sizeof(Particle));
    std::memset(&s, 0, sizeof(Schedule));
    for (int d = 0; d < D; ++d) {
      double x = std::fmod(positions[i * D + d], box_side_);
      if (x < 0.0) x += box_side_;
      if (x >= box_side_) x = 0.0;
      image_[i][d] = std::int32_t(std::lround((positions[i * D + d] - x) / box_side_));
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
  internal_tc_ = physical_tc();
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
  double skin = P.neighbour_skin;
  if (skin < 0.0) {
    // Automatic: lists where they pay off and fit (3 cells of range + skin across the box).
    const double range = interaction_range();
    skin = automatic_skin(D, range_packing_fraction());
    if (std::floor(box_side_ / (range + skin)) < 3.0) skin = 0.0;
  }
  set_layout(skin);
}

template <int D>
void Engine<D>::set_interaction() {
  has_step_ = parameters_.phi != 0.0;
  width2_ = parameters_.width * parameters_.width;
  const double range = interaction_range();
  range2_ = range * range;
  // The TC time in collision times, tc u / sqrt(T_int) with T_int = S / (D N) (see the header).
  const double tc_time = parameters_.tc * parameters_.collision_time_unit;
  tc_collision2_ = tc_time * tc_time * double(D) * double(count_);
  const double per_degree = 1.0 / (double(D) * double(count_));
  tc_speed2_ = parameters_.tc_speed * parameters_.tc_speed * per_degree;
  elastic_speed2_ = parameters_.elastic_speed * parameters_.elastic_speed * per_degree;
}

template <int D>
bool Engine<D>::made_elastic(std::int32_t i, std::int32_t j, double normal_velocity) {
  const double v2 = normal_velocity * normal_velocity;
  if (tc_speed2_ == 0.0 || v2 < tc_speed2_ * internal_sum_v2_) {
    if (internal_tc_ > 0.0 &&
        (now_ - last_core(i) < internal_tc_ || now_ - last_core(j) < internal_tc_))
      return true;
    if (tc_collision2_ > 0.0) {
      const double since = now_ - std::max(last_core(i), last_core(j));
      if (since * since * internal_sum_v2_ < tc_collision2_) return true;
    }
  }
  return elastic_speed2_ > 0.0 &&
         v2 < elastic_speed2_ * internal_sum_v2_;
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
      if (restitution < 1.0 && made_elastic(i, j, normal_velocity)) {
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
  if (pair_event_hook_) [[unlikely]]
    pair_event_hook_(pair_event_context_,
                     {original_id_[i], original_id_[j], result.outcome, elastic_by_tc,
                      time_offset_ + now_ / velocity_scale_, normal_velocity * velocity_scale_});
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
  const int next = s.cell[axis] + side;  // before wrapping: -1 or n through a face of the box
  const int cell = step_cell(s.cell[axis], side, n);
  s.cell[axis] = std::int16_t(cell);
  p.position[axis] = (cell + 1 - up) * grid_.cell_side();
  if (unsigned(next) >= unsigned(n)) [[unlikely]] image_[i][axis] += side;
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
    // dense systems): requested one event ahead.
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
    internal_tc_ = physical_tc() * velocity_scale_;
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
  // Image counts start at 0: the unwrapped positions are the wrapped ones at t = 0.
  for (std::int32_t i = 0; i < count_; ++i)
    for (int d = 0; d < D; ++d) {
      std::int32_t periods = 0;
      wrap_into_box(particles_[i].position[d], box_side_, periods);
      image_[i][d] = -periods;
    }
  now_ = 0.0;
  velocity_scale_ = 1.0;
  time_offset_ = 0.0;
  internal_phi_ = parameters_.phi;
  internal_tc_ = physical_tc();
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

template class Engine<2>;
template class Engine<3>;

}  // namespace freecool::particles
