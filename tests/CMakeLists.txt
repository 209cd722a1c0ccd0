# Tests: one GoogleTest binary per library, command-line tests in Python, and the format check.
include(GoogleTest)
find_program(STRIDER_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

add_subdirectory(lgp)
add_subdirectory(sim)
add_subdirectory(control)
add_subdirectory(deme)
add_subdirectory(migration)
add_subdirectory(migration_mpi)
add_subdirectory(io)
add_subdirectory(app)
add_subdirectory(cluster)
add_subdirectory(notebooks)

find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${CLANG_FORMAT})

# The benchmarks must keep running; their figures come from bench/, not from here.
if(TARGET vrm_bench)
  add_test(NAME bench_vrm_smoke COMMAND vrm_bench --benchmark_min_time=0.001)
endif()
