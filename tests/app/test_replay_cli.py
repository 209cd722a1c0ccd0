"""`strider replay` and `strider bench physics` run as a user runs them (real ODE episodes)."""

import json
import os
import subprocess
import tempfile
import unittest

import h5py

STRIDER = os.environ["STRIDER_BIN"]
KEYS = ["fitness", "steps", "duration_s", "distance_m", "mean_speed_mps", "energy_j",
        "termination", "fell", "blew_up", "state_hash"]


def strider(*args):
    return subprocess.run([STRIDER, *args], capture_output=True, text=True, timeout=300)


class ReplayTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)
        self.program = os.path.join(self.dir.name, "p.txt")
        out = strider("program", "random", "--layout", "ode", "--seed", "11")
        self.assertEqual(out.returncode, 0, out.stderr)
        with open(self.program, "w") as f:
            f.write(out.stdout)

    def replay(self, *args):
        out = strider("replay", "--program", self.program, "--json", *args)
        self.assertEqual(out.returncode, 0, out.stderr)
        return json.loads(out.stdout)

    def refused(self, *args, path=None):
        out = strider("replay", "--program", path or self.program, "--json", *args)
        self.assertEqual(out.returncode, 2, out.stdout + out.stderr)
        self.assertEqual(out.stdout, "")
        lines = out.stderr.splitlines()
        self.assertEqual(len(lines), 1, out.stderr)
        self.assertTrue(lines[0].startswith("strider: "), lines[0])
        return lines[0]

    def test_json_has_every_key_with_sensible_values(self):
        r = self.replay()
        self.assertEqual(list(r), KEYS)
        self.assertGreater(r["steps"], 0)
        self.assertLessEqual(r["steps"], 4000)
        self.assertAlmostEqual(r["duration_s"], r["steps"] * 0.009, places=9)
        self.assertIn(r["termination"], ["time_limit", "fall", "energy", "early_stop", "blow_up"])
        self.assertEqual(len(r["state_hash"]), 16)
        int(r["state_hash"], 16)

    def test_same_program_gives_the_same_result(self):
        self.assertEqual(self.replay(), self.replay())

    def test_idle_program_stands_for_a_long_replay_without_budget(self):
        idle = os.path.join(self.dir.name, "idle.txt")
        with open(idle, "w") as f:
            f.write("# layout: ode\n")
        out = strider("replay", "--program", idle, "--json", "--seconds", "60", "--no-budget")
        self.assertEqual(out.returncode, 0, out.stderr)
        r = json.loads(out.stdout)
        self.assertEqual(r["termination"], "time_limit")
        self.assertEqual(r["steps"], round(60 / 0.009))
        self.assertFalse(r["fell"])

    def test_world_stepper_and_half_step_run_as_long_as_asked(self):
        idle = os.path.join(self.dir.name, "idle.txt")
        with open(idle, "w") as f:
            f.write("# layout: ode\n")
        runs = {}
        for name, args in {"world": ["--stepper", "world"], "half": ["--dt", "0.0045"]}.items():
            out = strider("replay", "--program", idle, "--json", "--seconds", "2", "--no-budget",
                          *args)
            self.assertEqual(out.returncode, 0, out.stderr)
            runs[name] = json.loads(out.stdout)
        self.assertEqual(runs["world"]["steps"], round(2 / 0.009))
        self.assertEqual(runs["half"]["steps"], round(2 / 0.0045))
        self.assertEqual(runs["half"]["termination"], "time_limit")
        self.assertNotEqual(runs["world"]["state_hash"], runs["half"]["state_hash"])

    def test_record_writes_an_h5md_trajectory(self):
        path = os.path.join(self.dir.name, "traj.h5")
        r = self.replay("--record", path, "--record-every", "2")
        with h5py.File(path, "r") as f:
            n = r["steps"] // 2
            self.assertEqual(f["observables/joint_angles/value"].shape, (n, 26))
            self.assertEqual(f["observables/left_foot/value"].shape, (n, 3))
            self.assertEqual(list(f["observables/pelvis/step"][:3]), [2, 4, 6][:n])
            self.assertEqual(f.attrs["model"], "humanoid26")
            self.assertIn("program", f.attrs)

    def test_refuses_a_program_for_the_evodyn_layout(self):
        path = os.path.join(self.dir.name, "evodyn.txt")
        with open(path, "w") as f:
            f.write("# layout: evodyn\n1 2 1 15\n")
        self.assertIn("layout evodyn", self.refused(path=path))

    def test_refuses_a_step_length_of_zero_or_less(self):
        self.refused("--dt", "0")
        self.refused("--dt", "-0.01")

    def test_refuses_an_unknown_model(self):
        self.assertIn("model.name", self.refused("--set", "model.name=robot9"))

    def test_refuses_an_unwritable_record_path_and_writes_nothing(self):
        path = os.path.join(self.dir.name, "missing", "traj.h5")
        self.refused("--record", path)
        self.assertFalse(os.path.exists(os.path.dirname(path)))

    def test_refuses_bad_seconds_and_missing_program(self):
        self.refused("--seconds", "0")
        self.refused(path=os.path.join(self.dir.name, "nope.txt"))


class BenchTest(unittest.TestCase):
    def test_physics_bench_reports_both_speeds_and_reaches_the_same_states(self):
        out = strider("bench", "physics", "--episodes", "2", "--json")
        self.assertEqual(out.returncode, 0, out.stderr)
        r = json.loads(out.stdout)
        self.assertGreater(r["episode_steps_per_s"], 0)
        self.assertGreater(r["bare_steps_per_s"], 0)
        self.assertAlmostEqual(r["ratio"], r["episode_steps_per_s"] / r["bare_steps_per_s"])
        self.assertEqual(r["same_final_state"], 2)


if __name__ == "__main__":
    unittest.main()
