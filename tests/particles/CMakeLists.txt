# Tests of the event-driven engine: two-body events, equilibrium physics against Henderson /
# Carnahan-Starling / Enskog / B2, conservation laws, homogeneous cooling, runs and the CLI;
# and the engine's mechanisms on their own: the vector prediction against predict_pair, the
# calendar queue against a sorted reference, the cell grid against brute force, renumbering,
# the lattice start against its pair distances;
# inelastic collapse of three disks and the TC model against an exact 1D reference.
freecool_test(particles_pair_events_test SOURCES pair_events_test.cpp LIBS freecool_particles)
freecool_test(particles_equilibrium_test SOURCES equilibrium_test.cpp LIBS freecool_particles)
freecool_test(particles_cooling_test SOURCES cooling_test.cpp LIBS freecool_particles freecool_stability)
freecool_test(particles_run_test SOURCES run_test.cpp LIBS freecool_particles)
freecool_test(particles_neighbour_lists_test SOURCES neighbour_lists_test.cpp LIBS freecool_particles)
freecool_test(particles_pair_events_vector_test SOURCES pair_events_vector_test.cpp LIBS freecool_particles)
# The vector and scalar predictions must round alike (as in the engine).
target_compile_options(particles_pair_events_vector_test PRIVATE -ffp-contract=off)
freecool_test(particles_calendar_queue_test SOURCES calendar_queue_test.cpp LIBS freecool_particles)
freecool_test(particles_preparation_test SOURCES preparation_test.cpp LIBS freecool_particles)
freecool_test(particles_cell_grid_test SOURCES cell_grid_test.cpp LIBS freecool_particles)
freecool_test(particles_pair_lists_test SOURCES pair_lists_test.cpp LIBS freecool_particles)
freecool_test(particles_renumbering_test SOURCES renumbering_test.cpp LIBS freecool_particles)
freecool_test(particles_checkpoint_integrity_test SOURCES checkpoint_integrity_test.cpp LIBS freecool_particles)
freecool_test(particles_engine_tuning_limits_test SOURCES engine_tuning_limits_test.cpp LIBS freecool_particles)
freecool_test(particles_run_stops_test SOURCES run_stops_test.cpp LIBS freecool_particles)
freecool_test(particles_collapse_test SOURCES collapse_test.cpp LIBS freecool_particles)
freecool_test(particles_collapse_models_test SOURCES collapse_models_test.cpp LIBS freecool_particles)
freecool_test(particles_collapse_convergence_test SOURCES collapse_convergence_test.cpp LIBS freecool_particles)
freecool_test(particles_full_disk_test SOURCES full_disk_test.cpp)
add_dependencies(particles_full_disk_test freecool_fail_writes)
target_compile_definitions(particles_full_disk_test PRIVATE
  FREECOOL_FAIL_WRITES_LIBRARY="$<TARGET_FILE:freecool_fail_writes>")
freecool_test(particles_run_needs_test SOURCES run_needs_test.cpp LIBS freecool_particles)
freecool_test(particles_image_counts_test SOURCES image_counts_test.cpp LIBS freecool_particles)
