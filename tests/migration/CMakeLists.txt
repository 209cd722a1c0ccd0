add_executable(migration_test
  codec_test.cpp
  deme_placement_test.cpp
  policy_test.cpp
  topology_test.cpp
)
target_link_libraries(migration_test PRIVATE strider_migration strider_hash GTest::gtest_main)
target_include_directories(migration_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(migration_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
