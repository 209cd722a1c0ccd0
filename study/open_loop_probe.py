#!/usr/bin/python3
"""Open-loop probe of EvoDyn mode: is there a held step under Eq. 6 at all?

The program is empty, so every output register stays 0, tanh 0 = 0 and Eq. 7 leaves
the parameters where the chromosome put them: the torques are pure sinusoids,
A_i sin(k_i t + δ_i), fixed for the whole episode. CMA-ES searches the 42 initial
values (A, k, δ of the 14 DOFs; the 42 rates do nothing here and stay 0) for a
score aimed straight at §4.2's outcome: upright to T and through the fall watch,
with one touchdown ahead of the other foot. Every episode is a real `strider replay`
(ODE, biped14) under the configuration and --set keys given.

If the search finds held steps, a step exists under Eq. 6 at that reading and what
evolution lacks is elsewhere (the search, or an F that leads there); if it does not,
a step is at least rare there. --objective fitness asks what F itself leads to.

Usage (docs/results.md, screen E25; for a gait with mirrored legs, screen E46):
  study/open_loop_probe.py --seed 1 --evals 3200 --amplitude-bound 70 --out a70-s1 \\
      --set evodyn.joint_friction=35 --set model.joint_range_scale=0.25
  study/open_loop_probe.py --seed 1 --evals 3200 --amplitude-bound 70 --out walk-s1 \\
      --objective walk --shared-frequency --set control.symmetry=mirrored \\
      --set evodyn.joint_friction=35 --set model.joint_range_scale=0.25
"""
import argparse
import concurrent.futures
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOFS = 14
WATCH_S = 2.0  # fitness.fall_watch_s: the seconds after T in which a held pose must not fall
MIN_STEP_M = 0.05  # a touchdown this far ahead of the other foot is a step (foot_lifts_ahead)
MAX_STEP_M = 0.30  # longer steps earn no more
MAX_LIFT_M = 0.05  # higher lifts earn no more
F_SCALE = 2000.0  # step+fitness: F at which its term is worth a whole upright episode
AMPLITUDE_UNIT = 35.0  # N·m of A per unit of x: the chromosome's range, τ_max/2 at 70
LEFT_HIP_PITCH = 6  # r7, 0-based
WALK_STEPS = 20  # walk: more steps ahead than this earn no more
WALK_DISTANCE_M = 2.0  # walk: more distance than this earns no more


def reals_from(x, bounded=True, amplitude_bound=35.0, shared_frequency=False):
    """The 84 reals of a point x of the search space (42 numbers, about unit scale).

    A_i = 35·x N·m (τ_max/2 at the paper's 70), k_i = 2π(1 + x) rad/s clipped at 0 and
    δ_i = π·x: at x in [−1, 1] these are the chromosome's random initial ranges
    (docs/episode.md), which evolution's real mutation keeps every gene in. Bounded,
    k and δ are clipped to them and A to ±amplitude_bound N·m. x = 0 is A = 0, 1 Hz,
    phase 0. The 42 rates follow as zeros. With shared_frequency every k_i is the left
    hip pitch's (DOF 7, the leading leg's first under control.symmetry = "mirrored"):
    one rhythm for the whole body.
    """
    if bounded:
        a = amplitude_bound / AMPLITUDE_UNIT
        x = np.concatenate([np.clip(x[:DOFS], -a, a), np.clip(x[DOFS:], -1.0, 1.0)])
    amplitude = AMPLITUDE_UNIT * x[:DOFS]
    frequency = np.maximum(0.0, 2.0 * math.pi * (1.0 + x[DOFS:2 * DOFS]))
    if shared_frequency:
        frequency = np.full(DOFS, frequency[LEFT_HIP_PITCH])
    phase = math.pi * x[2 * DOFS:]
    return np.concatenate([amplitude, frequency, phase, np.zeros(3 * DOFS)])


def up_of(episode, duration_s):
    """Seconds upright, counting the watch after T, as a share of T + watch."""
    up_s = episode["duration_s"]
    if episode["termination"] == "time_limit":
        fell_at = episode["fell_after_t_s"]  # the time of a fall in the watch, from the start
        up_s += WATCH_S if fell_at is None else fell_at - duration_s
    return min(1.0, up_s / (duration_s + WATCH_S))


def score_of(episode, duration_s):
    """Upright time (T plus the watch) as a share, plus a lift, a step and the distance.

    up = (seconds upright, counting the watch) / (T + watch) in [0, 1];
    score = up + (min(lift, 5 cm) + 3·min(step ahead, 30 cm) + 2·clip(d, ±30 cm))·up¹⁶,
    in metres, d the centre of mass's distance along x. Standing still scores 1, a held
    lift up to 1.05 (the slope from standing toward a step), a held step forward
    (a touchdown ≥ 5 cm ahead of the other foot, d ≥ 0) at least 1.15. The weight
    up¹⁶ leaves a step that falls in the watch (up ≥ 0.91) under half its credit, so
    that a late lunge does not pay as a held step.
    """
    up = up_of(episode, duration_s)
    lift = min(episode["max_foot_lift_m"], MAX_LIFT_M)
    distance = min(max(episode["distance_m"], -MAX_STEP_M), MAX_STEP_M)
    return up + (lift + 3.0 * step_of(episode) + 2.0 * distance) * up ** 16


def walk_of(episode, duration_s):
    """Upright time as a share, times one plus steps and distance: a gait, not a step.

    score = up·(1 + 0.1·min(n, 20) + 0.5·clip(d, −0.3, 2 m)), n the touchdowns at least
    5 cm ahead of the other foot (a step of either foot), d the centre of mass's
    distance along x. Weighted by up itself, not up¹⁶ as the step score is, so that
    steps pay before they are held: ten steps and a fall at half time (about 1.0) rank
    with standing still, and ten held steps and half a metre score 2.25.
    """
    up = up_of(episode, duration_s)
    n = sum(1 for s in episode["step_lengths_m"] if s >= MIN_STEP_M)
    distance = min(max(episode["distance_m"], -MAX_STEP_M), WALK_DISTANCE_M)
    return up * (1.0 + 0.1 * min(n, WALK_STEPS) + 0.5 * distance)


def objective(name, episode, duration_s):
    """The value CMA-ES maximises (--objective)."""
    if name == "fitness":
        return episode["fitness"]
    if name == "walk":
        return walk_of(episode, duration_s)
    score = score_of(episode, duration_s)
    if name == "step+fitness":
        f = min(max(episode["fitness"] / F_SCALE, -1.0), 1.0)
        score += f * up_of(episode, duration_s) ** 16
    return score


def step_of(episode):
    """The longest touchdown ahead of the other foot, if at least MIN_STEP_M, capped."""
    ahead = [s for s in episode["step_lengths_m"] if s >= MIN_STEP_M]
    return min(max(ahead), MAX_STEP_M) if ahead else 0.0


def held_step(episode):
    """§4.2's outcome: upright to T and through the watch, with a step ahead, not
    drifting back."""
    return (episode["termination"] == "time_limit" and episode["fell_after_t_s"] is None
            and step_of(episode) > 0.0 and episode["distance_m"] >= 0.0)


class ReplayFailed(Exception):
    def __init__(self, code, message):
        super().__init__(message)
        self.code = code


class Episodes:
    """`strider replay` of an empty program with given reals, in parallel."""

    def __init__(self, args):
        self.work = tempfile.mkdtemp(prefix="strider-probe-")
        self.program = os.path.join(self.work, "empty.txt")
        with open(self.program, "w") as f:
            f.write("# layout: evodyn\n")
        self.base = [args.strider, "replay",
                     "--config", args.config, "--program", self.program, "--json",
                     "--set", f"fitness.fall_watch_s={WATCH_S:g}"]
        for s in args.set:
            self.base += ["--set", s]
        self.extra = args.replay_option
        self.pool = concurrent.futures.ThreadPoolExecutor(args.workers)
        self.count = 0

    def run(self, reals):
        fd, path = tempfile.mkstemp(suffix=".reals", dir=self.work)
        with os.fdopen(fd, "w") as f:
            f.write("".join(f"{r!r}\n" for r in reals))
        try:
            out = subprocess.run(self.base + ["--reals", path, *self.extra],
                                 capture_output=True, text=True)
        finally:
            os.remove(path)
        if out.returncode != 0:
            raise ReplayFailed(out.returncode, out.stderr.strip())
        return json.loads(out.stdout)

    def many(self, reals_list):
        self.count += len(reals_list)
        return list(self.pool.map(self.run, reals_list))


class Cmaes:
    """CMA-ES with weighted recombination, rank-one and rank-μ updates (Hansen's
    tutorial, 2016, Table 1 defaults), maximising."""

    def __init__(self, n, sigma, rng, lam):
        self.n, self.sigma, self.rng, self.lam = n, sigma, rng, lam
        self.mu = lam // 2
        w = math.log(self.mu + 0.5) - np.log(np.arange(1, self.mu + 1))
        self.w = w / w.sum()
        self.mueff = 1.0 / np.sum(self.w ** 2)
        self.cc = (4 + self.mueff / n) / (n + 4 + 2 * self.mueff / n)
        self.cs = (self.mueff + 2) / (n + self.mueff + 5)
        self.c1 = 2 / ((n + 1.3) ** 2 + self.mueff)
        self.cmu = min(1 - self.c1, 2 * (self.mueff - 2 + 1 / self.mueff)
                       / ((n + 2) ** 2 + self.mueff))
        self.damps = 1 + 2 * max(0, math.sqrt((self.mueff - 1) / (n + 1)) - 1) + self.cs
        self.chin = math.sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n))
        self.mean = np.zeros(n)
        self.pc, self.ps = np.zeros(n), np.zeros(n)
        self.C = np.eye(n)
        self.generation = 0

    def ask(self):
        vals, vecs = np.linalg.eigh(self.C)
        self.B, self.D = vecs, np.sqrt(np.maximum(vals, 1e-20))
        self.z = self.rng.standard_normal((self.lam, self.n))
        self.y = self.z * self.D @ self.B.T
        return self.mean + self.sigma * self.y

    def tell(self, scores):
        order = np.argsort(-np.asarray(scores), kind="stable")[:self.mu]
        yw = self.w @ self.y[order]
        self.mean = self.mean + self.sigma * yw
        inv_sqrt_c_yw = self.B @ ((self.B.T @ yw) / self.D)
        self.ps = (1 - self.cs) * self.ps + math.sqrt(
            self.cs * (2 - self.cs) * self.mueff) * inv_sqrt_c_yw
        self.generation += 1
        hsig = (np.linalg.norm(self.ps) / math.sqrt(1 - (1 - self.cs) ** (2 * self.generation))
                < (1.4 + 2 / (self.n + 1)) * self.chin)
        self.pc = (1 - self.cc) * self.pc + hsig * math.sqrt(
            self.cc * (2 - self.cc) * self.mueff) * yw
        rank_mu = (self.y[order].T * self.w) @ self.y[order]
        self.C = ((1 - self.c1 - self.cmu) * self.C
                  + self.c1 * (np.outer(self.pc, self.pc)
                               + (1 - hsig) * self.cc * (2 - self.cc) * self.C)
                  + self.cmu * rank_mu)
        self.sigma *= math.exp((self.cs / self.damps) * (np.linalg.norm(self.ps) / self.chin - 1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, required=True, help="the search's seed")
    parser.add_argument("--evals", type=int, default=3000, help="episodes in all")
    parser.add_argument("--out", required=True, help="prefix: PREFIX.jsonl (a row per "
                        "generation), PREFIX.held.jsonl (every held step, with its reals), "
                        "PREFIX.reals (the best, for strider replay --reals)")
    parser.add_argument("--config", default=os.path.join(ROOT, "configs", "quick-evodyn.toml"),
                        help="the EvoDyn-mode configuration every replay starts from "
                        "(default: configs/quick-evodyn.toml); the watch of 2 s is added")
    parser.add_argument("--set", action="append", default=[], help="KEY=VALUE for replay")
    parser.add_argument("--strider", default=os.path.join(ROOT, "build", "src", "app", "strider"),
                        help="the strider binary (default: the build folder's)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="episodes replayed at once (default: one per core)")
    parser.add_argument("--sigma", type=float, default=1.0, help="CMA-ES's first step size")
    parser.add_argument("--unbounded", action="store_true",
                        help="let A, k and δ leave the chromosome's ranges, which evolution "
                        "keeps them in (A beyond ±35 N·m is then clamped at τ_max, k above "
                        "4π rad/s aliases at 20 updates per second)")
    parser.add_argument("--amplitude-bound", type=float, default=35.0,
                        help="bounded, A_i stays within ± this, N·m (default 35: the "
                        "chromosome's range at τ_max = 70, evodyn.amplitude_share 0.5)")
    parser.add_argument("--objective", choices=["step", "fitness", "step+fitness", "walk"],
                        default="step",
                        help="what CMA-ES maximises: step, the score aimed at a held step "
                        "(score_of); fitness, the episode's own F (Eq. 8 under the --set "
                        "keys), as evolution ranks it; step+fitness, the score plus "
                        "clip(F / 2000, ±1) weighted by up¹⁶ as the step is, to ask for a "
                        "held step that F values; walk, upright time plus steps ahead and "
                        "distance (walk_of), for a gait of many steps")
    parser.add_argument("--shared-frequency", action="store_true",
                        help="every k_i the left hip pitch's: one rhythm for all 14 DOFs")
    parser.add_argument("--replay-option", action="append", default=[],
                        help="an option passed to every replay, written with '=': "
                        "--replay-option=--stepper=world")
    args = parser.parse_args()
    if args.evals < 16 or args.sigma <= 0 or args.workers < 1 or not args.amplitude_bound > 0:
        parser.error("--evals must be at least 16 (one generation), --sigma and "
                     "--amplitude-bound above 0, and --workers at least 1")

    episodes = Episodes(args)
    try:
        probe = episodes.run(np.zeros(6 * DOFS))  # also checks the config before the search
    except ReplayFailed as e:
        if e.code == 2:  # a bad --config or --set: replay's own line, nothing written
            parser.exit(2, f"{e}\n")
        raise
    except OSError as e:
        parser.error(f"--strider {args.strider}: {e.strerror}")
    duration_s = probe["duration_s"] if probe["termination"] == "time_limit" else None
    if duration_s is None:
        sys.exit("open_loop_probe: the torque-free biped does not stand to T under this "
                 "reading; the probe assumes it does")
    rng = np.random.default_rng(args.seed)
    es = Cmaes(3 * DOFS, args.sigma, rng, lam=16)
    best = (-math.inf, None, None)
    with open(args.out + ".jsonl", "w") as log, open(args.out + ".held.jsonl", "w") as found:
        while episodes.count + es.lam <= args.evals:
            xs = es.ask()
            reals = [reals_from(x, not args.unbounded, args.amplitude_bound, args.shared_frequency)
                     for x in xs]
            results = episodes.many(reals)
            scores = [objective(args.objective, r, duration_s) for r in results]
            es.tell(scores)
            i = int(np.argmax(scores))
            if scores[i] > best[0]:
                best = (scores[i], reals[i], results[i])
            held = 0
            for j, r in enumerate(results):
                if held_step(r):
                    held += 1
                    found.write(json.dumps({"eval": episodes.count - es.lam + j + 1,
                                            "score": scores[j], "reals": list(reals[j]),
                                            "episode": r}) + "\n")
            row = {"generation": es.generation, "evals": episodes.count,
                   "best_score": scores[i], "mean_score": float(np.mean(scores)),
                   "held_steps": held, "sigma": es.sigma, "best": results[i]}
            log.write(json.dumps(row) + "\n")
            log.flush()
            found.flush()
            print(f"gen {es.generation:4d} evals {episodes.count:5d} best {scores[i]:.3f} "
                  f"(overall {best[0]:.3f}) mean {np.mean(scores):.3f} held {held} "
                  f"sigma {es.sigma:.3f}", flush=True)
    with open(args.out + ".reals", "w") as f:
        f.write(f"# open_loop_probe.py --seed {args.seed}: score {best[0]:.4f}\n")
        f.write("".join(f"{r!r}\n" for r in best[1]))
    shutil.rmtree(episodes.work, ignore_errors=True)
    print(json.dumps({"score": best[0], "episode": best[2]}))


if __name__ == "__main__":
    try:
        main()
    except ReplayFailed as failed:
        sys.exit(f"open_loop_probe: strider replay failed: {failed}")
