# The strider executable and its subcommands.

# The gait viewer's page and script (src/app/viewer/), compiled into strider as strings;
# cmake configures again when they change.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS viewer/viewer.html viewer/viewer.js)
file(READ viewer/viewer.html STRIDER_VIEWER_HTML)
file(READ viewer/viewer.js STRIDER_VIEWER_JS)
configure_file(viewer/viewer_assets.cpp.in viewer_assets.cpp @ONLY)

add_executable(strider
  bench_command.cpp
  build_info.cpp
  champion_replay.cpp
  config_command.cpp
  config_options.cpp
  deme_setup.cpp
  episode_report.cpp
  episode_setup.cpp
  evolve_command.cpp
  export_command.cpp
  island_report.cpp
  island_run.cpp
  json.cpp
  main.cpp
  prefix_reuse_bench.cpp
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
  view_command.cpp
  viewer_page.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
)
target_link_libraries(strider PRIVATE strider_io strider_migration CLI11::CLI11)
target_compile_definitions(strider PRIVATE STRIDER_VERSION="${PROJECT_VERSION}"
  STRIDER_GIT_HASH="${STRIDER_GIT_HASH}" STRIDER_ODE_VERSION="${ODE_VERSION}")
