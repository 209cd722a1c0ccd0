# strider_io: configuration (TOML), HDF5 files (trajectories, later run files and checkpoints).
add_library(strider_io
  build_info.cpp
  checkpoint.cpp
  config.cpp
  config_keys.cpp
  hdf5.cpp
  run_file.cpp
  run_lock.cpp
  trajectory_file.cpp
)
target_include_directories(strider_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(strider_io SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(strider_io PUBLIC strider_serialization ${HDF5_C_LIBRARIES}
  tomlplusplus::tomlplusplus PRIVATE strider_hash)
target_compile_definitions(strider_io PRIVATE STRIDER_VERSION="${PROJECT_VERSION}")
# The commit changes with every commit: only the file that reports it is built again.
set_source_files_properties(build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "STRIDER_GIT_HASH=\"${STRIDER_GIT_HASH}\";STRIDER_ODE_VERSION=\"${ODE_VERSION}\"")
