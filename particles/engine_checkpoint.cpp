// Engine checkpoints: one versioned table of the saved fields, read by save() and by the
// restoring constructor alike, and the state derived from them after a load. A resumed engine
// continues bit for bit.
#include <stdexcept>
#include <type_traits>

#include "particles/engine.hpp"
#include "particles/layout_policy.hpp"

namespace freecool::particles {

namespace {
// The format tag, "FCEA". Any change to the table (or to the queue's and the pair lists' own
// fields, or to a saved record's layout) takes the next tag.
constexpr std::uint32_t checkpoint_format = 0x46434541;

struct CheckpointWriter {
  static constexpr bool loading = false;
  BinaryWriter& w;
  template <class T>
  void value(const T& v) { w.put(v); }
  template <class T>
  void vector(const std::vector<T>& v) { w.put_vector(v); }
  template <class Lists>
  void lists(const Lists& l, const char*) { l.save(w); }
};

struct CheckpointReader {
  static constexpr bool loading = true;
  BinaryReader& r;
  template <class T>
  void value(T& v) { v = r.get<T>(); }
  template <class T>
  void vector(std::vector<T>& v) { v = r.get_vector<T>(); }
  template <class Lists>
  void lists(Lists& l, const char* what) { l.load(r, what); }
};
}  // namespace

template <int D>
template <class Self, class Io>
void Engine<D>::checkpoint_fields(Self& e, Io& io) {
  io.value(e.count_);
  if constexpr (Io::loading) {
    // The physics comes from the caller (which checks it against the saved case); only the
    // layout choices are the saved ones.
    EngineParameters saved;
    io.value(saved);
    static_cast<EngineTuning&>(e.parameters_) = saved;
  } else {
    io.value(e.parameters_);
  }
  io.value(e.box_side_);
  decltype(e.grid_)::fields(e.grid_, io);
  io.vector(e.particles_);
  io.vector(e.schedule_);  // with the queue links
  io.vector(e.last_core_);  // 3D (2D: in the schedules)
  io.vector(e.original_id_);
  io.vector(e.image_);
  decltype(e.queue_)::fields(e.queue_, io);
  io.lists(e.partners_, "partners inside the step");
  io.value(e.inside_pairs_);
  io.value(e.lists_);
  io.value(e.skin_);
  io.lists(e.neighbours_, "neighbours");
  io.vector(e.anchor_);
  io.value(e.now_);
  io.value(e.velocity_scale_);
  io.value(e.time_offset_);
  io.value(e.internal_phi_);
  io.value(e.internal_tc_);
  io.value(e.internal_sum_v2_);
  io.value(e.pops_since_maintenance_);
  io.value(e.counts_at_maintenance_);
  io.value(e.maintenance_interval_);
  io.value(e.window_start_);
  io.value(e.window_kinetic_);
  io.value(e.window_virial_);
  io.value(e.window_last_time_);
  io.value(e.dissipated_);
  io.value(e.counts_);
}

template <int D>
void Engine<D>::save(BinaryWriter& w) const {
  w.put(checkpoint_format);
  w.put(std::int32_t(D));
  CheckpointWriter io{w};
  checkpoint_fields(*this, io);
}

template <int D>
Engine<D>::Engine(const EngineParameters& parameters, BinaryReader& r) : parameters_(parameters) {
  if (r.get<std::uint32_t>() != checkpoint_format || r.get<std::int32_t>() != D)
    throw std::runtime_error("checkpoint: not an engine state of this dimension");
  CheckpointReader io{r};
  checkpoint_fields(*this, io);
  if (std::int64_t(particles_.size()) != count_ || std::int64_t(schedule_.size()) != count_ ||
      std::int64_t(last_core_.size()) != (D == 3 ? count_ : 0) ||
      std::int64_t(image_.size()) != count_)
    throw std::runtime_error("checkpoint: inconsistent engine state");
  // Derived state.
  set_interaction();
  prefetch_ahead_ = count_ > prefetch_threshold;
  queue_.after_load(prefetch_ahead_);
  grid_.after_load(box_side_);  // a cell is occupied when one of its particles is in it
  for (const Schedule& s : schedule_) grid_.set_occupied(s.cell, true);
  set_list_geometry();
  list_mark_.assign(lists_ ? count_ : 0, 0);
  // The randomly accessed arrays on huge pages, as in a run started afresh.
  move_to_huge_pages(particles_);
  move_to_huge_pages(schedule_);
}

template void Engine<2>::save(BinaryWriter&) const;
template void Engine<3>::save(BinaryWriter&) const;
template Engine<2>::Engine(const EngineParameters&, BinaryReader&);
template Engine<3>::Engine(const EngineParameters&, BinaryReader&);

}  // namespace freecool::particles
