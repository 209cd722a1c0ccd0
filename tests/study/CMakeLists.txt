# Study tools under study/: the open-loop probe of EvoDyn mode (docs/results.md, screen
# E25) on real strider replay episodes.
add_test(NAME study_open_loop_probe
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_open_loop_probe
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(study_open_loop_probe PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>"
  TIMEOUT 600)
