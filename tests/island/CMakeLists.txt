# The island runtime as a unit: reports and rank 0's collector (one process), and whole
# runs of two demes on real MPI ranks (mpirun -np 2).
add_executable(island_test island_report_test.cpp deme_setup_test.cpp)
target_link_libraries(island_test PRIVATE strider_island GTest::gtest_main)
target_include_directories(island_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(island_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_executable(island_mpi_test island_run_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/mpi_gtest_main.cpp)
target_link_libraries(island_mpi_test PRIVATE strider_island strider_hash GTest::gtest)
add_test(NAME island_run_2_ranks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
          $<TARGET_FILE:island_mpi_test>)
set_tests_properties(island_run_2_ranks PROPERTIES
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  TIMEOUT 300 LABELS unit)
