# freecool_hydro: PETSc finite-volume granular hydrodynamics (never includes particle code).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(freecool_hydro STATIC ${sources})
target_link_libraries(freecool_hydro PUBLIC freecool_core freecool::petsc)
# The row kernels vectorise only where sqrt need not set errno and the branches of the contact
# value may be evaluated speculatively; neither option changes a computed value.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/face_kernel.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/right_hand_side.cpp
                            PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
