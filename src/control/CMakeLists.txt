# strider_control: the paper's control loops between LGP programs and simulated robots.
add_library(strider_control
  episode.cpp
  episode_loop.cpp
  episode_recording.cpp
  evodyn_controller.cpp
  evodyn_episode.cpp
  evodyn_genome.cpp
  evodyn_mirror.cpp
  ode_controller.cpp
  sagittal_mirror.cpp
)
target_include_directories(strider_control PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(strider_control PUBLIC strider_lgp strider_sim)
