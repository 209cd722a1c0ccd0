# strider_migration: the island model's parts: topology, migrant selection and
# replacement policies, the migrant codec (and, with MPI, the transport).
add_library(strider_migration
  addressed_bytes.cpp
  byte_channel.cpp
  codec.cpp
  deme_placement.cpp
  drain.cpp
  epoch_exchange.cpp
  mpi_check.cpp
  mpi_session.cpp
  rank_agreement.cpp
  replacement_policy.cpp
  selection_policy.cpp
  topology.cpp
)
target_include_directories(strider_migration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strider_migration PUBLIC strider_serialization MPI::MPI_C
  PRIVATE strider_hash)
# The C API only: Open MPI's mpi.h otherwise pulls in its removed C++ bindings.
target_compile_definitions(strider_migration PUBLIC OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
