# Developer tools (not part of the product): checks that a change of the code kept the physics.
add_executable(trajectory_hash trajectory_hash.cpp)
target_link_libraries(trajectory_hash PRIVATE freecool_particles fmt::fmt)
