// Particle states of a finished comparison from its stored spectra (reclassification.hpp).
#include "comparisons/reclassification.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/case.hpp"
#include "core/h5.hpp"

namespace freecool::comparisons {

namespace {

// The stored spectra as StructureSpectrum objects (mode order as stored, so as computed).
std::vector<StructureSpectrum> stored_spectra(const h5::Group& spectra, int dimension,
                                              std::size_t samples, const std::string& file) {
  const auto harmonic = spectra.read_doubles("harmonic");
  const std::size_t modes = harmonic.size() / 3;
  const auto density = spectra.read_doubles("density");
  const auto longitudinal = spectra.read_doubles("longitudinal");
  const auto transverse = spectra.read_doubles("transverse");
  for (const auto* values : {&density, &longitudinal, &transverse})
    if (values->size() != samples * modes)
      throw std::runtime_error(fmt::format("{}: /structure_factor/particles holds {} values, not "
                                           "{} samples x {} modes", file, values->size(), samples,
                                           modes));
  std::vector<StructureSpectrum> result(samples);
  for (std::size_t s = 0; s < samples; ++s) {
    result[s].dimension = dimension;
    for (std::size_t m = 0; m < modes; ++m) {
      WaveVectorMode mode;
      for (int d = 0; d < 3; ++d) mode.harmonic[d] = int(std::lround(harmonic[3 * m + d]));
      mode.density = density[s * modes + m];
      mode.longitudinal = longitudinal[s * modes + m];
      mode.transverse = transverse[s * modes + m];
      result[s].modes.push_back(mode);
    }
  }
  return result;
}

// Every mode with |n| <= criteria.modes must be stored: the stored set is |n| <= its largest.
void require_stored_modes(const StructureSpectrum& spectrum, int modes, const std::string& file) {
  int largest = 0;
  for (const auto& mode : spectrum.modes) {
    const auto& n = mode.harmonic;
    largest = std::max(largest, n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  const int stored = int(std::floor(std::sqrt(double(largest)) + 1e-9));
  if (modes < 1 || modes > stored)
    throw InputError(fmt::format("--modes {}: {} stores the modes |n| <= {} (allowed: 1..{})",
                                 modes, file, stored, stored));
}

}  // namespace

Reclassification reclassify_particles(const std::filesystem::path& comparison_file,
                                      const ClassificationCriteria& criteria) {
  const std::string file = comparison_file.string();
  h5::InputFile input(comparison_file);
  const auto classification = input.open_group("classification");
  const auto spectra = input.open_group("structure_factor/particles");
  Reclassification result;
  result.tau = classification.read_doubles("tau");
  result.granular_temperature = classification.read_doubles("granular_temperature");
  if (spectra.read_doubles("tau") != result.tau ||
      result.granular_temperature.size() != result.tau.size())
    throw std::runtime_error(file + ": /classification and /structure_factor/particles hold "
                                    "different samples");
  const int dimension = int(input.read_integer_attribute("dimension"));
  const double packing_fraction = input.read_double_attribute("packing_fraction");
  const auto spectra_of_samples = stored_spectra(spectra, dimension, result.tau.size(), file);
  if (!spectra_of_samples.empty())
    require_stored_modes(spectra_of_samples.front(), criteria.modes, file);
  for (const auto& spectrum : spectra_of_samples) {
    result.measures.push_back(measure_state(spectrum, packing_fraction, criteria));
    result.states.push_back(classify(result.measures.back(), criteria));
  }
  return result;
}

}  // namespace freecool::comparisons
