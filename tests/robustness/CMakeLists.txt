# Numerical robustness: random programs under random valid configs, both modes, and the
# run files of tiny random runs, must hold nothing but finite numbers.
add_executable(random_episodes random_episodes.cpp)
target_link_libraries(random_episodes PRIVATE strider_control strider_io)

# The short form: 6,000 episodes, half in each mode (about 15 s of CPU, 30–60 s on a
# shared core); docs/reliability.md has the long one.
add_test(NAME robustness_random_episodes
  COMMAND random_episodes --episodes 6000 --seed 1 --mode both)
set_tests_properties(robustness_random_episodes PROPERTIES TIMEOUT 300)

add_test(NAME robustness_run_files
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_run_files_finite
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(robustness_run_files PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>"
  TIMEOUT 600)
