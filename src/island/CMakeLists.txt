# strider_island: the island model at run time (§2.3): each rank's deme and its migration,
# the reports to rank 0 and rank 0's run file, checkpoints, stops and the progress line.
add_library(strider_island
  deme_setup.cpp
  island_report.cpp
  island_run.cpp
  progress.cpp
  run_collector.cpp
  stop_signal.cpp
)
target_include_directories(strider_island PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(strider_island PUBLIC strider_io strider_migration)
