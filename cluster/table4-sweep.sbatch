#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 Strider developers
# SPDX-License-Identifier: MIT
# The paper's Table 4 parameter study as a Slurm array: 16 settings × 3 runs, one task each.
#
#SBATCH --job-name=strider-table4
#SBATCH --array=0-47
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=logs/%x-%A_%a.log
#SBATCH --open-mode=append
#SBATCH --signal=B:USR1@300
#SBATCH --requeue
#
# Submit from the repository root (logs/ must exist: Slurm does not create it):
#   mkdir -p logs && sbatch cluster/table4-sweep.sbatch
#   mkdir -p logs && sbatch --array=0-47%8 cluster/table4-sweep.sbatch   # at most 8 at once
#   cluster/sweep-task.sh --list                                         # what each task runs
# Each task is one population of P, as in the paper (--ntasks=1). Task ids, settings,
# seeds, outputs and the environment (STRIDER_SWEEP_DIR, STRIDER_SEED_BASE,
# STRIDER_CONFIG, STRIDER_SETS, STRIDER_BIN, STRIDER_LAUNCHER) are sweep-task.sh's;
# resume and requeue are cluster/lib.sh's, as for strider-run.sbatch.
# `SLURM_ARRAY_TASK_ID=5 bash cluster/table4-sweep.sbatch --dry-run` prints task 5's command.
set -euo pipefail

# Slurm runs a copy of this script from its spool folder: find the repository
# through the submit folder.
home="${STRIDER_HOME:-${SLURM_SUBMIT_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}}"
[[ -x $home/cluster/sweep-task.sh ]] || {
    printf 'strider-cluster: no cluster/sweep-task.sh under %s: submit from the repository root or set STRIDER_HOME\n' "$home" >&2
    exit 2
}
export STRIDER_HOME="$home"
[[ -n ${SLURM_ARRAY_TASK_ID:-} ]] || {
    printf 'strider-cluster: SLURM_ARRAY_TASK_ID is unset: submit with sbatch (the --array line above)\n' >&2
    exit 2
}

# exec: the task replaces this shell, so Slurm's SIGUSR1 for the batch shell (B:)
# reaches the task's own trap.
case "${1:-}" in
    --dry-run) exec "$home/cluster/sweep-task.sh" --dry-run "$SLURM_ARRAY_TASK_ID" ;;
    "") exec "$home/cluster/sweep-task.sh" "$SLURM_ARRAY_TASK_ID" ;;
    *)
        printf 'strider-cluster: usage: table4-sweep.sbatch [--dry-run]\n' >&2
        exit 2
        ;;
esac
