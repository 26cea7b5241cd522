// Engine<D> members, observables in true units: clock, energies, momentum, positions and
// velocities in input order, velocity moments, and the virial pressure over a window
// (physics.md sections 4 and 7).
#include <cmath>

#include "particles/engine.hpp"

namespace freecool::particles {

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
  std::vector<std::int32_t> images;
  positions_at(true_time, out, images);
}

template <int D>
void Engine<D>::positions_at(double true_time, std::vector<double>& out,
                             std::vector<std::int32_t>& images) const {
  out.resize(std::size_t(count_) * D);
  images.resize(std::size_t(count_) * D);
  const double t = (true_time - time_offset_) * velocity_scale_;
  for (std::int64_t i = 0; i < count_; ++i) {
    const Particle& p = particles_[i];
    for (int d = 0; d < D; ++d) {
      // The stored position may lie outside the box (list mode, or moved on since its last
      // wrap): the periods of this wrap add to the particle's image count.
      std::int32_t periods = 0;
      const double x =
          wrap_into_box(p.position[d] + p.velocity[d] * (t - p.time), box_side_, periods);
      const std::size_t k = std::size_t(original_id_[i]) * D + d;
      out[k] = x;
      images[k] = image_[i][d] + periods;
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

// The members defined here, for D = 2 and 3.
#define FREECOOL_ENGINE_OBSERVABLES(D) \
  template double Engine<D>::current_time() const; \
  template double Engine<D>::next_event_time() const; \
  template double Engine<D>::kinetic_energy() const; \
  template std::array<double, D> Engine<D>::total_momentum() const; \
  template void Engine<D>::positions_at(double, std::vector<double>&) const; \
  template void Engine<D>::positions_at(double, std::vector<double>&, \
                                        std::vector<std::int32_t>&) const; \
  template void Engine<D>::velocities(std::vector<double>&) const; \
  template Engine<D>::VelocityMoments Engine<D>::velocity_moments() const; \
  template double Engine<D>::pressure_at(double) const; \
  template double Engine<D>::take_pressure(double);
FREECOOL_ENGINE_OBSERVABLES(2)
FREECOOL_ENGINE_OBSERVABLES(3)
#undef FREECOOL_ENGINE_OBSERVABLES

}  // namespace freecool::particles
