# Tests of comparisons/: coarse-graining, structure factors, clusters and their shapes,
# classification, the kinetic-energy bump, kurtosis collapse (analysis, against exact
# references); the resolved cases of a comparison and of a sweep's points, the "auto" hydro
# grid against the closed-form mean free path, the identity of a stored result, the
# comparison.h5 writer, the cooling comparison and the sweep's observables; the child
# processes of the stages; the scheduling of a sweep's points over ranks; result-file
# provenance and units; the compare and sweep commands end to end, and the hydro alone
# (compare --no-particles, a sweep's particle_runs = false).
freecool_test(comparisons_analysis_test
  SOURCES coarse_grain_test.cpp structure_factor_test.cpp clusters_test.cpp cluster_shape_test.cpp
          energy_bump_test.cpp kurtosis_collapse_test.cpp classification_test.cpp
          state_history_test.cpp linear_prediction_test.cpp equal_resolution_test.cpp
  LIBS freecool_comparisons freecool_stability)
freecool_test(comparisons_comparison_file_test
  SOURCES comparison_file_test.cpp cooling_comparison_test.cpp sweep_observables_test.cpp
  LIBS freecool_comparisons)
freecool_test(comparisons_case_test
  SOURCES comparison_case_test.cpp sweep_spec_test.cpp stored_case_test.cpp hydro_grid_test.cpp
  LIBS freecool_comparisons)
freecool_test(comparisons_command_test
  SOURCES compare_command_test.cpp
  LIBS freecool_comparisons)
freecool_test(comparisons_stage_runner_test
  SOURCES stage_runner_test.cpp
  LIBS freecool_comparisons)
freecool_test(comparisons_sweep_signals_test
  SOURCES sweep_signals_test.cpp
  LIBS freecool_comparisons)
freecool_test(comparisons_result_attributes_test
  SOURCES result_attributes_test.cpp
  LIBS freecool_comparisons freecool::petsc freecool::fftw)
freecool_test(comparisons_point_scheduler_test
  SOURCES point_scheduler_test.cpp
  LIBS freecool_comparisons MPI::MPI_CXX)
add_test(NAME PointScheduler.OnTwoRanks
         COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2
                 $<TARGET_FILE:comparisons_point_scheduler_test>)
# OpenMPI keeps allocations until exit; leak reports from it are not ours (as freecool_test).
set_tests_properties(PointScheduler.OnTwoRanks PROPERTIES LABELS comparisons
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
freecool_test(comparisons_reclassification_test
  SOURCES reclassification_test.cpp
  LIBS freecool_comparisons)
freecool_test(comparisons_sweep_cluster_test
  SOURCES sweep_cluster_test.cpp
  LIBS freecool_comparisons)
freecool_test(comparisons_hydro_sweep_test
  SOURCES hydro_sweep_test.cpp
  LIBS freecool_comparisons)
# The validation report (comparisons/report/validation_table.py) on constructed result files,
# with the Python suites' label.
add_test(NAME python_validation_table
         COMMAND ${FREECOOL_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_validation_table.py)
set_tests_properties(python_validation_table PROPERTIES LABELS python TIMEOUT 120
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;FREECOOL_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
# The paper's figures (comparisons/report/paper_figures.py): its reduced series on constructed
# input, with the Python suites' label.
add_test(NAME python_paper_figures
         COMMAND ${FREECOOL_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_paper_figures.py)
set_tests_properties(python_paper_figures PROPERTIES LABELS python TIMEOUT 120
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;FREECOOL_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
