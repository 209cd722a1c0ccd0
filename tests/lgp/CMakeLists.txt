add_executable(lgp_test
  c_export_test.cpp
  effective_differential_test.cpp
  effective_test.cpp
  listing_test.cpp
  random_test.cpp
  register_layout_test.cpp
  text_format_test.cpp
  validate_test.cpp
  variation_test.cpp
  vrm_test.cpp
)
target_link_libraries(lgp_test PRIVATE strider_lgp GTest::gtest_main ${CMAKE_DL_LIBS})
# The C export test compiles exported programs with the machine's C compiler.
target_compile_definitions(lgp_test PRIVATE STRIDER_C_COMPILER="${CMAKE_C_COMPILER}")
gtest_discover_tests(lgp_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
target_include_directories(lgp_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
