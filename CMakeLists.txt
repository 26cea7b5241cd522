# freecool — freely cooling granular gases: event-driven particles, PETSc hydrodynamics,
# SUNDIALS theory, and the comparisons between them. See README.md and ARCHITECTURE.md.
cmake_minimum_required(VERSION 3.22)
project(freecool VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FREECOOL_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(FREECOOL_NATIVE "Build with -O3 -march=native for the building machine; OFF for a portable binary" ON)
option(FREECOOL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FREECOOL_BUILD_BENCH "Build the benchmarks in bench/" ON)

if(FREECOOL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FREECOOL_NATIVE)
  # No fused multiply-adds where the machine has them: results round as in a portable build.
  add_compile_options(-O3 -march=native -ffp-contract=off)
endif()
add_compile_options(-Wall -Wextra)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FreecoolDependencies)
include(FreecoolPython)

add_subdirectory(core)
add_subdirectory(stability)
add_subdirectory(particles)
add_subdirectory(hydro)
add_subdirectory(comparisons)
add_subdirectory(apps)
add_subdirectory(python)
if(FREECOOL_BUILD_BENCH)
  add_subdirectory(bench)
  add_subdirectory(tools)
endif()
if(FREECOOL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# `cmake --install build --prefix PREFIX`: bin/freecool, the report scripts in
# share/freecool/report (apps/, comparisons/), the Python package (python/), and these
# documents (the README's links to docs/ hold in share/doc/freecool).
install(FILES README.md CITATION.cff LICENSE CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.md")
