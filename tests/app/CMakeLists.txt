# The strider command line, run as a user runs it.
add_test(NAME cli_program
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_program_cli
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli_program PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>")

add_test(NAME cli_replay
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_replay_cli
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli_replay PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>")

add_test(NAME cli_evolve
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_evolve_cli
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli_evolve PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>")

# Two real ranks under mpirun (as root in CI: Open MPI's flags are set by the test).
add_test(NAME cli_island_2_ranks
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_island_cli
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli_island_2_ranks PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>"
  TIMEOUT 900)

add_test(NAME cli_report
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_report_cli
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli_report PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>")

add_test(NAME cli_export
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_export_cli
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli_export PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>"
  TIMEOUT 900)

add_test(NAME cli_survey
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_survey_cli
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli_survey PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>")

# The gait viewer's page in a headless Chromium (Debian's chromium, from scripts/setup.sh).
add_test(NAME cli_view
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_view_cli
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli_view PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>"
  TIMEOUT 300)
