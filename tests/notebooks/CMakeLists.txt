# The analysis notebooks: their reading module against real run files, and every
# notebook executed headless on a real two-rank run and a tiny sweep.
add_test(NAME notebooks_module
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_strider_runs
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(notebooks_module PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>"
  TIMEOUT 600)

add_test(NAME notebooks_execute
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_notebooks
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(notebooks_execute PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>"
  TIMEOUT 900)
