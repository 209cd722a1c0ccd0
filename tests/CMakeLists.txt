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
add_subdirectory(robustness)

find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${CLANG_FORMAT})

# The benchmarks must keep running: bench/run --quick produces every figure of
# docs/benchmarks.md at tiny sizes and fails when one is missing. Figures never gate CI.
add_test(NAME bench_run_quick
  COMMAND ${STRIDER_PYTHON} ${PROJECT_SOURCE_DIR}/bench/run --quick --build ${PROJECT_BINARY_DIR}
          --out ${CMAKE_CURRENT_BINARY_DIR}/bench-quick)
set_tests_properties(bench_run_quick PROPERTIES TIMEOUT 600)

# The unit tests again, built with AddressSanitizer and UndefinedBehaviorSanitizer in a
# tree of their own (build/sanitize); any report fails. A tree configured by that script
# does not register this test again.
if(NOT STRIDER_SANITIZE_TREE)
  add_test(NAME sanitizers
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/sanitize.sh ${PROJECT_BINARY_DIR}/sanitize)
  set_tests_properties(sanitizers PROPERTIES TIMEOUT 1500)
endif()
