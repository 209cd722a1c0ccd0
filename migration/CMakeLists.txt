# strider_migration: the island model's parts: topology, migrant selection and
# replacement policies, the migrant codec (and, with MPI, the transport).
add_library(strider_migration
  codec.cpp
  replacement_policy.cpp
  selection_policy.cpp
  topology.cpp
)
target_include_directories(strider_migration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strider_migration PUBLIC strider_deme Boost::serialization)
