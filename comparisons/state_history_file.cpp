// A state history in a result file (state_history_file.hpp).
#include "comparisons/state_history_file.hpp"

#include <string>

namespace freecool::comparisons {

void write_criteria_attributes(h5::Group& group, const ClassificationCriteria& criteria) {
  group.attribute("modes", criteria.modes);
  group.attribute("cluster_threshold", criteria.cluster_threshold);
  group.attribute("shear_threshold", criteria.shear_threshold);
  group.attribute("band_threshold", criteria.band_threshold);
}

void write_state_history(h5::Group& group, const StateHistory& history,
                         const std::vector<TemperatureCrossing>& crossings,
                         double persistence_decades) {
  std::vector<std::string> persistent, sequence, line_state;
  for (const auto& state : history.persistent) persistent.push_back(persistent_label(state));
  for (const auto state : history.sequence) sequence.push_back(state_label(state));
  std::vector<double> line_temperature, line_tau;
  for (const auto& c : crossings) {
    line_temperature.push_back(c.temperature);
    line_state.push_back(persistent_label(c.state));
    line_tau.push_back(c.tau);
  }
  group.write("persistent_state", persistent);
  auto entries = group.create_group("sequence");
  entries.write("state", sequence);
  entries.write("start_tau", history.sequence_tau);
  auto lines = group.create_group("temperature_lines");
  lines.write("granular_temperature", line_temperature);
  lines.write("state", line_state);
  lines.write("crossing_tau", line_tau);
  group.attribute("persistence_decades", persistence_decades);
  group.attribute("state_sequence", history.sequence_text());
  group.attribute("final_state", persistent_label(history.final_state));
  group.attribute("transient", history.transient() ? 1 : 0);
}

}  // namespace freecool::comparisons
