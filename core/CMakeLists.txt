# freecool_core: the case and its validation, kinetic theory, transport coefficients, HDF5
# and the output layer (time series, snapshots, XDMF; MPI for broadcasting a series).
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.hpp @ONLY)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(freecool_core STATIC ${sources})
target_include_directories(freecool_core PUBLIC ${PROJECT_SOURCE_DIR}
                                                ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(freecool_core PUBLIC freecool::hdf5 fmt::fmt MPI::MPI_CXX
                                     PRIVATE tomlplusplus::tomlplusplus)
