# Finds every third-party package freecool builds on (all from Debian 12) and makes one
# imported target per package. A missing package stops configuration with the name of the
# Debian package that provides it (scripts/setup.sh installs them all).
include_guard(GLOBAL)
find_package(PkgConfig QUIET)

function(freecool_require found what debian_package)
  if(NOT ${found})
    message(FATAL_ERROR
      "freecool needs ${what}, which was not found.\n"
      "Install it with:  apt-get install ${debian_package}\n"
      "(or run scripts/setup.sh, which installs everything freecool needs).")
  endif()
endfunction()

if(NOT PKG_CONFIG_FOUND)
  message(FATAL_ERROR "freecool needs pkg-config. Install it with:  apt-get install pkg-config")
endif()

# MPI (OpenMPI): hydro runs and sweeps are MPI-parallel; parallel HDF5 needs it too.
find_package(MPI COMPONENTS C CXX QUIET)
freecool_require(MPI_FOUND "MPI (OpenMPI)" "libopenmpi-dev openmpi-bin")

# HDF5, the parallel (OpenMPI) build of the C library and its high-level library (dimension
# scales).
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 COMPONENTS C HL QUIET)
freecool_require(HDF5_FOUND "HDF5 (parallel C library)" "libhdf5-openmpi-dev")
if(NOT HDF5_IS_PARALLEL)
  message(WARNING "the HDF5 found is not the parallel build; install libhdf5-openmpi-dev")
endif()
add_library(freecool_hdf5 INTERFACE)
target_include_directories(freecool_hdf5 SYSTEM INTERFACE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(freecool_hdf5 INTERFACE ${HDF5_C_HL_LIBRARIES} ${HDF5_HL_LIBRARIES}
                                            ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES} MPI::MPI_C)
target_compile_definitions(freecool_hdf5 INTERFACE ${HDF5_DEFINITIONS} ${HDF5_C_DEFINITIONS})
add_library(freecool::hdf5 ALIAS freecool_hdf5)

# SUNDIALS 6.4: CVODE (mean-field ODE, mode growth), KINSOL (roots), ARKODE.
find_package(SUNDIALS 6 CONFIG QUIET)
freecool_require(SUNDIALS_FOUND "SUNDIALS >= 6 (CVODE, KINSOL, ARKODE)" "libsundials-dev")
add_library(freecool_sundials INTERFACE)
target_link_libraries(freecool_sundials INTERFACE
  SUNDIALS::cvode_shared SUNDIALS::kinsol_shared SUNDIALS::arkode_shared
  SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
add_library(freecool::sundials ALIAS freecool_sundials)

# PETSc 3.18 (real scalars), through pkg-config.
pkg_check_modules(PETSC QUIET IMPORTED_TARGET PETSc)
freecool_require(PETSC_FOUND "PETSc (real scalars)" "libpetsc-real-dev")
add_library(freecool_petsc INTERFACE)
target_link_libraries(freecool_petsc INTERFACE PkgConfig::PETSC MPI::MPI_C)
add_library(freecool::petsc ALIAS freecool_petsc)

# FFTW3 (structure factors, mode amplitudes).
pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
freecool_require(FFTW3_FOUND "FFTW3" "libfftw3-dev")
add_library(freecool_fftw INTERFACE)
target_link_libraries(freecool_fftw INTERFACE PkgConfig::FFTW3)
add_library(freecool::fftw ALIAS freecool_fftw)

find_package(Eigen3 3.3 CONFIG QUIET)
freecool_require(Eigen3_FOUND "Eigen3" "libeigen3-dev")

find_package(tomlplusplus 3 CONFIG QUIET)
freecool_require(tomlplusplus_FOUND "toml++ (TOML parser)" "libtomlplusplus-dev")

find_package(CLI11 CONFIG QUIET)
freecool_require(CLI11_FOUND "CLI11 (command-line parser)" "libcli11-dev")

find_package(fmt CONFIG QUIET)
freecool_require(fmt_FOUND "{fmt} (formatting)" "libfmt-dev")

if(FREECOOL_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  freecool_require(GTest_FOUND "GoogleTest" "libgtest-dev")
endif()
