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
# The interpreter, and where the report scripts and the Python package are: installed beside
# the binary, else in the source tree (comparisons/python_environment.hpp).
set_property(SOURCE python_environment.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  FREECOOL_PYTHON="${FREECOOL_PYTHON}"
  FREECOOL_SOURCE_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python"
  FREECOOL_SOURCE_REPORT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/report"
  FREECOOL_INSTALL_BINDIR="${CMAKE_INSTALL_BINDIR}"
  FREECOOL_INSTALL_PYTHONDIR="${FREECOOL_INSTALL_PYTHONDIR}"
  FREECOOL_INSTALL_REPORTDIR="${FREECOOL_INSTALL_REPORTDIR}")
install(FILES report/make_report.py report/phase_diagram.py report/report_common.py report/paper_figures.py
              report/classification_robustness.py report/phase_diagram_table.py
              report/validation_table.py report/validation_knobs.py
              report/shoulder_window_table.py
        DESTINATION ${FREECOOL_INSTALL_REPORTDIR})
