#!/usr/bin/env bash
# Evaluations per second of `strider evolve` on the quick config at 1 and 2 ranks
# (docs/benchmarks.md). Each rank evolves its own deme with the full budget, so 2
# ranks do twice the work; the speed-up is the ratio of evaluations per second.
# Usage: bench/island_scaling.sh [BUILD_DIR] [extra --set ...]; Debian's python3 with h5py
# reads the run files (STRIDER_PYTHON overrides it).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
shift || true
strider=$build/src/app/strider
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
for ranks in 1 2; do
  start=$(date +%s.%N)
  mpirun -np "$ranks" "$strider" evolve --config "$root/configs/ode-feet-at-origin.toml" \
    --out "$work/r$ranks.h5" "$@" > "$work/r$ranks.txt" 2> /dev/null
  end=$(date +%s.%N)
  "${STRIDER_PYTHON:-/usr/bin/python3}" - "$work/r$ranks.h5" "$ranks" "$start" "$end" <<'PY'
import sys, h5py
path, ranks, start, end = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
with h5py.File(path, "r") as f:
    last = [f[f"demes/{k}/stats"][-1] for k in range(ranks)]
    evaluations = sum(int(s["evaluations"]) for s in last)
    simulated = sum(int(s["simulated"]) for s in last)
    steps = sum(int(s["simulated_steps"]) for s in last)
wall = end - start
print(f'{{"ranks": {ranks}, "wall_s": {wall:.2f}, "evaluations": {evaluations}, '
      f'"evaluations_per_s": {evaluations / wall:.1f}, "simulated_per_s": {simulated / wall:.1f}, '
      f'"steps_per_s": {steps / wall:.0f}}}')
PY
done
