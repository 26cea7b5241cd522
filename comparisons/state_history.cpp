// Persistent states, their sequence and the states at the T_g lines (state_history.hpp).
#include "comparisons/state_history.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace freecool::comparisons {

std::string persistent_label(const PersistentState& state) {
  return state ? state_label(*state) : "none";
}

int development(CoolingState state) {
  switch (state) {
    case CoolingState::homogeneous: return 0;
    case CoolingState::strong_shear: return 1;
    case CoolingState::clustering:
    case CoolingState::shear_bands: return 2;
  }
  return 0;
}

std::string StateHistory::sequence_text() const {
  if (sequence.empty()) return "none";
  std::string text;
  for (const auto state : sequence) {
    if (!text.empty()) text += '>';
    text += state_label(state);
  }
  return text;
}

bool StateHistory::transient() const {
  if (!final_state) return false;
  for (const auto state : sequence)
    if (development(state) > development(*final_state)) return true;
  return false;
}

namespace {

// log10 tau of each sample; samples at tau <= 0 take the first positive one's (no span).
std::vector<double> log_positions(const std::vector<double>& tau) {
  double first_positive = 0.0;
  for (double t : tau)
    if (t > 0.0) {
      first_positive = std::log10(t);
      break;
    }
  std::vector<double> position;
  for (double t : tau) position.push_back(t > 0.0 ? std::log10(t) : first_positive);
  return position;
}

}  // namespace

StateHistory state_history(const std::vector<double>& tau, const std::vector<CoolingState>& states,
                           double persistence_decades) {
  if (tau.size() != states.size())
    throw std::invalid_argument(fmt::format("state_history: {} times for {} states", tau.size(),
                                            states.size()));
  if (!(persistence_decades >= 0.0))
    throw std::invalid_argument(
        fmt::format("state_history: persistence {} decades (allowed: >= 0)", persistence_decades));
  for (std::size_t i = 1; i < tau.size(); ++i)
    if (tau[i] < tau[i - 1]) throw std::invalid_argument("state_history: tau is not ascending");
  // Sample times are kept to 9 significant digits, so a span of exactly F may come out 1e-9 short.
  constexpr double rounding = 1e-6;
  const auto position = log_positions(tau);
  StateHistory history;
  history.persistent.assign(states.size(), std::nullopt);
  PersistentState current;
  for (std::size_t begin = 0; begin < states.size();) {
    std::size_t end = begin + 1;  // the run is [begin, end)
    while (end < states.size() && states[end] == states[begin]) ++end;
    const bool persists = position[end - 1] - position[begin] + rounding >= persistence_decades;
    if (persists && current != states[begin]) {
      current = states[begin];
      history.sequence.push_back(*current);
      history.sequence_tau.push_back(tau[begin]);
    }
    for (std::size_t i = begin; i < end; ++i) history.persistent[i] = current;
    begin = end;
  }
  history.final_state = current;
  return history;
}

std::vector<TemperatureCrossing> states_at_temperatures(
    const std::vector<double>& tau, const std::vector<double>& granular_temperature,
    const StateHistory& history, const std::vector<double>& temperatures) {
  if (tau.size() != granular_temperature.size() || tau.size() != history.persistent.size())
    throw std::invalid_argument("states_at_temperatures: series of different lengths");
  std::vector<TemperatureCrossing> crossings;
  for (double line : temperatures) {
    TemperatureCrossing crossing;
    crossing.temperature = line;
    for (std::size_t i = 0; i < tau.size(); ++i)
      if (granular_temperature[i] < line) {
        crossing.tau = tau[i];
        crossing.state = history.persistent[i];
        break;
      }
    crossings.push_back(crossing);
  }
  return crossings;
}

}  // namespace freecool::comparisons
