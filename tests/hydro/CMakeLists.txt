# Tests of the PETSc hydrodynamics (hydro/): the face physics and its row kernels, the initial
# state, the right-hand side of uniform states, the checkpoint, the result file, the sampling clock;
# homogeneous cooling against the mean-field ODE and closed forms, conservation and the energy
# budget, grid convergence, linear mode rates against stability/, MPI = serial, the clustering
# case, the `freecool hydro` command (bad input, resume; the "auto" grid, the Knudsen number,
# unknown PETSc options, the progress line); RKL2 super-time-stepping; cold supersonic flow;
# collective I/O and resume across rank counts; the density-singularity stop.
set(hydro_tests equations face_kernel initial_state right_hand_side super_time_stepping cold_flow checkpoint
                results sample_clock cooling conservation convergence modes clustering command
                command_grid parallel_io density_singularity)
foreach(test ${hydro_tests})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${test}_test.cpp)
    freecool_test(hydro_${test}_test SOURCES ${test}_test.cpp
                  LIBS freecool_hydro freecool_stability)
  endif()
endforeach()

# A full disk for the command test without mounting one (support/fail_writes_preload.c).
if(TARGET hydro_command_test)
  add_dependencies(hydro_command_test freecool_fail_writes)
  target_compile_definitions(hydro_command_test PRIVATE
    FREECOOL_FAIL_WRITES_LIBRARY="$<TARGET_FILE:freecool_fail_writes>")
endif()
