# Event-driven engine throughput: events/s, collisions/s, bytes/particle (issue 3 table).
add_executable(bench_particles bench_particles.cpp)
target_link_libraries(bench_particles PRIVATE freecool_particles fmt::fmt)
# The machine's random-access latency and throughput ceilings (what bounds the engine at large N).
add_executable(bench_memory bench_memory.cpp)
target_link_libraries(bench_memory PRIVATE fmt::fmt)
