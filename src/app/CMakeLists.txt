# The strider executable and its subcommands.
add_executable(strider
  bench_command.cpp
  build_info.cpp
  config_command.cpp
  config_options.cpp
  episode_report.cpp
  episode_setup.cpp
  evolve_command.cpp
  export_command.cpp
  island_report.cpp
  island_run.cpp
  json.cpp
  main.cpp
  progress.cpp
  program_command.cpp
  real_lines.cpp
  replay_command.cpp
  report_command.cpp
  run_champion.cpp
  run_collector.cpp
  register_assignment.cpp
  register_dump.cpp
  stop_signal.cpp
  survey_command.cpp
  sweep_table.cpp
)
target_link_libraries(strider PRIVATE strider_io strider_migration CLI11::CLI11)
target_compile_definitions(strider PRIVATE STRIDER_VERSION="${PROJECT_VERSION}"
  STRIDER_GIT_HASH="${STRIDER_GIT_HASH}" STRIDER_ODE_VERSION="${ODE_VERSION}")
