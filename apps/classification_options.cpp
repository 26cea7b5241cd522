// Classification criteria options (classification_options.hpp).
#include "apps/classification_options.hpp"

namespace freecool::apps {

void add_classification_options(CLI::App& command, comparisons::ClassificationCriteria& criteria) {
  command
      .add_option("--cluster-threshold", criteria.cluster_threshold,
                  "mean S(k)/S_hom over 0 < |n| <= modes at which a sample is CL/SB (default 4)")
      ->check(CLI::PositiveNumber);
  command
      .add_option("--shear-threshold", criteria.shear_threshold,
                  "mean S_T over 0 < |n| <= modes at which a sample is SS (default 4)")
      ->check(CLI::PositiveNumber);
  command
      .add_option("--band-threshold", criteria.band_threshold,
                  "band anisotropy (strongest k_min-scale density direction over the strongest "
                  "perpendicular one) at which a clustered sample is SB (default 10)")
      ->check(CLI::PositiveNumber);
  command
      .add_option("--modes", criteria.modes,
                  "the enhancements average the modes 0 < |n| <= this (default 2)")
      ->check(CLI::Range(1, 8));
  command
      .add_option("--persistence", criteria.persistence_decades,
                  "decades of tau over which a state must hold in consecutive samples to count "
                  "(default 0.25; 0: every sample's state counts)")
      ->check(CLI::Range(0.0, 10.0));
}

}  // namespace freecool::apps
