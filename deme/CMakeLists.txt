# strider_deme: one deme's evolutionary algorithm (population, steady-state and generational
# replacement, real chromosome, cache, state).
add_library(strider_deme
  steady_state_deme.cpp
  contestant_order.cpp
  deme_core.cpp
  evaluation_cache.cpp
  evaluator.cpp
  elite_choice.cpp
  generational_deme.cpp
  individual.cpp
  novelty.cpp
  real_variation.cpp
  robust_evaluator.cpp
  statistics.cpp
)
target_include_directories(strider_deme PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strider_deme PUBLIC strider_control PRIVATE strider_hash)
