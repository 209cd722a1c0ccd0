# The cluster scripts (cluster/): syntax, the Table 4 sweep's tasks, one task run for real.
add_test(NAME cluster_scripts
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_cluster_scripts
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cluster_scripts PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>")

# The same scripts under a real Slurm: a one-node cluster (slurmctld, slurmd, munged)
# that the test starts in a temporary folder and stops after.
add_test(NAME cluster_real_slurm
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_real_slurm
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cluster_real_slurm PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>"
  TIMEOUT 900)
