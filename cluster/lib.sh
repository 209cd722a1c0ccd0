# shellcheck shell=bash
# SPDX-FileCopyrightText: 2026 Strider developers
# SPDX-License-Identifier: MIT
# Sourced by the cluster scripts: the launcher, automatic resume, signal forwarding and requeue.
#
# A script that sources this file builds a command with strider_launcher and
# strider_evolve_command, then either prints it (strider_show_command, for
# --dry-run) or runs it under strider_supervise. The functions use these
# variables (all optional):
#   STRIDER_HOME           repository root (default: the folder above this file)
#   STRIDER_BIN            strider executable (default: $STRIDER_HOME/build/src/app/strider)
#   STRIDER_LAUNCHER       srun (default), mpirun (Open MPI inside the Slurm allocation),
#                          or none (strider alone, one rank, e.g. for a local test)
#   STRIDER_LAUNCHER_ARGS  extra words for the launcher, e.g. "--mpi=pmix" for srun
#   STRIDER_SETS           extra key=value overrides, separated by white space
# Bash 4.2 or newer (older clusters included): empty arrays are expanded with
# ${a[@]+"${a[@]}"}, which `set -u` accepts there.

# HDF5 1.10 locks every file it opens (flock/fcntl). Lustre, NFS and GPFS often
# mount without those locks, and then every H5Fopen fails ("unable to lock
# file"). Strider does not need them: it rewrites its run file whole into a
# temporary file and renames it over the old one (docs/hdf5-layout.md), so a
# reader always opens a complete file. A site that wants the locks can export
# HDF5_USE_FILE_LOCKING=TRUE before submitting.
export HDF5_USE_FILE_LOCKING="${HDF5_USE_FILE_LOCKING:-FALSE}"

STRIDER_HOME="${STRIDER_HOME:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
STRIDER_BIN="${STRIDER_BIN:-$STRIDER_HOME/build/src/app/strider}"

# One line on stderr, prefixed so that it stands out in a job log among strider's lines.
strider_say() {
    printf 'strider-cluster: %s\n' "$*" >&2
}

# A usage or configuration error: one line on stderr and exit 2, as strider does.
strider_die() {
    strider_say "$*"
    exit 2
}

# Splits the white-space separated words of "$1" into the array STRIDER_WORDS.
strider_words() {
    STRIDER_WORDS=()
    if [[ -n ${1:-} ]]; then
        read -r -a STRIDER_WORDS <<<"$1"
    fi
}

# Fills the array STRIDER_LAUNCH with the launcher's words for STRIDER_LAUNCHER.
strider_launcher() {
    local launcher="${STRIDER_LAUNCHER:-srun}"
    case "$launcher" in
        srun)
            # One task per rank of the allocation; one failing rank ends the others.
            STRIDER_LAUNCH=(srun --kill-on-bad-exit=1)
            ;;
        mpirun)
            # Open MPI reads the allocation from Slurm; -np says how many ranks
            # explicitly, -x carries the HDF5 setting to every rank.
            [[ -n ${SLURM_NTASKS:-} ]] ||
                strider_die "STRIDER_LAUNCHER=mpirun needs a Slurm allocation (SLURM_NTASKS is unset)"
            STRIDER_LAUNCH=(mpirun -np "$SLURM_NTASKS" -x HDF5_USE_FILE_LOCKING)
            ;;
        none)
            STRIDER_LAUNCH=()
            ;;
        *)
            strider_die "STRIDER_LAUNCHER must be srun, mpirun or none, not '$launcher'"
            ;;
    esac
    strider_words "${STRIDER_LAUNCHER_ARGS:-}"
    STRIDER_LAUNCH+=(${STRIDER_WORDS[@]+"${STRIDER_WORDS[@]}"})
}

# strider_evolve_command OUT CONFIG [KEY=VALUE...]: fills the array STRIDER_COMMAND with
# STRIDER_LAUNCH, `strider evolve`, the config, one --set per KEY=VALUE (in order: a
# later one wins), --out and, when OUT already exists, --resume. An existing run file
# is only ever resumed, never overwritten: that is what lets a requeued job, or the
# same submission made again, continue where the last one stopped.
strider_evolve_command() {
    local out="$1" config="$2"
    shift 2
    STRIDER_COMMAND=(${STRIDER_LAUNCH[@]+"${STRIDER_LAUNCH[@]}"} "$STRIDER_BIN" evolve --config "$config")
    local set
    for set in "$@"; do
        STRIDER_COMMAND+=(--set "$set")
    done
    STRIDER_COMMAND+=(--out "$out")
    if [[ -e $out ]]; then
        STRIDER_COMMAND+=(--resume)
    fi
}

# Prints STRIDER_COMMAND on one line, quoted so that it can be pasted into a shell.
strider_show_command() {
    local quoted
    printf -v quoted '%q ' "${STRIDER_COMMAND[@]}"
    printf '%s\n' "${quoted% }"
}

# Called by the traps: forwards a stop to the launcher (srun and Open MPI's mpirun
# pass SIGUSR1 on to every rank; every rank then checkpoints and exits 0).
# SIGUSR1 is forwarded for SIGTERM too, because mpirun answers SIGTERM by killing
# its ranks a few seconds later, which could cut a checkpoint short.
strider__on_signal() {
    STRIDER_SIGNAL="$1"
    STRIDER_TRAPPED=1
    if [[ -n ${STRIDER_CHILD:-} ]]; then
        strider_say "SIG$1 received: asking every rank to checkpoint and stop"
        kill -USR1 "$STRIDER_CHILD" 2>/dev/null || true
    fi
}

# Runs STRIDER_COMMAND in the background and waits for it, so that this shell can
# take signals meanwhile (bash runs a trap only between commands, never during a
# foreground one). On SIGUSR1 (Slurm's warning before the time limit, with
# --signal=B:USR1@...) it forwards the stop, waits for every rank to exit, then
# requeues the job so that it runs again and resumes. On SIGTERM (scancel) it
# forwards the stop and does not requeue. Returns with the command's exit status.
strider_supervise() {
    STRIDER_SIGNAL=""
    STRIDER_TRAPPED=""
    STRIDER_CHILD=""
    trap 'strider__on_signal USR1' USR1
    trap 'strider__on_signal TERM' TERM
    strider_say "on ${HOSTNAME:-$(uname -n)}, job ${SLURM_JOB_ID:-none}, restart ${SLURM_RESTART_COUNT:-0}: $(strider_show_command)"
    "${STRIDER_COMMAND[@]}" &
    STRIDER_CHILD=$!
    # A signal that came before the command started is passed on now.
    if [[ -n $STRIDER_SIGNAL ]]; then
        kill -USR1 "$STRIDER_CHILD" 2>/dev/null || true
    fi
    local rc
    while :; do
        rc=0
        wait "$STRIDER_CHILD" || rc=$?
        # A trap cuts `wait` short (status > 128) while the ranks still run: wait again.
        # A second wait on a finished child returns its own exit status.
        if [[ -n $STRIDER_TRAPPED ]]; then
            STRIDER_TRAPPED=""
            continue
        fi
        break
    done
    trap - USR1 TERM
    if [[ $STRIDER_SIGNAL != USR1 ]]; then
        return "$rc"
    fi
    if ((rc != 0)); then
        strider_say "the run exited with status $rc after SIGUSR1: not requeued (see the log above)"
        return "$rc"
    fi
    if [[ -z ${SLURM_JOB_ID:-} ]]; then
        strider_say "checkpointed; not in a Slurm job, so not requeued: run the same command again to resume"
        return 0
    fi
    strider_say "checkpointed; requeueing job $SLURM_JOB_ID, which will resume the run"
    scontrol requeue "$SLURM_JOB_ID" ||
        {
            rc=$?
            strider_say "scontrol requeue $SLURM_JOB_ID failed (status $rc): submit the job again to resume"
            return "$rc"
        }
    return 0
}
