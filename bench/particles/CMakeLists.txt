# Event-driven engine throughput: events/s, collisions/s, bytes/particle.
add_executable(bench_particles bench_particles.cpp)
target_link_libraries(bench_particles PRIVATE freecool_particles fmt::fmt)
