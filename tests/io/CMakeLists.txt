add_executable(io_test
  config_test.cpp
  hdf5_test.cpp
  trajectory_file_test.cpp
)
target_link_libraries(io_test PRIVATE strider_io GTest::gtest_main)
target_include_directories(io_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Tests read files back with Debian's h5py, as a user's notebook does.
target_compile_definitions(io_test PRIVATE STRIDER_PYTHON="${STRIDER_PYTHON}")
gtest_discover_tests(io_test DISCOVERY_TIMEOUT 60)
