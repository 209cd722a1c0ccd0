# Benchmarks (Google Benchmark); figures and the commands behind them in docs/benchmarks.md.
add_executable(vrm_bench vrm_bench.cpp)
target_link_libraries(vrm_bench PRIVATE strider_lgp benchmark::benchmark)
