# Tests: one GoogleTest binary per library, command-line tests in Python, and the format check.
include(GoogleTest)
find_program(STRIDER_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

add_subdirectory(hash)
add_subdirectory(lgp)
add_subdirectory(sim)
add_subdirectory(control)
add_subdirectory(deme)
add_subdirectory(migration)
add_subdirectory(migration_mpi)
add_subdirectory(io)
add_subdirectory(island)
add_subdirectory(app)
add_subdirectory(cluster)
add_subdirectory(reliability)
add_subdirectory(notebooks)
add_subdirectory(robustness)
add_subdirectory(golden)
add_subdirectory(study)

find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${CLANG_FORMAT})

# The benchmarks must keep running: bench/run --quick produces every figure of
# docs/benchmarks.md at tiny sizes and fails when one is missing. Figures never gate CI.
add_test(NAME bench_run_quick
  COMMAND ${STRIDER_PYTHON} ${PROJECT_SOURCE_DIR}/bench/run --quick --build ${PROJECT_BINARY_DIR}
          --out ${CMAKE_CURRENT_BINARY_DIR}/bench-quick)
set_tests_properties(bench_run_quick PROPERTIES TIMEOUT 600)

# The fuzz targets must keep building and finding nothing: scripts/fuzz.sh builds its
# own clang tree (build/fuzz) and runs each libFuzzer target of tests/fuzz for 12 s.
# The long form (docs/reliability.md) is scripts/fuzz.sh --seconds 120.
add_test(NAME fuzz_smoke
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh --seconds 12 --build ${PROJECT_BINARY_DIR}/fuzz)
set_tests_properties(fuzz_smoke PROPERTIES TIMEOUT 1200)

# The unit tests again, built with AddressSanitizer and UndefinedBehaviorSanitizer in a
# tree of their own (build/sanitize); any report fails. A tree configured by that script
# does not register this test again.
if(NOT STRIDER_SANITIZE_TREE)
  add_test(NAME sanitizers
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/sanitize.sh ${PROJECT_BINARY_DIR}/sanitize)
  set_tests_properties(sanitizers PROPERTIES TIMEOUT 1500)
endif()
