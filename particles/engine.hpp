// The event-driven engine: N equal inelastic hard disks (D = 2) or spheres (D = 3), d = m = 1,
// with an optional square well/shoulder, in a periodic box (physics.md section 1).
// Design (Smallenburg, Eur. Phys. J. E 2022, "one event per particle" variant): every particle
// holds only its own earliest event (a pair event validated lazily through the partner's
// collision counter, and its next cell crossing, or in list mode its next neighbour-list
// update); a calendar queue keyed by those times orders the particles; particles are advanced
// only when touched; per-pair step state is explicit. Dense systems and clusters use Verlet
// lists on anchors instead of cell crossings (the layout is chosen and switched automatically).
// Numbers stay of order one: internal velocities are rescaled when T falls, with the true
// velocity and time scales kept as separate factors (physics.md section 1, last points).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "particles/binary_io.hpp"
#include "particles/calendar_queue.hpp"
#include "particles/cell_grid.hpp"
#include "particles/pair_events.hpp"
#include "particles/particle_records.hpp"
#include "particles/pair_lists.hpp"

namespace freecool::particles {

// Layout choices that change speed, not physics.
struct EngineTuning {
  double cell_side = 0.0;  // requested cell side (0: automatic); never below the range
  // Neighbour lists (Verlet lists with a skin, for dense systems and clusters): < 0 automatic
  // (by density), 0 off (cells only), > 0 on with this skin (diameters).
  double neighbour_skin = -1.0;
};

// The physics of a run, and its layout choices.
struct EngineParameters : EngineTuning {
  double box_side = 0.0;    // L
  double restitution = 1.0; // r of core collisions (normal component)
  double phi = 0.0;         // step height in units of T0 (< 0 well, > 0 shoulder, 0 hard)
  double width = 1.5;       // omega, step radius in diameters (> 1)
  // The treatment of inelastic collapse (physics.md section 1): a core collision is made
  // elastic when either particle had a core collision less than tc ago (the TC model; 0
  // disables; with tc_speed > 0 only collisions slower than tc_speed sqrt(T_g)), or when its
  // normal relative speed is below elastic_speed sqrt(T_g) (0 disables).
  double tc = 0.0;          // in true time units, or with collision_time_unit > 0 in units of
  double collision_time_unit = 0.0;  // the current mean collision time unit / sqrt(T_g)
  double tc_speed = 0.0;    // > 0: the TC model acts only below v_n = tc_speed sqrt(T_g)
  double elastic_speed = 0.0;
};

// Events processed, by kind. `events()` counts the ones that happened physically plus cell
// crossings; `invalidated` ones (a partner changed since prediction) are bookkeeping.
struct EventCounts {
  std::int64_t core = 0, capture = 0, escape = 0, bounce = 0, cell_crossing = 0;
  std::int64_t invalidated = 0;   // stale predictions discarded (lazy invalidation)
  std::int64_t grazing = 0;       // predicted events that round-off turned into no-ops
  std::int64_t made_elastic = 0;  // core collisions the TC model made elastic
  std::int64_t rescales = 0;      // velocity/clock rescalings (full rebuilds)
  std::int64_t grazing_bounces = 0;  // bounces reflected at the minimum angle (round-off)
  std::int64_t list_updates = 0;     // neighbour-list rebuilds of one particle (list mode)
  std::int64_t scans = 0, candidates = 0;  // neighbour searches and the pairs they examined
  std::int64_t layout_switches = 0;  // automatic changes between cells and neighbour lists
  std::int64_t events() const {
    return core + capture + escape + bounce + cell_crossing + list_updates;
  }
  std::int64_t pair_events() const { return core + capture + escape + bounce; }
};

// Stop criteria for Engine::advance (whichever comes first).
struct AdvanceLimits {
  double true_time = never;  // process only events at or before this true time
  std::int64_t core_collisions = std::numeric_limits<std::int64_t>::max();  // cumulative
  double min_temperature = 0.0;  // stop once T_g (true) falls below (checked after events)
  std::int64_t max_queue_pops = std::numeric_limits<std::int64_t>::max();
};

enum class AdvanceResult { time_reached, collisions_reached, temperature_reached, budget_spent };

// One pair event as seen by a diagnostic hook (Engine::set_pair_event_hook): the particles by
// input index, the true time, the normal velocity before the event (true units, < 0
// approaching) and whether the TC model made a core collision elastic.
struct PairEventRecord {
  std::int32_t i, j;
  PairOutcome outcome;
  bool made_elastic;
  double true_time;
  double normal_velocity;
};
using PairEventHook = void (*)(void* context, const PairEventRecord& event);

// Result of the invariant checker (tests and --check runs).
struct InvariantReport {
  std::int64_t overlapping_pairs = 0;    // |r| < 1 - tolerance
  std::int64_t wrong_side_pairs = 0;     // explicit step state disagrees with |r| vs omega
  std::int64_t inconsistent_lists = 0;   // partner, cell or neighbour lists or the queue broken
  double smallest_distance = never;
  bool ok() const { return overlapping_pairs == 0 && wrong_side_pairs == 0 && inconsistent_lists == 0; }
  std::string describe() const;
};

template <int D>
class Engine {
 public:
  static_assert(D == 2 || D == 3);
  // positions: N*D values in [0, L) (any real values are wrapped), velocities N*D (true
  // units). Pair states are taken from the geometry (|r| < omega: inside).
  Engine(const EngineParameters& parameters, std::span<const double> positions,
         std::span<const double> velocities);
  // Restores an engine written by save() (bit-identical continuation).
  Engine(const EngineParameters& parameters, BinaryReader& reader);
  void save(BinaryWriter& writer) const;

  // Processes events until a limit is reached. Deterministic: the same state and limits give
  // the same trajectory bit for bit.
  AdvanceResult advance(const AdvanceLimits& limits);
  // Processes one queue entry (an event, a stale prediction or a crossing).
  void process_next();

  // Preparation helpers (physics.md section 2).
  void set_restitution(double restitution) { parameters_.restitution = restitution; }
  // Rescales velocities to T_g = temperature, sets the true time to 0, clears the counters,
  // the dissipated energy, the pressure accumulators and the TC memory.
  void restart_clock(double temperature);

  // Observables (true units). The state is valid from current_time() until the next event,
  // so these may be evaluated at any time in [current_time(), next_event_time()].
  std::int64_t particles() const { return count_; }
  double box_side() const { return box_side_; }
  double current_time() const;
  double next_event_time() const;
  double kinetic_energy() const;  // exact sum, true units
  double potential_energy() const { return parameters_.phi * double(inside_pairs_); }
  std::int64_t inside_pairs() const { return inside_pairs_; }
  double granular_temperature() const { return 2.0 * kinetic_energy() / (D * double(count_)); }
  double energy_dissipated() const { return dissipated_; }
  std::array<double, D> total_momentum() const;
  const EventCounts& counts() const { return counts_; }
  // Positions at true time t (>= current_time()), wrapped into [0, L), and velocities.
  void positions_at(double true_time, std::vector<double>& out) const;
  // The same positions with their image counts: the signed number of times each particle
  // crossed the periodic boundary along each axis since restart_clock (or construction), so
  // that position + image L is its unwrapped position (N*D values each, input order).
  void positions_at(double true_time, std::vector<double>& out,
                    std::vector<std::int32_t>& images) const;
  void velocities(std::vector<double>& out) const;
  // Moments of the velocity distribution, independent of the velocity scale.
  struct VelocityMoments { double kurtosis_component, kurtosis_speed; };
  VelocityMoments velocity_moments() const;

  // Virial pressure over the window since the previous call (or since restart_clock):
  // p = [int sum m v^2 dt + sum r_ij . dp_ij] / (D V dt_window) (physics.md section 7),
  // evaluated up to true time t >= current_time(); resets the window.
  double take_pressure(double true_time);
  double pressure_at(double true_time) const;  // the same value, without resetting the window

  InvariantReport check_invariants(double tolerance = 1e-9) const;
  double cell_side() const { return grid_.cell_side(); }
  bool uses_neighbour_lists() const { return lists_; }
  double neighbour_skin() const { return lists_ ? skin_ : 0.0; }
  int cells_per_side() const { return grid_.cells_per_side(); }
  std::size_t bytes() const;  // memory held by the engine
  // Diagnostics: `hook(context, event)` after every pair event (nullptr: none). Not saved.
  void set_pair_event_hook(PairEventHook hook, void* context) {
    pair_event_hook_ = hook;
    pair_event_context_ = context;
  }

 private:
  using Particle = ParticleRecord<D>;
  using Schedule = ScheduleRecord<D>;

  // engine.cpp: construction, the event loop, its handlers, maintenance.
  void build_cells();
  void set_interaction();  // has_step_, width2_, range2_ from the parameters
  // Whether the core collision of i and j at now_ with this normal velocity is made elastic
  // (EngineParameters: tc, collision_time_unit, elastic_speed).
  bool made_elastic(std::int32_t i, std::int32_t j, double normal_velocity);
  double physical_tc() const { return parameters_.collision_time_unit > 0.0 ? 0.0 : parameters_.tc; }
  void rebuild_all_events();
  void advance_particle(Particle& p) const;  // to now_
  std::array<double, D> position_now(const Particle& p) const;
  void handle_pair_event(std::int32_t i);
  void handle_cell_crossing(std::int32_t i);
  void maintenance();  // rebase the clock; rescale velocities when T has fallen
  bool is_inside(std::int32_t i, std::int32_t j) const { return partners_.contains(i, j); }
  void set_inside(std::int32_t i, std::int32_t j, bool inside);
  void insert_in_cell(std::int32_t i);
  void remove_from_cell(std::int32_t i);

  // pair_search.hpp: crossing predictions and neighbour searches.
  // The particle's next bookkeeping event: its cell crossing (cell mode) or the moment it
  // leaves the sphere of radius skin/2 around its anchor (list mode).
  void predict_crossing(std::int32_t i);
  void predict_cell_crossing(std::int32_t i);  // all axes (after a velocity change)
  void select_cell_crossing(std::int32_t i);   // the earliest of its axis_time
  // Pair predictions of particle i (at now_) against all 3^D neighbour cells (`full`), or
  // only the 3^(D-1) slab entered by a crossing along `axis` towards `side`; the stored pair
  // event is replaced only by an earlier one.
  void scan_neighbours(std::int32_t i, bool full, int axis, int side);
  void scan_pair(std::int32_t i, std::int32_t j);  // full scans of both, after their pair event
  // Cell mode: the scan of i, and with `pair` the same scan for `other` (in i's cell) at once.
  template <bool pair>
  void scan_cells(std::int32_t i, std::int32_t other, bool full, int axis, int side);
  // A search's best event so far: its time (the bound for the candidates after it) and kind.
  struct Best {
    double bound;
    std::int32_t partner;
    PairEventKind kind;
  };
  // Cell scans: candidate j of i (at now_), shifted by its cell's periodic image; `best` is
  // i's best event so far, written to its schedule by commit_best at the end of the scan.
  void consider_pair(std::int32_t i, const std::array<double, D>& position_i, std::int32_t j,
                     const double* shift, Best& best);
  void commit_best(std::int32_t i, const Best& best);
  // The early rejection, from the pair's relative state (r.r, r.v, v.v) and its step state:
  // false if the pair cannot have an event before `bound`.
  bool may_beat(double bound, double r2, double approach, double speed2, bool inside) const;
  // The time before which i's search keeps events: its pair event so far and, in list mode,
  // its next list update (every pair is predicted again then, so later events need not be
  // found; Smallenburg 2022).
  double search_bound(std::int32_t i) const {
    const Schedule& s = schedule_[i];
    return lists_ ? std::min(s.pair_time, s.cross_time()) : s.pair_time;
  }
  void scan_list(std::int32_t i);  // list mode, in vector blocks

  // neighbour_lists.hpp: list mode (Verlet lists on anchors): i's list holds every j with
  // |a_i - a_j| < range + skin, a the positions at the last update; a particle updates its
  // list when it has moved skin/2 from its anchor, so no pair can come within range unseen.
  void handle_list_update(std::int32_t i);
  void build_all_lists();
  void add_neighbours(std::int32_t i);  // from the anchor cells around i, both directions
  template <class Visit>  // visit(j) for every j != i with |a_i - a_j| < range + skin
  void for_each_within_list_range(std::int32_t i, Visit&& visit) const;
  // Wraps i's position into the box, counting the wrap in its image, and sets its cell
  // (and, in list mode, its anchor).
  void place_in_box(std::int32_t i);

  // prefetch.hpp: cache hints.
  // Large N: the events a few buckets ahead (prefetch_step, once per event).
  void prefetch_step();
  void prefetch_advance();  // one visit of the next lane
  void prefetch_cells(std::int32_t i) const;
  void prefetch_list(std::int32_t i) const;  // i's neighbour list (list mode)
  void prefetch_neighbours(std::int32_t i) const;  // the records on i's list (list mode)

  // engine_layout.cpp: cells or lists, and renumbering.
  void set_layout(double skin);  // cells only (skin 0) or neighbour lists; allocates the cells
  void set_list_geometry();  // half_skin2_, list_range2_ from skin_ and the range
  double packing_fraction() const;
  // The distance within which pairs interact: the step's width, or the core.
  double interaction_range() const { return has_step_ ? parameters_.width : 1.0; }
  // nu range^D: the packing fraction of spheres of the interaction range (nu without a step);
  // how many neighbours a search meets, and so what sets the layout.
  double range_packing_fraction() const;
  // Automatic layout: switch between cells and lists when the run clusters or dilutes.
  bool layout_wanted(bool& lists) const;
  void relayout_cells();  // cell membership (list mode: anchors) from the positions, at now_
  void reorder_by_cell();  // renumber particles along the cells (memory locality, large N)

  // engine_checkpoint.cpp: the checkpoint's table of fields, for save (Self const) and load.
  template <class Self, class Io>
  static void checkpoint_fields(Self& engine, Io& io);

  // The queue's host interface (calendar_queue.hpp): the queue links in the schedules, the
  // event time min(pair_time, cross_time), and a hint for the particles of the next events.
  friend class CalendarQueue<Engine>;
  QueueLinks& links(std::int32_t i) { return schedule_[i].links; }
  const QueueLinks& links(std::int32_t i) const { return schedule_[i].links; }
  void entering_heap(std::int32_t i) const;
  double event_time(std::int32_t i) const {
    const Schedule& s = schedule_[i];
    const double cross = s.cross_time();
    return s.pair_time < cross ? s.pair_time : cross;
  }

  EngineParameters parameters_;
  std::int64_t count_ = 0;
  double box_side_ = 0.0;
  bool has_step_ = false;
  double width2_ = 0.0;
  double range2_ = 1.0;  // squared interaction range
  bool lists_ = false;
  double skin_ = 0.0;
  double half_skin2_ = 0.0;    // (skin/2)^2: how far a particle may move from its anchor
  double list_range2_ = 0.0;   // (range + skin)^2, with a round-off margin

  std::vector<Particle> particles_;
  std::vector<Schedule> schedule_;
  std::vector<double> last_core_;  // 3D: the TC model's memory (2D: in the schedules)
  double& last_core(std::int32_t i) {
    if constexpr (D == 2) return schedule_[i].last_core_time; else return last_core_[i];
  }
  std::vector<std::int32_t> original_id_;  // input index of each (renumbered) particle
  CalendarQueue<Engine> queue_;
  // Prefetching ahead of the queue (large N; hints only, not checkpointed).
  bool prefetch_ahead_ = false;
  // One lane per bucket of the lookahead window (lane k: the buckets = k modulo the lane
  // count), each walking its bucket's list one node per visit, so that the walks' cache misses
  // overlap: `node` is the node requested at the lane's last visit (-1: none, or the end).
  struct PrefetchLane {
    std::int64_t bucket = -1;
    std::int32_t node = -1;
    bool head_requested = false;
  };
  static constexpr std::size_t prefetch_lanes = queue_lookahead;  // about 24 events
  PrefetchLane lanes_[prefetch_lanes];
  std::size_t next_lane_ = 0;
  CellGrid<D> grid_;
  // Explicit step state: the partners inside the step of each particle.
  PairLists<std::uint8_t> partners_;
  // Neighbour lists (list mode) and the anchors.
  PairLists<std::uint16_t> neighbours_;
  std::vector<std::array<double, D>> anchor_;
  // Scratch of list mode (derived, not checkpointed): the new list of an update, and marks of
  // its old neighbours or of a scanning particle's step partners (all clear between uses).
  std::vector<std::int32_t> fresh_list_;
  std::vector<std::uint8_t> list_mark_;
  std::int64_t inside_pairs_ = 0;

  // Clock and scales: v_true = velocity_scale_ * v_internal; t_true = time_offset_ +
  // t_internal / velocity_scale_. phi and tc are converted into internal units.
  double now_ = 0.0;
  double velocity_scale_ = 1.0;
  double time_offset_ = 0.0;
  double internal_phi_ = 0.0;
  double internal_tc_ = 0.0;
  // Scale-free forms of the thresholds: with S = internal_sum_v2_ = D N T_int, the TC time in
  // collision times is tc_int^2 = tc_collision2_ / S, and the slow-collision thresholds are
  // v_n^2 < tc_speed2_ S and v_n^2 < elastic_speed2_ S.
  double tc_collision2_ = 0.0;
  double tc_speed2_ = 0.0;
  double elastic_speed2_ = 0.0;
  double internal_sum_v2_ = 0.0;  // sum of v_internal^2, updated per event, exact at maintenance
  std::int64_t pops_since_maintenance_ = 0;
  EventCounts counts_at_maintenance_;  // the window over which the layout is judged
  std::int64_t maintenance_interval_ = 0;

  // Pressure window (true units): integral of sum v^2 dt and sum of r . dp.
  double window_start_ = 0.0;
  double window_kinetic_ = 0.0;
  double window_virial_ = 0.0;
  double window_last_time_ = 0.0;  // internal time up to which window_kinetic_ is summed

  double dissipated_ = 0.0;  // true units, cumulative
  EventCounts counts_;
  PairEventHook pair_event_hook_ = nullptr;
  void* pair_event_context_ = nullptr;
  // Periods of the box crossed per axis: the unwrapped position is position + image L. Only
  // the wraps touch it (a crossing of the box's faces, or place_in_box), so it stays out of
  // the records the event loop reads.
  std::vector<std::array<std::int32_t, D>> image_;
};

}  // namespace freecool::particles
