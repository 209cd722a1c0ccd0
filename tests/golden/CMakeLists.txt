add_executable(golden_test
  golden_test.cpp
)
target_link_libraries(golden_test PRIVATE strider_io strider_hash GTest::gtest_main)
target_include_directories(golden_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(golden_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
