// Engine<D> members, the invariant checker (tests and --check runs): no overlaps, explicit step
// states that agree with the distances, consistent cell, partner and neighbour lists, and a
// queue whose every particle sits where its event time says; and the engine's memory.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "particles/engine.hpp"

namespace freecool::particles {

std::string InvariantReport::describe() const {
  return fmt::format("{} overlapping pairs, {} pairs on the wrong side of their step, {} list or "
                     "queue inconsistencies, smallest distance {:.17g}",
                     overlapping_pairs, wrong_side_pairs, inconsistent_lists, smallest_distance);
}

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
         image_.capacity() * sizeof(std::array<std::int32_t, D>) +
         last_core_.capacity() * sizeof(double) +
         grid_.bytes() + partners_.bytes() + neighbours_.bytes() +
         anchor_.capacity() * sizeof(std::array<double, D>) +
         list_mark_.capacity() + fresh_list_.capacity() * sizeof(std::int32_t) + sizeof(*this);
}

// The members defined here, for D = 2 and 3.
#define FREECOOL_ENGINE_INVARIANTS(D) \
  template InvariantReport Engine<D>::check_invariants(double) const; \
  template std::size_t Engine<D>::bytes() const;
FREECOOL_ENGINE_INVARIANTS(2)
FREECOOL_ENGINE_INVARIANTS(3)
#undef FREECOOL_ENGINE_INVARIANTS

}  // namespace freecool::particles
