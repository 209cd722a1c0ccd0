#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang and the sanitizers, then runs each
# for N seconds on a writable copy of its corpus; fails on any crash, timeout or leak.
# Usage: scripts/fuzz.sh [--seconds N] [--build DIR]   (defaults: 12 s per target, build/fuzz)
# A failing input is kept in DIR/artifacts/ and named on stderr; the checked-in corpus
# (tests/fuzz/corpus/) is never written.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=12
build_dir="$root/build/fuzz"
while (($#)); do
  case "$1" in
    --seconds) seconds=${2:?--seconds needs a number}; shift 2 ;;
    --build) build_dir=${2:?--build needs a folder}; shift 2 ;;
    -h | --help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "fuzz.sh: unknown argument '$1' (usage: scripts/fuzz.sh [--seconds N] [--build DIR])" >&2; exit 2 ;;
  esac
done
if ! [[ $seconds =~ ^[1-9][0-9]*$ ]]; then
  echo "fuzz.sh: --seconds $seconds is not a whole number of seconds above 0" >&2
  exit 2
fi

targets=(program_text_fuzz migrant_codec_fuzz checkpoint_fuzz config_fuzz)

# The fuzz tree: clang, sanitizers on every library, asserts on, no tests or benchmarks.
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Fuzz \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DSTRIDER_FUZZ=ON \
  -DSTRIDER_BUILD_TESTS=OFF -DSTRIDER_BUILD_BENCH=OFF >/dev/null
cmake --build "$build_dir" --target fuzz_targets -j "$(nproc)"

# Leaks are failures too; ODE, MPI and HDF5 are never started by these targets.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

failed=()
for target in "${targets[@]}"; do
  # A fresh writable copy of the corpus, which grows while the target runs.
  work="$build_dir/corpus/$target"
  rm -rf "$work"
  mkdir -p "$work" "$build_dir/artifacts"
  cp "$root/tests/fuzz/corpus/$target/"* "$work/"
  log="$build_dir/$target.log"
  # A target's dictionary of its format's words, when it has one.
  dict=()
  if [ -f "$root/tests/fuzz/$target.dict" ]; then dict=(-dict="$root/tests/fuzz/$target.dict"); fi
  status=0
  "$build_dir/tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build_dir/artifacts/$target-" "${dict[@]}" "$work" \
    >"$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  if ((status != 0)); then
    failed+=("$target")
    echo "fuzz: $target FAILED (exit $status); its log follows" >&2
    tail -n 60 "$log" >&2
    # libFuzzer names the input it kept: "Test unit written to PATH".
    sed -n 's/^.*Test unit written to /fuzz: '"$target"': failing input kept in /p' "$log" >&2
  else
    echo "fuzz: $target: ${runs:-?} executions in ${seconds} s, corpus $(find "$work" -type f | wc -l) inputs"
  fi
done

if ((${#failed[@]})); then
  echo "fuzz: failed: ${failed[*]} (logs in $build_dir/<target>.log)" >&2
  exit 1
fi
