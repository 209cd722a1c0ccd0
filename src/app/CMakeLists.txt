# The strider executable and its subcommands.
add_executable(strider
  bench_command.cpp
  episode_report.cpp
  episode_setup.cpp
  json.cpp
  main.cpp
  program_command.cpp
  replay_command.cpp
  register_assignment.cpp
  register_dump.cpp
)
target_link_libraries(strider PRIVATE strider_io CLI11::CLI11)
target_compile_definitions(strider PRIVATE STRIDER_VERSION="${PROJECT_VERSION}")
