# strider_hash: the one FNV-1a hash of checksums, cache keys and state hashes (header only,
# no dependencies), below every library that hashes.
add_library(strider_hash INTERFACE)
target_include_directories(strider_hash INTERFACE ${PROJECT_SOURCE_DIR}/src)
