# The cluster scripts (cluster/): syntax, the Table 4 sweep's tasks, one task run for real.
add_test(NAME cluster_scripts
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_cluster_scripts
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cluster_scripts PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>")
