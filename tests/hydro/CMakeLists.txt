# Tests of the PETSc hydrodynamics (hydro/): the face physics, the initial state, the
# right-hand side of uniform states, the checkpoint, the result file, the sampling clock;
# homogeneous cooling against the mean-field ODE and closed forms, conservation and the energy
# budget, grid convergence, linear mode rates against stability/, MPI = serial, the clustering
# case, the `freecool hydro` command (bad input, resume).
set(hydro_tests equations initial_state right_hand_side checkpoint results sample_clock cooling
                conservation convergence modes clustering command)
foreach(test ${hydro_tests})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${test}_test.cpp)
    freecool_test(hydro_${test}_test SOURCES ${test}_test.cpp
                  LIBS freecool_hydro freecool_stability)
  endif()
endforeach()
