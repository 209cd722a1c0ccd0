add_executable(deme_test
  contestant_order_test.cpp
  elite_choice_test.cpp
  prefix_reuse_test.cpp
  steady_state_deme_test.cpp
  support_annealing_test.cpp
  evaluation_cache_test.cpp
  generational_deme_test.cpp
  individual_test.cpp
  novelty_test.cpp
  real_variation_test.cpp
  robust_evaluator_test.cpp
  statistics_test.cpp
)
target_link_libraries(deme_test PRIVATE strider_deme strider_hash GTest::gtest_main)
target_include_directories(deme_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(deme_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
