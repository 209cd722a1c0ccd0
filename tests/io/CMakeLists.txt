add_executable(io_test
  checkpoint_test.cpp
  config_test.cpp
  hdf5_test.cpp
  run_file_test.cpp
  run_lock_test.cpp
  trajectory_file_test.cpp
)
target_link_libraries(io_test PRIVATE strider_io strider_hash GTest::gtest_main)
target_include_directories(io_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Tests read files back with Debian's h5py, as a user's notebook does.
target_compile_definitions(io_test PRIVATE STRIDER_PYTHON="${STRIDER_PYTHON}")
gtest_discover_tests(io_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# A writer that appends and flushes run-file records until it is killed (kill -9 test).
add_executable(run_file_writer run_file_writer.cpp)
target_link_libraries(run_file_writer PRIVATE strider_io)
target_compile_definitions(io_test PRIVATE STRIDER_RUN_FILE_WRITER="$<TARGET_FILE:run_file_writer>")
add_dependencies(io_test run_file_writer)
