add_executable(sim_test
  balance_test.cpp
  biped14_test.cpp
  energy_test.cpp
  evodyn_termination_test.cpp
  fitness_test.cpp
  foot_lifts_test.cpp
  humanoid26_test.cpp
  sensors_test.cpp
  start_pose_test.cpp
  torso_support_test.cpp
  world_test.cpp
)
target_link_libraries(sim_test PRIVATE strider_sim GTest::gtest_main)
target_include_directories(sim_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(sim_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
