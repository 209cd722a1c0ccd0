# The analysis notebooks: their reading module against real run files.
add_test(NAME notebooks_module
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_strider_runs
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(notebooks_module PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>"
  TIMEOUT 600)
