#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 Strider developers
# SPDX-License-Identifier: MIT
# One N-rank `strider evolve` run under Slurm (run.demes demes, default one per rank), resumed by itself after a requeue.
#
#SBATCH --job-name=strider
#SBATCH --ntasks=4
#SBATCH --cpus-per-task=1
#SBATCH --time=24:00:00
#SBATCH --output=logs/%x-%j.log
#SBATCH --open-mode=append
#SBATCH --signal=B:USR1@300
#SBATCH --requeue
#
# Submit from the repository root (logs/ must exist: Slurm does not create it):
#   mkdir -p logs && sbatch cluster/strider-run.sbatch
#   mkdir -p logs && STRIDER_SETS="run.seed=3 population.size=64" sbatch --ntasks=16 cluster/strider-run.sbatch
# Options given to sbatch override the #SBATCH lines above. Environment:
#   STRIDER_CONFIG         config (default: $STRIDER_HOME/configs/paper-ode.toml)
#   STRIDER_OUT            run file (default: runs/<config name>.h5, relative to the submit folder)
#   STRIDER_SETS           extra key=value overrides, separated by white space (default: none)
#   STRIDER_BIN            strider (default: $STRIDER_HOME/build/src/app/strider)
#   STRIDER_LAUNCHER       srun (default) or mpirun (Open MPI: mpirun -np $SLURM_NTASKS)
#   STRIDER_LAUNCHER_ARGS  extra launcher words, e.g. "--mpi=pmix"
#   STRIDER_HOME           repository root (default: the submit folder)
# `bash cluster/strider-run.sbatch --dry-run` prints the command it would run.
#
# When STRIDER_OUT exists (a requeued job, or the same submission made again) the run
# resumes with --resume; it is never overwritten. 300 s before the time limit Slurm
# sends SIGUSR1 to this shell (B:), which forwards it to the launcher, waits for every
# rank to checkpoint and exit 0, and requeues the job: cluster/lib.sh, strider_supervise.
set -euo pipefail

# Slurm runs a copy of this script from its spool folder, so the repository is
# found through the submit folder rather than through the script's own path.
home="${STRIDER_HOME:-${SLURM_SUBMIT_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}}"
[[ -f $home/cluster/lib.sh ]] || {
    printf 'strider-cluster: no cluster/lib.sh under %s: submit from the repository root or set STRIDER_HOME\n' "$home" >&2
    exit 2
}
export STRIDER_HOME="$home"
# shellcheck source=lib.sh
source "$home/cluster/lib.sh"

config="${STRIDER_CONFIG:-$STRIDER_HOME/configs/paper-ode.toml}"
config_name="$(basename "$config")"
out="${STRIDER_OUT:-runs/${config_name%.toml}.h5}"
strider_launcher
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
        strider_die "usage: strider-run.sbatch [--dry-run]"
        ;;
esac
