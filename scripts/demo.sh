#!/usr/bin/env bash
# The demo until evolution exists: make a random ODE program, list it, run it once
# and export it to C. Run scripts/setup.sh first (it installs packages and builds).
# Usage: scripts/demo.sh [SEED]    (STRIDER_BIN overrides build/src/app/strider)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
strider=${STRIDER_BIN:-"$root/build/src/app/strider"}
seed=${1:-2007}

if [ ! -x "$strider" ]; then
  echo "demo: $strider not found; run scripts/setup.sh first" >&2
  exit 1
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/strider-demo.XXXXXX")
trap 'rm -rf "$work"' EXIT

echo "== strider --version"
"$strider" --version

echo
echo "== A random ode program: ⟨L_i⟩ = 32, seed $seed (strider program random)"
"$strider" program random --layout ode --length 32 --seed "$seed" >"$work/program.txt"
cat "$work/program.txt"

echo
echo "== Its listing, structural introns marked (strider program show)"
"$strider" program show "$work/program.txt"

echo
echo "== Only the effective instructions (strider program show --effective)"
"$strider" program show --effective "$work/program.txt"

echo
echo "== One run with some joint angles in r1-r6 and a sensor in r56 (strider program eval --json)"
"$strider" program eval "$work/program.txt" --json \
  --set r1=0.1 --set r2=-0.25 --set r3=0.5 --set r4=-0.05 --set r5=0.3 --set r6=-0.4 \
  --set r56=9.81

echo
echo "== Exported to C (strider program export-c), compiled with cc -c"
"$strider" program export-c "$work/program.txt" --name demo_controller >"$work/demo_controller.c"
cat "$work/demo_controller.c"
cc -std=c99 -Wall -Wextra -pedantic -Werror -c "$work/demo_controller.c" -o "$work/demo_controller.o"
echo "demo: compiled $(basename "$work/demo_controller.c") to an object file of $(wc -c <"$work/demo_controller.o") bytes"
