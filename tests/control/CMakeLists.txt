add_executable(control_test
  episode_recording_test.cpp
  episode_test.cpp
  evodyn_mirror_test.cpp
  evodyn_sensor_extensions_test.cpp
  evodyn_test.cpp
  motor_signal_test.cpp
  readings_test.cpp
  sensor_extensions_test.cpp
  symmetry_test.cpp
)
target_link_libraries(control_test PRIVATE strider_control GTest::gtest_main)
target_include_directories(control_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(control_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
