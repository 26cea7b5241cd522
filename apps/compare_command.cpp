// `freecool compare CASE`: theory, stability, particles and hydro (started from the
// coarse-grained particle state) side by side -> DIR/comparison.h5 and DIR/report/index.html
// (comparisons/compare.hpp tells the story of a run).
#include <fmt/core.h>

#include "apps/classification_options.hpp"
#include "apps/common.hpp"
#include "comparisons/compare.hpp"

namespace freecool::apps {

void register_compare_command(CLI::App& app) {
  auto options = std::make_shared<CaseCommandOptions>();
  auto compare = std::make_shared<comparisons::CompareOptions>();
  auto no_hydro = std::make_shared<bool>(false);
  auto no_report = std::make_shared<bool>(false);
  auto* command = app.add_subcommand(
      "compare",
      "run theory, stability, particles and hydro (from the coarse-grained particle state) "
      "and compare them; writes DIR/comparison.h5 and DIR/report/index.html");
  add_case_options(*command, *options);
  command->add_flag("--no-hydro", *no_hydro, "skip the hydro stage");
  auto no_particles = std::make_shared<bool>(false);
  command->add_flag("--no-particles", *no_particles,
                    "skip the particles: the hydro alone from the case's hydro.initial, "
                    "classified by its growth (no report)");
  command->add_flag("--no-report", *no_report, "skip the HTML report");
  auto no_stability = std::make_shared<bool>(false);
  command->add_flag("--no-stability", *no_stability, "skip the stability stage");
  command->add_flag("--reuse", compare->reuse,
                    "keep stage results (theory.h5, particles.h5, ...) already in DIR");
  command->add_option("--snapshots-per-decade", compare->snapshots_per_decade,
                      "particle snapshots per decade of tau for the analysis (default 5)")
      ->check(CLI::Range(1, 100));
  command->add_option("--smoothing-particles", compare->smoothing_particles,
                      "particles per Gaussian kernel when coarse-graining for hydro (default 20)")
      ->check(CLI::PositiveNumber);
  command->add_option("--perturbation-scale", compare->perturbation_scale,
                      "scale the hydro start's deviation from homogeneity (the coarse-grained "
                      "noise) by this factor (default 1; comparisons/initial_perturbation.hpp)")
      ->check(CLI::PositiveNumber);
  command->add_option("--contact-distance", compare->analysis.contact_distance,
                      "cluster criterion: centres closer than this (diameters, default 1.1)")
      ->check(CLI::PositiveNumber);
  add_classification_options(*command, compare->analysis.criteria);
  command->add_option("--petsc", compare->hydro_petsc_args,
                      "PETSc options for the hydro stage (repeatable, e.g. --petsc=-ts_type)");
  command->callback([options, compare, no_hydro, no_particles, no_report, no_stability] {
    comparisons::CompareOptions run = *compare;
    run.user_case = load_case(*options);  // validates before any stage starts
    run.out_dir = options->out_dir;
    run.run_hydro = !*no_hydro;
    run.run_particles = !*no_particles;
    run.write_report = !*no_report;
    run.run_stability = !*no_stability;
    // The analysis defaults for the case's dimension, with the criteria given here.
    run.analysis = comparisons::default_analysis_options(run.user_case.system.dimension);
    run.analysis.criteria = compare->analysis.criteria;
    run.analysis.contact_distance = compare->analysis.contact_distance;
    comparisons::run_comparison(run);
  });
}

}  // namespace freecool::apps
