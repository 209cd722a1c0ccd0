# The strider executable and its subcommands.

# The gait viewer's page and script (src/app/viewer/), compiled into strider as strings;
# cmake configures again when they change.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS viewer/viewer.html viewer/viewer.js)
file(READ viewer/viewer.html STRIDER_VIEWER_HTML)
file(READ viewer/viewer.js STRIDER_VIEWER_JS)
configure_file(viewer/viewer_assets.cpp.in viewer_assets.cpp @ONLY)

add_executable(strider
  bench_command.cpp
  champion_replay.cpp
  config_command.cpp
  config_options.cpp
  episode_report.cpp
  episode_setup.cpp
  evolve_command.cpp
  export_command.cpp
  json.cpp
  perturbations.cpp
  main.cpp
  prefix_reuse_bench.cpp
  program_command.cpp
  real_lines.cpp
  replay_command.cpp
  report_command.cpp
  run_champion.cpp
  register_assignment.cpp
  register_dump.cpp
  survey_command.cpp
  sweep_table.cpp
  view_command.cpp
  viewer_page.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
)
target_link_libraries(strider PRIVATE strider_island CLI11::CLI11)
target_compile_definitions(strider PRIVATE STRIDER_VERSION="${PROJECT_VERSION}")
