# strider_sim: ODE worlds, robot models, sensors, energy, termination, fitness (no LGP).
add_library(strider_sim
  balance.cpp
  biped14.cpp
  build_model.cpp
  energy.cpp
  evodyn_termination.cpp
  fitness.cpp
  human_body.cpp
  humanoid26.cpp
  model_builder.cpp
  robot.cpp
  sensors.cpp
  start_pose.cpp
  state_hash.cpp
  torso_support.cpp
  world.cpp
  world_config.cpp
)
target_include_directories(strider_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strider_sim PUBLIC PkgConfig::ODE Eigen3::Eigen PRIVATE strider_hash)
