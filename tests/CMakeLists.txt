# GoogleTest suites, one folder per module. freecool_test(name SOURCES ... LIBS ...) builds
# one test program and registers its tests with CTest (label = the folder).
include(GoogleTest)
function(freecool_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})  # support/
  target_compile_definitions(${name} PRIVATE
    FREECOOL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FREECOOL_EXECUTABLE="$<TARGET_FILE:freecool>")
  add_dependencies(${name} freecool)
  get_filename_component(label ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  # OpenMPI keeps allocations until exit; leak reports from it are not ours.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS ${label}
               ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endfunction()

# A full disk without mounting one, for the tests of failed writes (LD_PRELOAD).
add_library(freecool_fail_writes MODULE support/fail_writes_preload.c)
target_link_libraries(freecool_fail_writes PRIVATE ${CMAKE_DL_LIBS})

foreach(module core cli stability particles hydro comparisons)
  add_subdirectory(${module})
endforeach()
add_subdirectory(python)  # pytest suites of the Python package
