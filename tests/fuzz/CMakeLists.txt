# libFuzzer targets (STRIDER_FUZZ, clang only): one per reader of outside input, each
# asserting the code's own invariants. scripts/fuzz.sh builds and runs them.
set(STRIDER_FUZZ_TARGETS program_text_fuzz migrant_codec_fuzz checkpoint_fuzz config_fuzz)

add_executable(program_text_fuzz program_text_fuzz.cpp)
target_link_libraries(program_text_fuzz PRIVATE strider_lgp)

add_executable(migrant_codec_fuzz migrant_codec_fuzz.cpp)
target_link_libraries(migrant_codec_fuzz PRIVATE strider_migration strider_hash)

add_executable(checkpoint_fuzz checkpoint_fuzz.cpp)
target_link_libraries(checkpoint_fuzz PRIVATE strider_io strider_hash)

add_executable(config_fuzz config_fuzz.cpp)
target_link_libraries(config_fuzz PRIVATE strider_io)

foreach(target IN LISTS STRIDER_FUZZ_TARGETS)
  # libFuzzer's main and the sanitizers' runtimes are linked only here.
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

# What scripts/fuzz.sh builds: the targets and the libraries they need, nothing else.
add_custom_target(fuzz_targets DEPENDS ${STRIDER_FUZZ_TARGETS})

# Writes the migrant target's seeds (real encoded messages); not part of fuzz_targets.
add_executable(write_migrant_seeds write_migrant_seeds.cpp)
target_link_libraries(write_migrant_seeds PRIVATE strider_migration)
target_link_options(write_migrant_seeds PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
