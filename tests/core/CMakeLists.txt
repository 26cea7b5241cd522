freecool_test(core_test SOURCES kinetic_test.cpp case_test.cpp h5_test.cpp LIBS freecool_core)
freecool_test(core_geometry_test SOURCES geometry_test.cpp LIBS freecool_core)
freecool_test(core_case_identity_test SOURCES case_identity_test.cpp LIBS freecool_core)
freecool_test(core_time_series_test SOURCES time_series_test.cpp LIBS freecool_core)
find_package(EXPAT REQUIRED)  # parses the XDMF the writer makes (Debian libexpat1-dev)
freecool_test(core_run_lock_test SOURCES run_lock_test.cpp LIBS freecool_core)
freecool_test(core_xdmf_test SOURCES xdmf_test.cpp LIBS freecool_core EXPAT::EXPAT)
freecool_test(core_time_series_broadcast_test SOURCES time_series_broadcast_test.cpp
              LIBS freecool_core)
add_test(NAME TimeSeriesBroadcast.OnTwoRanks
         COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2
                 $<TARGET_FILE:core_time_series_broadcast_test>)
# OpenMPI keeps allocations until exit; leak reports from it are not ours (as freecool_test).
set_tests_properties(TimeSeriesBroadcast.OnTwoRanks PROPERTIES LABELS core
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
freecool_test(core_crc32c_test SOURCES crc32c_test.cpp LIBS freecool_core)
freecool_test(core_h5_collective_test SOURCES h5_collective_test.cpp LIBS freecool_core)
add_test(NAME H5Collective.OnTwoRanks
         COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2
                 $<TARGET_FILE:core_h5_collective_test>)
set_tests_properties(H5Collective.OnTwoRanks PROPERTIES LABELS core
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
freecool_test(core_provenance_test SOURCES provenance_test.cpp
              LIBS freecool_core freecool::petsc freecool::fftw)
