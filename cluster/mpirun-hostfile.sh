#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 Strider developers
# SPDX-License-Identifier: MIT
# One N-rank `strider evolve` run with Open MPI's mpirun and a hostfile, outside Slurm.
#
# Usage: cluster/mpirun-hostfile.sh [--dry-run]
#   STRIDER_HOSTFILE=my-hosts STRIDER_NP=32 cluster/mpirun-hostfile.sh
#   STRIDER_OUT=runs/s3.h5 STRIDER_SETS="run.seed=3" cluster/mpirun-hostfile.sh
# Environment:
#   STRIDER_HOSTFILE       Open MPI hostfile (default: cluster/hostfile; see cluster/hostfile.example)
#   STRIDER_NP             ranks (default: every slot the hostfile lists)
#   STRIDER_CONFIG         config (default: $STRIDER_HOME/configs/paper-ode.toml)
#   STRIDER_OUT            run file (default: runs/<config name>.h5)
#   STRIDER_SETS           extra key=value overrides, separated by white space
#   STRIDER_BIN            strider (default: $STRIDER_HOME/build/src/app/strider)
#   STRIDER_LAUNCHER_ARGS  extra mpirun words, e.g. "--bind-to core"
# As under Slurm, an existing STRIDER_OUT is resumed (--resume), never overwritten.
# SIGUSR1 or SIGTERM to this script (or to mpirun) makes every rank checkpoint and
# exit 0; run the script again to continue. There is no requeue outside Slurm.
set -euo pipefail

# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

hostfile="${STRIDER_HOSTFILE:-$STRIDER_HOME/cluster/hostfile}"
[[ -f $hostfile ]] ||
    strider_die "no hostfile $hostfile: copy cluster/hostfile.example there, or set STRIDER_HOSTFILE"
# -x: mpirun passes on only the environment it is told to (and OMPI_*).
STRIDER_LAUNCH=(mpirun --hostfile "$hostfile" -x HDF5_USE_FILE_LOCKING)
if [[ -n ${STRIDER_NP:-} ]]; then
    STRIDER_LAUNCH+=(-np "$STRIDER_NP")
fi
strider_words "${STRIDER_LAUNCHER_ARGS:-}"
STRIDER_LAUNCH+=(${STRIDER_WORDS[@]+"${STRIDER_WORDS[@]}"})

config="${STRIDER_CONFIG:-$STRIDER_HOME/configs/paper-ode.toml}"
config_name="$(basename "$config")"
out="${STRIDER_OUT:-runs/${config_name%.toml}.h5}"
strider_words "${STRIDER_SETS:-}"
strider_evolve_command "$out" "$config" ${STRIDER_WORDS[@]+"${STRIDER_WORDS[@]}"}

case "${1:-}" in
    --dry-run)
        strider_show_command
        ;;
    "")
        mkdir -p "$(dirname "$out")"
        strider_supervise
        ;;
    *)
        strider_die "usage: mpirun-hostfile.sh [--dry-run]"
        ;;
esac
