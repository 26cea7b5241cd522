# freecool_comparisons: coarse-graining, clustering analysis (FFTW), classification,
# side-by-side runner, sweeps, reports. Drives particles and hydro as child processes
# (stage_runner.hpp), so it links neither.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(freecool_comparisons STATIC ${sources})
# Headers use core/ only; stability (linear theory, lines), FFTW, MPI (sweep) and toml++
# stay inside the sources.
target_link_libraries(freecool_comparisons PUBLIC freecool_core
                      PRIVATE freecool_stability freecool::fftw MPI::MPI_CXX
                              tomlplusplus::tomlplusplus)
# The report scripts run from the source tree (override with $FREECOOL_REPORT_DIR).
target_compile_definitions(freecool_comparisons PRIVATE
  FREECOOL_REPORT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/report")
