#!/usr/bin/env bash
# The main job: a two-rank island-model evolution on configs/quick.toml (two demes,
# one per core, about seven minutes on a 2-core laptop), into runs/quick.h5, ending
# with the summary of both demes, the champion, and how to replay it.
# Extra arguments go to `strider evolve` (e.g. --set run.seed=3); STRIDER_RANKS sets
# the number of ranks (default 2).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" "$root/build"
mkdir -p "$root/runs"
ranks=${STRIDER_RANKS:-2}
launch=(mpirun -np "$ranks")
# Open MPI refuses to run as root unless told twice.
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
# More ranks than cores: allowed, and Open MPI then yields the core while waiting.
if [ "$(nproc)" -lt "$ranks" ]; then
  launch+=(--oversubscribe)
fi
exec "${launch[@]}" "$root/build/src/app/strider" evolve --config "$root/configs/quick.toml" \
  --out "$root/runs/quick.h5" --overwrite "$@"
