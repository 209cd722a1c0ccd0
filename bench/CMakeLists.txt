# Benchmarks (Google Benchmark); figures and the commands behind them in docs/benchmarks.md.
add_executable(vrm_bench vrm_bench.cpp)
target_link_libraries(vrm_bench PRIVATE strider_lgp benchmark::benchmark)

# The island model's costs: one migrant through the codec and MPI, one run-file record.
add_executable(migration_bench migration_bench.cpp)
target_link_libraries(migration_bench PRIVATE strider_migration)
add_executable(run_file_bench run_file_bench.cpp)
target_link_libraries(run_file_bench PRIVATE strider_io)
