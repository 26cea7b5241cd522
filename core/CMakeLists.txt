# freecool_core: the case and its validation, kinetic theory, transport coefficients, HDF5
# and the output layer (time series, snapshots, XDMF, provenance; MPI for broadcasting a
# series and for collective files).

# The git commit of the source tree, and configure again when HEAD (or the branch it names)
# moves, so that result files never name a stale commit.
set(FREECOOL_GIT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --show-toplevel HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} RESULT_VARIABLE git_status
                  OUTPUT_VARIABLE git_output ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REPLACE "\n" ";" git_output "${git_output}")
  list(LENGTH git_output git_lines)
  if(git_status EQUAL 0 AND git_lines EQUAL 2)
    list(GET git_output 0 git_top)
    file(REAL_PATH "${git_top}" git_top)
    file(REAL_PATH "${PROJECT_SOURCE_DIR}" source_top)
    if(git_top STREQUAL source_top)  # not a tree unpacked inside some other repository
      list(GET git_output 1 FREECOOL_GIT_COMMIT)
      execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --symbolic-full-name HEAD
                      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE git_ref
                      ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
      set(git_files)
      foreach(name HEAD packed-refs ${git_ref})
        execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --path-format=absolute
                                --git-path ${name}
                        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE git_file
                        ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
        if(git_file AND EXISTS "${git_file}")
          list(APPEND git_files "${git_file}")
        endif()
      endforeach()
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${git_files})
    endif()
  endif()
endif()

configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.hpp @ONLY)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(freecool_core STATIC ${sources})
target_include_directories(freecool_core PUBLIC ${PROJECT_SOURCE_DIR}
                                                ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(freecool_core PUBLIC freecool::hdf5 fmt::fmt MPI::MPI_CXX
                                     PRIVATE tomlplusplus::tomlplusplus)
# provenance.cpp reads the version macros of the PETSc and SUNDIALS headers (no linking;
# SUNDIALS' are in the compiler's own search path, /usr/include).
set_source_files_properties(provenance.cpp PROPERTIES INCLUDE_DIRECTORIES "${PETSC_INCLUDE_DIRS}")
