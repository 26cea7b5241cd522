# hydro_bench: cell-updates per second of the PETSc hydro (one update = one full time step of
# one cell: 4 SSP-RK stages + the step's positivity/CFL inspection), 256^2 and 64^3 grids.
add_executable(hydro_bench hydro_bench.cpp)
target_link_libraries(hydro_bench PRIVATE freecool_hydro)
# field_write_bench: write time of one 512^2 snapshot, gathered to rank 0 or collective.
add_executable(field_write_bench field_write_bench.cpp)
target_link_libraries(field_write_bench PRIVATE freecool_hydro)
