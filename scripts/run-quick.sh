#!/usr/bin/env bash
# The main job: an evolution on configs/quick.toml (about two minutes on 2 cores),
# into runs/quick.h5, ending with the champion's summary and how to replay it.
# Extra arguments go to `strider evolve` (e.g. --set run.seed=3).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" "$root/build"
mkdir -p "$root/runs"
exec "$root/build/src/app/strider" evolve --config "$root/configs/quick.toml" \
  --out "$root/runs/quick.h5" --overwrite "$@"
