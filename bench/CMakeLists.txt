# Benchmarks (Google Benchmark); figures and the commands behind them in docs/benchmarks.md.
add_executable(vrm_bench vrm_bench.cpp)
target_link_libraries(vrm_bench PRIVATE strider_lgp benchmark::benchmark)

# The island model's costs: one migrant through the codec and MPI, one run-file record.
add_executable(migration_bench migration_bench.cpp)
target_link_libraries(migration_bench PRIVATE strider_migration)
add_executable(run_file_bench run_file_bench.cpp)
target_link_libraries(run_file_bench PRIVATE strider_io)
# Rank 0 under a modelled load of many demes: the real collector, fed their reports.
add_executable(collector_bench collector_bench.cpp)
target_link_libraries(collector_bench PRIVATE strider_island)

# pagmo2 as a peer (Debian's libpagmo-dev): only the benchmark links it, never the core.
find_package(Pagmo QUIET)
if(Pagmo_FOUND)
  add_executable(pagmo_peer pagmo_peer.cpp)
  target_link_libraries(pagmo_peer PRIVATE strider_io Pagmo::pagmo)
else()
  message(STATUS "pagmo2 not found: bench/pagmo_peer is not built (apt-get install libpagmo-dev)")
endif()
