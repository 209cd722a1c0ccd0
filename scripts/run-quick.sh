#!/usr/bin/env bash
# The main job on the quick configuration. Until `strider evolve` lands it runs the
# LGP program demo: a random controller program listed, evaluated and exported.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" "$root/build"
exec "$root/scripts/demo.sh" "$@"
