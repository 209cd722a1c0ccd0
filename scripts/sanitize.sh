#!/usr/bin/env bash
# Builds the C++ unit tests with AddressSanitizer and UndefinedBehaviorSanitizer in a
# tree of their own and runs them (CTest label "unit"); any report fails the run.
# Usage: sanitize.sh [BUILD_DIR]    (default: build/sanitize)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-"$root/build/sanitize"}
jobs=${STRIDER_JOBS:-$(nproc)}

# -O1 keeps the build and the episodes fast enough; the frame pointer gives whole
# stack traces; no recovery, so that the first report ends the test with an error.
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all"

cmake -S "$root" -B "$build_dir" -G Ninja \
  -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DSTRIDER_BUILD_BENCH=OFF -DSTRIDER_SANITIZE_TREE=ON >/dev/null

# Only the GoogleTest executables (and the writer io_test starts), not strider itself.
targets=(hash_test lgp_test sim_test control_test deme_test io_test run_file_writer migration_test
         migration_mpi_test island_test island_mpi_test golden_test)
cmake --build "$build_dir" -j "$jobs" --target "${targets[@]}"

# Every report is fatal and shows its stack; leaks count too, except those the
# suppressions file lists (libraries Strider links but does not own).
suppressions="$root/tests/sanitizers/lsan.supp"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$suppressions:print_suppressions=0"

# The kill -9 test's delays (20–400 ms) assume an uninstrumented writer: an ASan one
# flushes too few records before its kill for the test's count. Its run-file code runs
# under the sanitizers in the other io tests.
timing="^RunFileTest.WriterKilledAtRandomMomentsLeavesEveryFlushedRecord$"

cd "$build_dir"
ctest -L unit -E "^(migration_mpi|island_run)|$timing" --output-on-failure -j "$jobs"

# The MPI ranks: Open MPI's libraries lack frame pointers and unload their plugins at
# MPI_Finalize, so its leaks show as one-frame stacks in "<unknown module>" that no
# suppression can name. Keeping the plugins loaded and unwinding by DWARF at each
# malloc gives whole stacks, which the suppressions match.
OMPI_MCA_mca_base_component_disable_dlclose=1 PMIX_MCA_mca_base_component_disable_dlclose=1 \
  ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0" \
  ctest -L unit -R "^(migration_mpi|island_run)" --output-on-failure
