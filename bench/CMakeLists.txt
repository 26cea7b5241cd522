# Benchmarks: programs that print throughput and memory figures (events/s, cell-updates/s,
# bytes/particle). Not tests. The reported figures are of the default build (-DFREECOOL_NATIVE=ON).
foreach(module particles stability hydro comparisons)
  add_subdirectory(${module})
endforeach()
