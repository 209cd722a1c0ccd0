"""`strider replay` and `strider bench physics` run as a user runs them (real episodes, ODE
and EvoDyn mode)."""

import json
import math
import os
import subprocess
import tempfile
import unittest

import h5py
import numpy as np

STRIDER = os.environ["STRIDER_BIN"]
CONFIGS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "configs")
KEYS = ["fitness", "steps", "duration_s", "distance_m", "mean_speed_mps", "energy_j",
        "termination", "fell", "blew_up", "state_hash", "first_step_ahead_s",
        "weight_over_foot_s", "foot_lifts", "max_foot_lift_m", "foot_lifts_ahead", "step_lengths_m", "weight_shifts_m", "fell_after_t_s",
        "xcom_margin_at_end_m"]
LIFT_M, LANDED_M, AHEAD_M = 0.02, 0.005, 0.05  # sim/foot_lifts.hpp


def strider(*args):
    return subprocess.run([STRIDER, *args], capture_output=True, text=True, timeout=300)


def check_skeleton(test, path, bodies, joints):
    """The stick figure of a recorded trajectory (docs/trajectory-format.md): `bodies` body
    names and `joints` joint names, positions that fit the robot at every sample."""
    with h5py.File(path, "r") as f:
        names = list(f["body_names"].asstr()[()])
        joint_names = list(f["joint_names"].asstr()[()])
        pairs = f["joint_bodies"][()]
        test.assertEqual(len(names), bodies)
        test.assertEqual(len(joint_names), joints)
        test.assertEqual(f["joint_bodies"].dtype, np.int64)
        test.assertEqual(pairs.shape, (joints, 2))
        test.assertEqual(f["joint_bodies"].attrs["columns"], "parent, child")
        # Each joint joins two bodies of its own side, the parent nearer the pelvis.
        for j, name in enumerate(joint_names):
            parent, child = names[pairs[j, 0]], names[pairs[j, 1]]
            test.assertNotEqual(parent, child)
            if name.startswith(("left_", "right_")):
                side = name.split("_")[0]
                test.assertTrue(child.startswith(side + "_"), (name, child))
        knee = joint_names.index("left_knee")
        test.assertEqual([names[b] for b in pairs[knee]], ["left_thigh", "left_shank"])
        hip = joint_names.index("right_hip")
        test.assertEqual([names[b] for b in pairs[hip]], ["pelvis", "right_thigh"])

        obs = f["observables"]
        n = len(obs["pelvis/step"])
        test.assertGreater(n, 10)
        body_positions = obs["body_positions/value"][()]
        anchors = obs["joint_anchors/value"][()]
        test.assertEqual(body_positions.shape, (n, bodies, 3))
        test.assertEqual(anchors.shape, (n, joints, 3))
        for group in ("body_positions", "joint_anchors"):
            test.assertEqual(obs[group + "/value"].dtype, np.float64)
            test.assertEqual(obs[group + "/value"].attrs["unit"], "m")
            test.assertTrue(np.array_equal(obs[group + "/step"][()], obs["pelvis/step"][()]))
            test.assertTrue(np.array_equal(obs[group + "/time"][()], obs["pelvis/time"][()]))
        # The bodies with their own observables are the same numbers.
        for body in ("pelvis", "left_foot", "right_foot"):
            test.assertTrue(np.array_equal(body_positions[:, names.index(body)],
                                           obs[body + "/value"][()]), body)
        # Each anchor sits next to both its bodies, at every sample, and moves with them:
        # it is fixed in the parent (exactly) and in the child up to the joint's error,
        # which under load (an ankle carrying the robot) reaches about a centimetre.
        parent_offset = anchors - body_positions[:, pairs[:, 0]]
        child_offset = anchors - body_positions[:, pairs[:, 1]]
        for offset, slack in ((parent_offset, 1e-9), (child_offset, 0.02)):
            distance = np.linalg.norm(offset, axis=2)  # (n, joints)
            test.assertLess(distance.max(), 0.5)
            test.assertLess(np.ptp(distance, axis=0).max(), slack)
        # The robot moved, so the rigid distances above were tested on a moving figure.
        test.assertGreater(np.ptp(anchors[:, :, 2], axis=0).max(), 0.01)
        # A foot flagged on the ground is down: its foot (or toe) body is near the ground.
        # (Contacts are credited by the body that touches, not by where they are.)
        contact = obs["foot_contact/value"][()].astype(bool)
        for column, side in enumerate(("left", "right")):
            low = np.min([body_positions[:, b, 2] for b, name in enumerate(names)
                          if name.startswith(side + "_") and ("foot" in name or "toe" in name)],
                         axis=0)
            test.assertTrue(np.all(low[contact[:, column]] < 0.1), side)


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

    def test_foot_lifts_are_the_recorded_feet_heights(self):
        # The lifts and the highest lift, recomputed from the recorded feet (every step;
        # the first sample, after one step, stands in for the start height).
        path = os.path.join(self.dir.name, "traj.h5")
        found, leaned = False, 0.0
        for seed in range(11, 31):
            out = strider("program", "random", "--layout", "ode", "--seed", str(seed))
            with open(self.program, "w") as f:
                f.write(out.stdout)
            r = self.replay("--record", path)
            with h5py.File(path, "r") as f:
                feet = [f["observables/%s_foot/value" % side][:] for side in ("left", "right")]
                com_y = f["observables/centre_of_mass/value"][:, 1]
            # touchdowns: (sample, side, step length, weight shift when the foot rose)
            lifts, highest, touchdowns = 0, 0.0, []
            down = []  # per foot and sample: no lift in progress and within 5 mm
            for side, other in ((0, 1), (1, 0)):
                z = feet[side][:, 2]
                up, shift = False, None
                down.append([])
                for i, rise in enumerate(z - z[0]):
                    highest = max(highest, rise)
                    if not up and rise >= LIFT_M:
                        up = True
                        mid = (feet[0][i, 1] + feet[1][i, 1]) / 2
                        toward = feet[other][i, 1] - mid
                        shift = (com_y[i] - mid) if toward > 0 else (mid - com_y[i]) if toward < 0 else 0.0
                    elif up and rise <= LANDED_M:
                        up, lifts = False, lifts + 1
                        touchdowns.append((i, side, feet[side][i, 0] - feet[other][i, 0], shift))
                    down[side].append(not up and rise <= LANDED_M)
            self.assertEqual(r["foot_lifts"], lifts, seed)
            self.assertAlmostEqual(r["max_foot_lift_m"], highest, delta=1e-3)
            # In the order they happened (the left foot first within one step).
            lengths = [length for _, _, length, _ in sorted(touchdowns)]
            self.assertEqual(len(r["step_lengths_m"]), lifts, seed)
            for got, want in zip(r["step_lengths_m"], lengths):
                self.assertAlmostEqual(got, want, places=9, msg=seed)
            # Each lift's weight shift, where the centre of mass was when the foot rose.
            shifts = [shift for _, _, _, shift in sorted(touchdowns)]
            self.assertEqual(len(r["weight_shifts_m"]), lifts, seed)
            for got, want in zip(r["weight_shifts_m"], shifts):
                self.assertAlmostEqual(got, want, places=9, msg=seed)
            self.assertEqual(r["foot_lifts_ahead"], sum(length > AHEAD_M for length in lengths), seed)
            # The first step forward's time: sample i is after step i + 1.
            ahead = [i for i, _, length, _ in sorted(touchdowns) if length > AHEAD_M]
            if ahead:
                self.assertAlmostEqual(r["first_step_ahead_s"], (ahead[0] + 1) * 0.009, places=9)
            else:
                self.assertIsNone(r["first_step_ahead_s"], seed)
            # The weight over a foot: every step with both feet down, by how far the
            # centre of mass had gone from their midpoint toward one, capped at 1.
            over = 0.0
            for i in range(len(com_y)):
                half = abs(feet[0][i, 1] - feet[1][i, 1]) / 2
                if down[0][i] and down[1][i] and half > 0:
                    mid = (feet[0][i, 1] + feet[1][i, 1]) / 2
                    over += min(1.0, abs(com_y[i] - mid) / half)
            # (The first sample stands in for the start heights: a step may differ.)
            self.assertAlmostEqual(r["weight_over_foot_s"], over * 0.009, delta=0.02, msg=seed)
            self.assertLessEqual(r["weight_over_foot_s"], r["duration_s"] + 1e-9)
            leaned = max(leaned, r["weight_over_foot_s"])
            found = found or lifts > 0
        self.assertTrue(found, "no random program of 20 lifted a foot: the test saw only zeros")
        self.assertGreater(leaned, 0.1, "no random program leaned over a foot")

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

    def test_perturbations_push_scale_the_mass_and_the_friction(self):
        idle = os.path.join(self.dir.name, "idle.txt")
        with open(idle, "w") as f:
            f.write("# layout: ode\n")

        def run(*args):
            out = strider("replay", "--program", idle, "--json", "--seconds", "6", "--no-budget",
                          *args)
            self.assertEqual(out.returncode, 0, out.stderr)
            return json.loads(out.stdout)

        plain = run()
        self.assertEqual(plain["termination"], "time_limit")
        # Scales of 1 and a push after the end change nothing, bit for bit.
        for args in (["--mass-scale", "1"], ["--friction-scale", "1"], ["--push", "7:400,0"]):
            self.assertEqual(run(*args)["state_hash"], plain["state_hash"], args)
        # 400 N for 0.1 s on the torso topples the statue, forward or sideways.
        forward = run("--push", "2:400,0")
        self.assertTrue(forward["fell"])
        self.assertGreater(forward["distance_m"], 0.2)
        self.assertTrue(run("--push", "2:0,400")["fell"])
        self.assertLess(forward["steps"], plain["steps"])
        # The same push the other way: it falls backwards.
        self.assertLess(run("--push", "2:-400,0")["distance_m"], -0.1)
        # A heavier robot and a slipperier floor are other episodes.
        self.assertNotEqual(run("--mass-scale", "1.05")["state_hash"], plain["state_hash"])
        self.assertNotEqual(run("--friction-scale", "0.7")["state_hash"], plain["state_hash"])

    def test_refuses_bad_perturbations(self):
        self.assertIn("T:FX,FY", self.refused("--push", "5:200"))
        self.assertIn("T:FX,FY", self.refused("--push", "soon:1,0"))
        self.assertIn("[0, 86400]", self.refused("--push", "-1:1,0"))
        self.assertIn("100000 N", self.refused("--push", "1:1e6,0"))
        self.assertIn("[0.1, 10]", self.refused("--mass-scale", "0"))
        self.assertIn("[0, 100]", self.refused("--friction-scale", "-1"))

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
        # 15 bodies; per leg hip, knee, ankle, toe, then waist, neck, per arm shoulder, elbow.
        check_skeleton(self, path, bodies=15, joints=14)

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


class EvoDynReplayTest(unittest.TestCase):
    """One EvoDyn-mode episode (§3.2) from a program and a file of its 84 reals."""

    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)
        self.program = self.path("e.txt")
        out = strider("program", "random", "--layout", "evodyn", "--seed", "11")
        self.assertEqual(out.returncode, 0, out.stderr)
        with open(self.program, "w") as f:
            f.write(out.stdout)
        # No torque at all: A_i = 0 and every rate 0.
        self.zeros = self.reals_file("zeros.txt", [0.0] * 84)
        # A_1…A_14, k_1…k_14, δ_1…δ_14, then their rates c, within evodyn_real_ranges().
        values = [(-1) ** i * 3.5 for i in range(14)] + [2 * math.pi] * 14 + [0.5] * 14
        self.some = self.reals_file("some.txt", values + [1.0] * 42)

    def path(self, name):
        return os.path.join(self.dir.name, name)

    def reals_file(self, name, values):
        with open(self.path(name), "w") as f:
            f.write("# A_1 … A_14, k_1 … k_14, δ_1 … δ_14, then c of each\n\n")
            for x in values:
                f.write("%r  # a comment after the number\n" % x)
        return self.path(name)

    def replay(self, reals, *args):
        out = strider("replay", "--program", self.program, "--reals", reals, "--config",
                      os.path.join(CONFIGS, "paper-evodyn.toml"), "--json", *args)
        self.assertEqual(out.returncode, 0, out.stderr)
        return json.loads(out.stdout)

    def refused(self, *args):
        out = strider("replay", "--program", self.program, "--json", *args)
        self.assertEqual(out.returncode, 2, out.stdout + out.stderr)
        self.assertEqual(out.stdout, "")
        lines = out.stderr.splitlines()
        self.assertEqual(len(lines), 1, out.stderr)
        return lines[0]

    def test_without_torques_the_biped_falls_after_455_steps(self):
        r = self.replay(self.zeros)
        self.assertEqual(list(r), KEYS)
        self.assertEqual(r["termination"], "fall")
        self.assertTrue(r["fell"])
        self.assertEqual(r["steps"], 455)
        self.assertAlmostEqual(r["duration_s"], 455 * 0.002, places=9)
        self.assertEqual(r["energy_j"], 0.0)

    def test_a_fall_in_the_watch_after_t_is_reported_and_forfeits(self):
        # The torque-free collapse (a fall at 0.91 s) stopped by T = 0.5 s, then watched;
        # the feet start 0.5 m ahead so that Eq. 8 is positive.
        t = ("--set", "termination.duration_s=0.5", "--set", "model.start_x=0.5")
        at_t = self.replay(self.zeros, *t)
        self.assertEqual(at_t["termination"], "time_limit")
        self.assertIsNone(at_t["fell_after_t_s"])
        self.assertGreater(at_t["fitness"], 0.0)
        watched = self.replay(self.zeros, *t, "--set", "fitness.fall_watch_s=1", "--set",
                              "fitness.fall_forfeit=0.5")
        self.assertAlmostEqual(watched["fell_after_t_s"], 455 * 0.002, places=9)
        self.assertEqual(watched["termination"], "time_limit")
        self.assertEqual(watched["steps"], 250)
        self.assertEqual(watched["state_hash"], at_t["state_hash"])
        self.assertAlmostEqual(watched["fitness"], 0.5 * at_t["fitness"], places=12)

    def test_an_end_that_could_not_stop_is_reported_and_forfeits_when_asked(self):
        # The torque-free collapse stopped by T: at 0.3 s it stands on its soles, at
        # 0.85 s (0.06 s before the fall) its XCoM is past them.
        start = ("--set", "model.start_x=0.5", "--set", "fitness.fall_forfeit=0.5")
        early = self.replay(self.zeros, *start, "--set", "termination.duration_s=0.3")
        self.assertGreater(early["xcom_margin_at_end_m"], 0.05)
        late = ("--set", "termination.duration_s=0.85", *start)
        tipping = self.replay(self.zeros, *late)
        self.assertEqual(tipping["termination"], "time_limit")
        self.assertLess(tipping["xcom_margin_at_end_m"], 0.0)
        self.assertGreater(tipping["fitness"], 0.0)
        asked = self.replay(self.zeros, *late, "--set", "fitness.balanced_end=true")
        self.assertEqual(asked["state_hash"], tipping["state_hash"])
        self.assertAlmostEqual(asked["fitness"], 0.5 * tipping["fitness"], places=12)
        out = strider("replay", "--program", self.program, "--reals", self.zeros, "--config",
                      os.path.join(CONFIGS, "paper-evodyn.toml"), *late)
        self.assertIn("at the end   XCoM", out.stdout)
        self.assertIn("outside the feet's support\n", out.stdout)  # the key is off
        out = strider("replay", "--program", self.program, "--reals", self.zeros, "--config",
                      os.path.join(CONFIGS, "paper-evodyn.toml"), *late, "--set",
                      "fitness.balanced_end=true")
        self.assertIn("outside the feet's support (fitness.balanced_end: F as for a fall)",
                      out.stdout)
        # A fall has no end to read.
        self.assertIsNone(self.replay(self.zeros)["xcom_margin_at_end_m"])

    def test_torques_use_energy_and_the_episode_repeats_exactly(self):
        r = self.replay(self.some)
        self.assertGreater(r["energy_j"], 0.0)
        self.assertFalse(r["blew_up"])
        self.assertLessEqual(r["steps"], 10000)  # T = 20 s at dt = 0.002 s
        self.assertEqual(self.replay(self.some), r)
        self.assertNotEqual(r["state_hash"], self.replay(self.zeros)["state_hash"])

    def test_the_mode_alone_gives_evodyns_defaults(self):
        out = strider("replay", "--program", self.program, "--reals", self.zeros, "--set",
                      "run.mode=evodyn", "--json")
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertEqual(json.loads(out.stdout), self.replay(self.zeros))

    def test_record_keeps_the_reals_with_the_trajectory(self):
        path = self.path("traj.h5")
        r = self.replay(self.zeros, "--record", path)
        with h5py.File(path, "r") as f:
            self.assertEqual(f.attrs["model"], "biped14")
            self.assertEqual(f["observables/joint_angles/value"].shape, (r["steps"], 14))
            self.assertTrue(f.attrs["program"].startswith("# strider program\n# layout: evodyn"))
            self.assertEqual([float(x) for x in f.attrs["reals"].split()], [0.0] * 84)

    def test_record_draws_the_biped_as_a_stick_figure(self):
        path = self.path("traj.h5")
        r = self.replay(self.some, "--record", path, "--record-every", "5")
        # Pelvis, upper body, per leg thigh, shank, foot; per leg hip, knee, ankle, and waist.
        check_skeleton(self, path, bodies=8, joints=7)
        with h5py.File(path, "r") as f:
            self.assertEqual(len(f["observables/body_positions/step"]), r["steps"] // 5)
            self.assertIn("upper_body", list(f["body_names"].asstr()[()]))

    def test_refuses_missing_wrong_or_unneeded_reals(self):
        evodyn = ["--set", "run.mode=evodyn"]
        missing = self.refused(*evodyn)
        self.assertIn("needs the 84 reals", missing)
        self.assertIn("--reals FILE, or '# real NAME = VALUE' lines in " + self.program, missing)
        self.assertIn("ODE mode has no reals", self.refused("--reals", self.zeros))
        short = self.reals_file("short.txt", [0.0] * 83)
        self.assertIn("needs 84 reals", self.refused("--reals", short, *evodyn))
        bad = self.path("bad.txt")
        with open(bad, "w") as f:
            f.write("1.0\n2,5\n")
        self.assertIn("bad.txt:2: '2,5' is not a number", self.refused("--reals", bad, *evodyn))
        self.assertIn("nope.txt", self.refused("--reals", self.path("nope.txt"), *evodyn))
        ode = self.path("ode.txt")
        with open(ode, "w") as f:
            f.write("# layout: ode\n")
        out = strider("replay", "--program", ode, "--reals", self.zeros, *evodyn)
        self.assertEqual(out.returncode, 2)
        self.assertIn("layout evodyn", out.stderr)


class BenchTest(unittest.TestCase):
    def test_physics_bench_reports_both_speeds_and_reaches_the_same_states(self):
        for model in ["humanoid26", "biped14"]:
            out = strider("bench", "physics", "--episodes", "2", "--json", "--model", model)
            self.assertEqual(out.returncode, 0, out.stderr)
            r = json.loads(out.stdout)
            self.assertEqual(r["model"], model)
            self.assertGreater(r["episode_steps_per_s"], 0)
            self.assertGreater(r["bare_steps_per_s"], 0)
            self.assertAlmostEqual(r["ratio"], r["episode_steps_per_s"] / r["bare_steps_per_s"])
            self.assertEqual(r["same_final_state"], 2)

    SMALL = ["--set", "population.size=8", "--set", "population.initial_length=32",
             "--set", "termination.duration_s=2"]

    def prefix_reuse(self, *args):
        out = strider("bench", "prefix-reuse", "--json", *args, *self.SMALL)
        self.assertEqual(out.returncode, 0, out.stderr)
        return json.loads(out.stdout)

    def test_prefix_reuse_of_copies_is_their_whole_episode(self):
        # No crossover and no mutation: every child is its parent, episode and all.
        r = self.prefix_reuse("--tournaments", "10", "--set", "evolution.crossover=0",
                              "--set", "evolution.mutation=0")
        self.assertEqual(r["mode"], "ode")
        self.assertEqual(r["all"]["children"], 20)
        self.assertEqual(r["all"]["divergence_update"]["never"], 20)
        for m in (1, 10, 50):
            self.assertEqual(r["all"][f"saved_share_every_{m}"], 1.0)
        self.assertEqual(r["all"]["saved_share_whole_episodes"], 1.0)
        self.assertEqual(r["changed"]["children"], 0)

    def test_prefix_reuse_counts_every_child_once_in_both_modes(self):
        for mode, args, children in [("ode", ["--tournaments", "20"], 40),
                                     # Two generations of P − E = 7 children.
                                     ("evodyn", ["--tournaments", "2", "--config",
                                                 os.path.join(CONFIGS, "quick-evodyn.toml"),
                                                 "--set", "termination.duration_s=1"], 14)]:
            r = self.prefix_reuse(*args)
            self.assertEqual(r["mode"], mode)
            self.assertEqual(r["skipped"], 0)
            a, c = r["all"], r["changed"]
            self.assertEqual(a["children"], children, mode)
            self.assertEqual(sum(a["divergence_update"].values()), children)
            self.assertEqual(sum(a["reusable_share"].values()), children)
            self.assertLessEqual(c["children"], a["children"])
            self.assertLessEqual(c["steps"], a["steps"])
            # A sparser snapshot never saves more; the better parent never less than parent 1.
            self.assertLessEqual(a["saved_share_every_50"], a["saved_share_every_10"])
            self.assertLessEqual(a["saved_share_every_10"], a["saved_share_every_1"])
            self.assertLessEqual(a["saved_share_first_parent"], a["saved_share_every_1"])
            self.assertLessEqual(a["saved_share_whole_episodes"], a["saved_share_every_50"])
            self.assertLessEqual(a["saved_share_every_1"], 1.0)
            self.assertGreaterEqual(a["saved_share_every_50"], 0.0)


if __name__ == "__main__":
    unittest.main()
