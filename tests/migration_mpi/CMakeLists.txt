# Tests across real MPI ranks: run as mpirun -np 2 (root and two cores need the flags).
add_executable(migration_mpi_test
  drain_test.cpp
  exchange_test.cpp
  harness_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/mpi_gtest_main.cpp
)
target_link_libraries(migration_mpi_test PRIVATE strider_migration GTest::gtest)
add_test(NAME migration_mpi_2_ranks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
          $<TARGET_FILE:migration_mpi_test>)
set_tests_properties(migration_mpi_2_ranks PROPERTIES
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  TIMEOUT 120 LABELS unit)

# A failure on rank 1 alone must fail the mpirun: the same binary, told to fail there.
add_test(NAME migration_mpi_failure_on_rank_1_fails_the_run
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
          $<TARGET_FILE:migration_mpi_test> --gtest_filter=MpiHarness.*)
set_tests_properties(migration_mpi_failure_on_rank_1_fails_the_run PROPERTIES
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;STRIDER_TEST_FAIL_RANK=1"
  WILL_FAIL TRUE TIMEOUT 120)
