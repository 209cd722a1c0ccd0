add_executable(hash_test
  fnv1a_test.cpp
)
target_link_libraries(hash_test PRIVATE strider_hash GTest::gtest_main)
gtest_discover_tests(hash_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
