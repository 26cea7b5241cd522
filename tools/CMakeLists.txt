# Developer tools (not part of the product): checks that a change of the code kept the physics,
# and measurements for choosing the engine's design.
add_executable(trajectory_hash trajectory_hash.cpp)
target_link_libraries(trajectory_hash PRIVATE freecool_particles fmt::fmt)

# The machine's random-access latency and throughput ceilings (what bounds the engine at large N).
add_executable(bench_memory bench_memory.cpp)
target_link_libraries(bench_memory PRIVATE fmt::fmt)

# ab_engine: this tree's engine against the engine of git revision FREECOOL_AB_REVISION in one
# process (see ab_engine.cpp). That revision's particles/ and core/ are exported into the build
# tree at configure time, and its engine sources are compiled with this build's flags under the
# namespace fcold (-Dfreecool=fcold), behind the C interface of ab_old_engine.cpp.
set(FREECOOL_AB_REVISION "" CACHE STRING
    "git revision whose engine tools/ab_engine runs against this tree's (empty: not built)")
if(FREECOOL_AB_REVISION)
  set(ab_old ${CMAKE_CURRENT_BINARY_DIR}/ab_old)
  file(REMOVE_RECURSE ${ab_old})
  file(MAKE_DIRECTORY ${ab_old})
  execute_process(
    COMMAND git -C ${PROJECT_SOURCE_DIR} archive --format=tar ${FREECOOL_AB_REVISION} particles core
    COMMAND tar -x -C ${ab_old}
    RESULT_VARIABLE ab_export)
  if(NOT ab_export EQUAL 0)
    message(FATAL_ERROR "FREECOOL_AB_REVISION=${FREECOOL_AB_REVISION}: git archive failed")
  endif()
  # The engine alone: the run and preparation layers need the old core, which is not built.
  file(GLOB ab_old_sources ${ab_old}/particles/*.cpp)
  list(FILTER ab_old_sources EXCLUDE REGEX "/(run|preparation)\\.cpp$")
  add_library(freecool_ab_old_engine STATIC ${ab_old_sources} ab_old_engine.cpp)
  target_include_directories(freecool_ab_old_engine BEFORE PRIVATE ${ab_old})
  target_compile_definitions(freecool_ab_old_engine PRIVATE freecool=fcold)
  target_compile_options(freecool_ab_old_engine PRIVATE -ffp-contract=off)  # as the engine's
  target_link_libraries(freecool_ab_old_engine PRIVATE fmt::fmt)
  add_executable(ab_engine ab_engine.cpp)
  target_link_libraries(ab_engine PRIVATE freecool_particles freecool_ab_old_engine fmt::fmt)
endif()

# Where the events of a clustering run go (docs/collapse.md).
add_executable(collapse_probe collapse_probe.cpp)
target_link_libraries(collapse_probe PRIVATE freecool_particles freecool_comparisons fmt::fmt)
