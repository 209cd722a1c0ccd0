#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 Strider developers
# SPDX-License-Identifier: MIT
# One task of the paper's Table 4 sweep (§4.1): 16 settings × 3 runs = 48 tasks, ids 0–47.
#
# Usage: sweep-task.sh ID          run task ID (resumes it when its run file exists)
#        sweep-task.sh --dry-run ID print the command task ID would run
#        sweep-task.sh --list       print every task: id, setting, run, seed, output, overrides
#
# Table 4 varies one factor at a time from the defaults P = 128, ⟨L_i⟩ = 128,
# p_c = 0.8, r_mut = 0.2, E_i = 128. Table 5 prints the default row once in each
# of its five partitions with identical figures, so the default setting is one
# setting here, run three times and shared by all five partitions: 1 + 5 × 3 = 16
# settings. Task ID is setting ID / 3, run ID % 3 + 1.
#
# Each task passes all five factors, so the base config's own values (paper-ode.toml
# has E_i = 256) never leak into the sweep. The --set order, a later one winning:
#   1. the defaults of the four factors the setting holds fixed,
#   2. STRIDER_SETS (e.g. a smaller budget for a test),
#   3. the setting's own factor: it always wins,
#   4. run.seed = STRIDER_SEED_BASE + ID.
#
# Environment (besides lib.sh's STRIDER_BIN, STRIDER_LAUNCHER, STRIDER_LAUNCHER_ARGS, STRIDER_SETS):
#   STRIDER_CONFIG     base config (default: $STRIDER_HOME/configs/paper-ode.toml)
#   STRIDER_SWEEP_DIR  where run files go (default: sweep): $STRIDER_SWEEP_DIR/<setting>/run-<r>.h5
#   STRIDER_SEED_BASE  seed of task 0 (default: 1)
set -euo pipefail

# shellcheck source=lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

RUNS_PER_SETTING=3

# Table 4's defaults, in the paper's order P, ⟨L_i⟩, p_c, r_mut, E_i.
DEFAULTS=(
    population.size=128
    population.initial_length=128
    evolution.crossover=0.8
    evolution.mutation=0.2
    termination.energy_budget=128
)

# The 16 settings: a readable name and the one factor it changes ("" for the default).
SETTINGS=(
    "default|"
    "P-8|population.size=8"
    "P-32|population.size=32"
    "P-512|population.size=512"
    "L-32|population.initial_length=32"
    "L-64|population.initial_length=64"
    "L-256|population.initial_length=256"
    "pc-0.0|evolution.crossover=0.0"
    "pc-0.2|evolution.crossover=0.2"
    "pc-1.0|evolution.crossover=1.0"
    "rmut-0.1|evolution.mutation=0.1"
    "rmut-0.4|evolution.mutation=0.4"
    "rmut-0.8|evolution.mutation=0.8"
    "Ei-32|termination.energy_budget=32"
    "Ei-256|termination.energy_budget=256"
    "Ei-512|termination.energy_budget=512"
)
TASKS=$((${#SETTINGS[@]} * RUNS_PER_SETTING))

usage() {
    printf 'usage: %s ID | --dry-run ID | --list   (ID in 0..%d)\n' "$(basename "$0")" "$((TASKS - 1))" >&2
    exit 2
}

# Sets TASK_NAME, TASK_RUN, TASK_SEED, TASK_OUT, TASK_FIXED (step 1) and TASK_FACTOR (step 3) for task $1.
task() {
    local id="$1"
    if ! [[ $id =~ ^[0-9]+$ ]] || ((10#$id >= TASKS)); then
        strider_die "task id must be an integer in 0..$((TASKS - 1)), not '$id'"
    fi
    id=$((10#$id))
    local base="${STRIDER_SEED_BASE:-1}"
    [[ $base =~ ^[0-9]+$ ]] || strider_die "STRIDER_SEED_BASE must be a non-negative integer, not '$base'"
    local setting="${SETTINGS[id / RUNS_PER_SETTING]}"
    TASK_NAME="${setting%%|*}"
    TASK_FACTOR="${setting#*|}"
    TASK_RUN=$((id % RUNS_PER_SETTING + 1))
    TASK_SEED=$((10#$base + id))
    TASK_OUT="${STRIDER_SWEEP_DIR:-sweep}/$TASK_NAME/run-$TASK_RUN.h5"
    TASK_FIXED=()
    local d
    for d in "${DEFAULTS[@]}"; do
        if [[ $d != "${TASK_FACTOR%%=*}="* ]]; then
            TASK_FIXED+=("$d")
        fi
    done
}

# Fills STRIDER_COMMAND for task $1.
task_command() {
    task "$1"
    strider_words "${STRIDER_SETS:-}"
    local sets=("${TASK_FIXED[@]}" ${STRIDER_WORDS[@]+"${STRIDER_WORDS[@]}"})
    if [[ -n $TASK_FACTOR ]]; then
        sets+=("$TASK_FACTOR")
    fi
    sets+=("run.seed=$TASK_SEED")
    strider_launcher
    strider_evolve_command "$TASK_OUT" "${STRIDER_CONFIG:-$STRIDER_HOME/configs/paper-ode.toml}" "${sets[@]}"
}

list() {
    printf '# id setting run seed output overrides (STRIDER_SETS come after the fixed factors, before the setting'"'"'s own)\n'
    local id
    for ((id = 0; id < TASKS; id++)); do
        task "$id"
        local overrides=("${TASK_FIXED[@]}")
        if [[ -n $TASK_FACTOR ]]; then
            overrides+=("$TASK_FACTOR")
        fi
        overrides+=("run.seed=$TASK_SEED")
        printf '%-2d %-8s %d %-3d %-28s %s\n' "$id" "$TASK_NAME" "$TASK_RUN" "$TASK_SEED" "$TASK_OUT" "${overrides[*]}"
    done
}

case "${1:-}" in
    --list)
        (($# == 1)) || usage
        list
        ;;
    --dry-run)
        (($# == 2)) || usage
        task_command "$2"
        strider_show_command
        ;;
    "" | -*)
        usage
        ;;
    *)
        (($# == 1)) || usage
        task_command "$1"
        mkdir -p "$(dirname "$TASK_OUT")"
        strider_say "Table 4 task $1: setting $TASK_NAME, run $TASK_RUN of $RUNS_PER_SETTING, seed $TASK_SEED"
        strider_supervise
        ;;
esac
