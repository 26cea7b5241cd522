// Engine<D> members, data layout: the cell size, cells or neighbour lists and the automatic
// switch between them in runs that cluster or dilute, and the renumbering of particles along
// the cells in Z order (memory locality at large N). Policy numbers: layout_policy.hpp.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "particles/engine.hpp"
#include "particles/layout_policy.hpp"

namespace freecool::particles {

namespace {
// Relative margin on the squared list range: a particle is re-anchored when round-off may have
// carried it a hair beyond skin/2.
constexpr double list_range_margin = 1e-9;
}  // namespace

template <int D>
double Engine<D>::packing_fraction() const {
  return double(count_) / std::pow(box_side_, D) * (D == 2 ? M_PI / 4.0 : M_PI / 6.0);
}

template <int D>
double Engine<D>::range_packing_fraction() const {
  return packing_fraction() * std::pow(interaction_range(), D);
}

template <int D>
void Engine<D>::set_list_geometry() {
  const double range = interaction_range();
  half_skin2_ = 0.25 * skin_ * skin_;
  list_range2_ = (range + skin_) * (range + skin_) * (1.0 + list_range_margin);
}

template <int D>
void Engine<D>::set_layout(double skin) {
  const auto& P = parameters_;
  const double range = interaction_range();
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
    // cell crossings do not swamp the collisions. Per distance travelled, crossings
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
bool Engine<D>::layout_wanted(bool& lists) const {
  if (parameters_.neighbour_skin >= 0.0) return false;             // fixed by the user
  if (automatic_skin(D, range_packing_fraction()) > 0.0) return false;  // dense: lists throughout
  const double range = interaction_range();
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
  std::vector<std::array<std::int32_t, D>> images(count_);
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
    images[k] = image_[old];
  }
  particles_.swap(renumbered);
  schedule_.swap(schedules);
  original_id_.swap(ids);
  image_.swap(images);
  last_core_.swap(last_core);
  partners_.renumber(order, rank);
  if (lists_) neighbours_.renumber(order, rank);
  anchor_.swap(anchors);
  grid_.clear();
  for (std::int32_t k = count_; k-- > 0;) insert_in_cell(k);  // lists in ascending order
}

// The members defined here, for D = 2 and 3.
#define FREECOOL_ENGINE_LAYOUT(D) \
  template double Engine<D>::packing_fraction() const; \
  template double Engine<D>::range_packing_fraction() const; \
  template void Engine<D>::set_list_geometry(); \
  template void Engine<D>::set_layout(double); \
  template bool Engine<D>::layout_wanted(bool&) const; \
  template void Engine<D>::relayout_cells(); \
  template void Engine<D>::reorder_by_cell();
FREECOOL_ENGINE_LAYOUT(2)
FREECOOL_ENGINE_LAYOUT(3)
#undef FREECOOL_ENGINE_LAYOUT

}  // namespace freecool::particles
