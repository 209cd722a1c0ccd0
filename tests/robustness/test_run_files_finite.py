"""Tiny `strider evolve` runs under random valid configs, both modes: every number a run
file stores is finite, and its blow-up counts agree with its terminations."""

import os
import random
import subprocess
import tempfile
import unittest

import h5py
import numpy as np

STRIDER = os.environ["STRIDER_BIN"]
CONFIGS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "configs")
SEED = int(os.environ.get("STRIDER_ROBUSTNESS_SEED", "1"))
BLOW_UP = 4  # sim::Termination::blow_up

# Small runs (tests/app/test_evolve_cli.py's sizes): P = 8, 30 tournaments or 3 generations.
ODE_SMALL = ["--set", "population.size=8", "--set", "run.tournaments=30",
             "--set", "run.stats_interval=10", "--set", "run.checkpoint_interval=10",
             "--set", "population.initial_length=32"]
EVODYN_SMALL = ["--config", os.path.join(CONFIGS, "quick-evodyn.toml"),
                "--set", "population.size=8", "--set", "run.generations=3",
                "--set", "run.stats_interval=4", "--set", "run.checkpoint_interval=8",
                "--set", "population.initial_length=32"]


def uniform(lo, hi):
    return lambda rng: rng.uniform(lo, hi)


def log_uniform(lo, hi):
    return lambda rng: float(np.exp(rng.uniform(np.log(lo), np.log(hi))))


# Keys of the episode, each with a draw inside its allowed range (strider config show);
# T and the solver work stay small so that a run takes seconds.
EPISODE_KEYS = {
    "world.stepper": lambda rng: rng.choice(['"quick"', '"world"']),
    "world.quick_iterations": lambda rng: rng.randint(1, 60),
    "world.gravity": uniform(-100.0, 100.0),
    "world.erp": uniform(0.0, 1.0),
    "world.cfm": log_uniform(1e-12, 1.0),
    "world.motor_erp": uniform(0.0, 1.0),
    "world.motor_slack": uniform(0.0, 1.0),
    "world.contact.friction": uniform(0.0, 100.0),
    "world.contact.surface_layer": uniform(0.0, 0.1),
    "world.contact.max_points": lambda rng: rng.randint(1, 64),
    "model.height": uniform(0.5, 2.5),
    "model.mass": uniform(5.0, 500.0),
    "model.foot_inertia_scale": log_uniform(1.0, 1000.0),
    "model.joint_range_scale": uniform(0.05, 1.0),
    "model.stance_width_scale": uniform(0.05, 2.0),
    "termination.duration_s": uniform(0.1, 2.0),
    "termination.speed_cap": log_uniform(0.5, 1e6),
    "sensors.moving_average": lambda rng: rng.randint(1, 200),
    "control.interval_steps": lambda rng: rng.randint(1, 100),
}
ODE_KEYS = {
    "world.dt": uniform(0.001, 0.05),
    "control.kappa": log_uniform(1e-3, 1000.0),
    "control.motor_signal": lambda rng: rng.choice(['"dead_band"', '"literal"']),
    "control.motor_speed": log_uniform(1e-3, 1000.0),
    "control.max_torque": log_uniform(1e-3, 10000.0),
    "termination.energy_budget": log_uniform(1e-3, 1e12),
    "termination.early_stop_fc": log_uniform(1e-3, 1e12),
    "fitness.function": lambda rng: rng.choice(['"eq5"', '"eq8"']),
}
EVODYN_KEYS = {
    "world.dt": uniform(0.0005, 0.02),
    "evodyn.max_torque": log_uniform(1e-3, 10000.0),
    "evodyn.joint_friction": uniform(0.0, 100.0),
    "evodyn.roll_friction": uniform(0.0, 100.0),
    "evodyn.fall_com_height": uniform(0.0, 10.0),
    "evodyn.upper_body_below_waist": lambda rng: rng.choice(["true", "false"]),
    "sensors.touch": lambda rng: rng.choice(["true", "false"]),
    "evodyn.rate_crossing_s": log_uniform(0.01, 10000.0),
    "evodyn.amplitude_share": uniform(1e-3, 1.0),
}


def random_overrides(rng, keys):
    out = []
    for name, draw in keys.items():
        value = draw(rng)
        out += ["--set", f"{name}={value!r}" if isinstance(value, float) else f"{name}={value}"]
    return out


def non_finite(f):
    """Every place in the file that holds a NaN or an Inf: datasets (each float field of a
    compound table), attributes of the file, its groups and its datasets."""
    found = []

    def check(where, value):
        a = np.asarray(value)
        if a.dtype.names:
            for field in a.dtype.names:
                check(f"{where}[{field}]", a[field])
        elif a.dtype.kind in "fc" and not np.all(np.isfinite(a)):
            found.append(where)

    def visit(name, obj):
        for key, value in obj.attrs.items():
            check(f"{name}@{key}", value)
        if isinstance(obj, h5py.Dataset):
            check(name, obj[()])

    visit("/", f)
    f.visititems(visit)
    return found


class RunFilesFiniteTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)

    def evolve(self, name, args):
        out = os.path.join(self.dir.name, name)
        r = subprocess.run([STRIDER, "evolve", "--out", out, *args],
                           capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, f"{args}\n{r.stderr}")
        return out

    def check_file(self, out, args):
        with h5py.File(out, "r") as f:
            self.assertEqual(non_finite(f), [], f"non-finite numbers stored; config: {args}")
            blow_ups = 0
            for k in f["demes"]:
                stats = f[f"demes/{k}/stats"][:]
                self.assertEqual(list(stats["blow_ups"]), list(stats["terminations_blow_up"]),
                                 f"deme {k}: blow_ups and terminations_blow_up disagree; {args}")
                self.assertTrue(np.all(np.diff(stats["blow_ups"]) >= 0), "cumulative counts")
                champions = f[f"demes/{k}/champions"][:]
                self.assertEqual(list(champions["blew_up"]),
                                 list((champions["termination"] == BLOW_UP).astype(np.uint8)))
                blow_ups += int(stats["blow_ups"][-1])
            return blow_ups

    def run_random(self, mode, small, keys, runs):
        rng = random.Random(f"{SEED}-{mode}")
        for i in range(runs):
            args = [*small, *random_overrides(rng, {**EPISODE_KEYS, **keys}),
                    "--set", f"run.seed={rng.randint(0, 2**63 - 1)}"]
            with self.subTest(mode=mode, run=i):
                self.check_file(self.evolve(f"{mode}-{i}.h5", args), args)

    def test_ode_mode_runs_under_random_configs_store_only_finite_numbers(self):
        self.run_random("ode", ODE_SMALL, ODE_KEYS, 3)

    def test_evodyn_mode_runs_under_random_configs_store_only_finite_numbers(self):
        self.run_random("evodyn", EVODYN_SMALL, EVODYN_KEYS, 3)

    def test_runs_that_blow_up_store_finite_numbers_and_count_every_blow_up(self):
        # A speed cap no falling body stays under: most episodes end as blow-ups.
        for mode, small in [("ode", ODE_SMALL), ("evodyn", EVODYN_SMALL)]:
            args = [*small, "--set", "termination.speed_cap=0.05",
                    "--set", "termination.duration_s=1.0"]
            with self.subTest(mode=mode):
                blow_ups = self.check_file(self.evolve(f"{mode}-blow-up.h5", args), args)
                self.assertGreater(blow_ups, 0, "the cap makes blow-ups")


if __name__ == "__main__":
    unittest.main()
