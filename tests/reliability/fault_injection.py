#!/usr/bin/python3
"""Fault injection: two-rank runs killed and resumed until they complete.

Each repetition is one run (`mpirun -np 2 strider evolve`, async migration) that meets
every fault once, in a random order and at a random moment: kill -9 of one rank, kill -9
of mpirun, SIGTERM to mpirun, and SIGTERM to both ranks (as srun delivers it). After
each fault the job is waited for (or its session killed once it is over), the run file
is checked, and the run is resumed; after the last fault it runs to the end. Checked
after every fault and at the end:

- the run file opens and is a Strider run file;
- each deme's statistics tournaments strictly increase, with no duplicate;
- no record is lost up to the committed checkpoint: every multiple of S up to each
  deme's checkpoint_tournament is a statistics row (records beyond it may be dropped
  on resume, by design, and are made again);
- the overall champion's fitness never goes below what the committed checkpoints hold:
  the best champion row up to each deme's checkpoint_tournament is kept by every resume
  (rows past it are dropped with the statistics and may not be found again before the
  next fault, so a champion reported after the checkpoint may be lower next time);
- at the end: status complete, every deme at exactly the configured tournaments and
  P + 2T evaluations, and a statistics row at each of 0, S, 2S, …, T (and one where a
  session stopped cleanly).

Prints one JSON line with the figures (faults survived by kind, resumes, records lost)
and exits 1 on any violation.

  tests/reliability/fault_injection.py --repetitions 3    # the test command's short form
  tests/reliability/fault_injection.py --repetitions 10   # the long form (docs/reliability.md)
"""

import argparse
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time

import h5py

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sessions import kill_session, ranks_of, session_members  # noqa: E402

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")
P, T, S, C = 8, 300, 10, 20
SETTINGS = ["--set", f"population.size={P}", "--set", f"run.tournaments={T}",
            "--set", f"run.stats_interval={S}", "--set", f"run.checkpoint_interval={C}",
            "--set", "termination.duration_s=6", "--set", "population.initial_length=32",
            "--set", "migration.probability=0.2"]
FAULTS = ["kill -9 one rank", "kill -9 mpirun", "SIGTERM to mpirun", "SIGTERM to the ranks"]


class Violation(Exception):
    pass


def check(condition, what):
    if not condition:
        raise Violation(what)


def inspect(path):
    """The run file's state, checked against the invariants that hold at any moment."""
    with h5py.File(path, "r") as f:
        check(f.attrs.get("format") == "strider-run", f"{path} is not a run file")
        demes = int(f.attrs["demes"])
        state = {"status": f.attrs["status"], "checkpoints": [], "lost": 0, "tournaments": [],
                 "evaluations": [], "rows": []}
        champions, committed_champions = [], []
        for k in range(demes):
            stats = f[f"demes/{k}/stats"]
            t = [int(x) for x in stats["tournament"]]
            check(all(a < b for a, b in zip(t, t[1:])), f"deme {k}: tournaments {t} not increasing")
            committed = int(f[f"demes/{k}"].attrs["checkpoint_tournament"])
            wanted = set(range(0, committed + 1, S)) if committed >= 0 else set()
            state["lost"] += len(wanted - set(t))
            state["checkpoints"].append(committed)
            state["tournaments"].append(t[-1] if t else -1)
            state["evaluations"].append(int(stats["evaluations"][-1]) if t else 0)
            state["rows"].append(t)
            rows = f[f"demes/{k}/champions"]
            for tournament, fitness in zip(rows["tournament"], rows["fitness"]):
                champions.append(float(fitness))
                if tournament <= committed:
                    committed_champions.append(float(fitness))
        state["champion"] = max(champions, default=None)
        state["committed_champion"] = max(committed_champions, default=None)
        return state


def start(strider, out, resume):
    cmd = ["mpirun", "-np", "2", strider, "evolve", "--out", out, *SETTINGS]
    cmd += ["--resume"] if resume else []
    return subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            env=ENV, start_new_session=True)


def inject(job, fault, rng):
    """Waits for both ranks, then a random moment, then applies `fault`. False when the
    run ended before the fault could be applied."""
    deadline = time.monotonic() + 30
    while len(ranks_of(job.pid)) < 2 and job.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    time.sleep(rng.uniform(0.3, 2.5))
    if job.poll() is not None:
        return False
    ranks = ranks_of(job.pid)
    try:
        if fault == "kill -9 one rank":
            os.kill(rng.choice(ranks), signal.SIGKILL)
        elif fault == "kill -9 mpirun":
            os.kill(job.pid, signal.SIGKILL)
        elif fault == "SIGTERM to mpirun":
            os.kill(job.pid, signal.SIGTERM)
        else:
            for pid in ranks:
                os.kill(pid, signal.SIGTERM)
    except ProcessLookupError:
        return False
    return True


def settle(job):
    """Waits for the job; kills what is left of its session once mpirun is gone."""
    try:
        job.wait(timeout=60)
    except subprocess.TimeoutExpired:
        job.kill()
        job.wait()
    deadline = time.monotonic() + 10
    while session_members(job.pid) and time.monotonic() < deadline:
        time.sleep(0.05)
    orphans = len(session_members(job.pid))
    kill_session(job.pid)
    return orphans


def repetition(strider, folder, index, rng, figures):
    out = os.path.join(folder, f"run{index}.h5")
    faults = FAULTS[:]
    rng.shuffle(faults)
    champion = None
    resume = False
    for fault in faults:
        job = start(strider, out, resume)
        applied = inject(job, fault, rng)
        figures["orphaned_ranks"] += settle(job)
        if not os.path.exists(out):
            resume = False  # killed before its first flush: start again
            continue
        state = inspect(out)
        if applied:
            figures["faults"][fault] += 1
        figures["records_lost"] += state["lost"]
        check(state["lost"] == 0, f"{fault}: records lost up to the checkpoints: {state}")
        if champion is not None:
            check(state["champion"] is not None and state["champion"] >= champion,
                  f"{fault}: champion fell to {state['champion']}, below the committed {champion}")
        champion = state["committed_champion"]
        resume = all(c >= 0 for c in state["checkpoints"]) and state["status"] != "complete"
        if state["status"] == "complete":
            break
        if not resume:
            os.remove(out)  # no checkpoint yet: nothing to resume, start again
        else:
            figures["resumes"] += 1
    if not os.path.exists(out) or inspect(out)["status"] != "complete":
        job = start(strider, out, resume and os.path.exists(out))
        job.wait(timeout=600)
        check(job.returncode == 0, f"the final session failed: {job.stderr.read()[-2000:]}")
    state = inspect(out)
    check(state["status"] == "complete", f"not complete: {state['status']}")
    check(state["tournaments"] == [T, T], f"tournaments {state['tournaments']}, not {T}")
    check(state["evaluations"] == [P + 2 * T] * 2, f"evaluations {state['evaluations']}")
    for rows in state["rows"]:
        # Every S tournaments a row, and one where a session stopped cleanly.
        check(set(range(0, T + 1, S)) <= set(rows) and rows[-1] == T, f"rows {rows}")
    if champion is not None:
        check(state["champion"] >= champion, "the champion fell below the committed one")
    figures["runs_completed"] += 1


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--seed", type=int, default=1, help="of the fault order and moments")
    parser.add_argument("--strider", default=os.environ.get("STRIDER_BIN", "strider"))
    args = parser.parse_args()
    rng = random.Random(args.seed)
    figures = {"repetitions": args.repetitions, "seed": args.seed,
               "faults": {f: 0 for f in FAULTS}, "resumes": 0, "records_lost": 0,
               "orphaned_ranks": 0, "runs_completed": 0}
    start_time = time.monotonic()
    with tempfile.TemporaryDirectory() as folder:
        try:
            for index in range(args.repetitions):
                repetition(args.strider, folder, index, rng, figures)
        except Violation as v:
            figures["violation"] = str(v)
            print(json.dumps(figures))
            return 1
    figures["wall_s"] = round(time.monotonic() - start_time, 1)
    print(json.dumps(figures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
