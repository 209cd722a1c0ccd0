"""study/open_loop_probe.py: its map from the search space to the 84 reals, its score,
its CMA-ES on a known optimum, and a short real probe of strider replay episodes that
reproduces from its seed and whose best reals replay to the score it logged."""

import hashlib
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "study"))
import open_loop_probe as probe  # noqa: E402

STRIDER = os.environ["STRIDER_BIN"]
# Screen E25's physics with 1 s episodes: a few seconds per probe.
SHORT = ["--set", "evodyn.joint_friction=35", "--set", "model.joint_range_scale=0.25",
         "--set", "termination.duration_s=1"]


def episode(duration_s=20.0, termination="time_limit", after=None, steps=(), lift=0.0,
            distance=0.0):
    return {"duration_s": duration_s, "termination": termination, "fell_after_t_s": after,
            "step_lengths_m": list(steps), "max_foot_lift_m": lift, "distance_m": distance}


class RealsFrom(unittest.TestCase):
    def test_the_origin_is_no_torque_at_one_hertz_and_phase_zero_with_no_rates(self):
        r = probe.reals_from(np.zeros(42))
        self.assertEqual(len(r), 84)
        np.testing.assert_array_equal(r[0:14], 0.0)
        np.testing.assert_allclose(r[14:28], 2 * math.pi)
        np.testing.assert_array_equal(r[28:42], 0.0)
        np.testing.assert_array_equal(r[42:84], 0.0)

    def test_the_unit_cube_spans_the_chromosomes_initial_ranges(self):
        # docs/episode.md: A in [-35, 35] N·m, k in [0, 4π] rad/s, δ in [-π, π].
        hi, lo = probe.reals_from(np.ones(42)), probe.reals_from(-np.ones(42))
        np.testing.assert_allclose(hi[[0, 14, 28]], [35.0, 4 * math.pi, math.pi])
        np.testing.assert_allclose(lo[[13, 27, 41]], [-35.0, 0.0, -math.pi])

    def test_bounded_the_reals_stay_in_the_ranges_evolution_keeps_them_in(self):
        r = probe.reals_from(np.full(42, 3.0))
        np.testing.assert_allclose(r[[0, 14, 28]], [35.0, 4 * math.pi, math.pi])

    def test_an_amplitude_bound_holds_a_and_leaves_k_and_delta_in_their_ranges(self):
        r = probe.reals_from(np.full(42, 3.0), amplitude_bound=70.0)
        np.testing.assert_allclose(r[[0, 13, 14, 28]], [70.0, 70.0, 4 * math.pi, math.pi])
        r = probe.reals_from(np.full(42, -0.5), amplitude_bound=70.0)
        np.testing.assert_allclose(r[[0, 28]], [-17.5, -0.5 * math.pi])

    def test_unbounded_they_go_past_and_a_frequency_below_zero_is_clipped_at_zero(self):
        x = np.full(42, 3.0)
        x[14] = -3.0
        r = probe.reals_from(x, bounded=False)
        np.testing.assert_allclose(r[[0, 14, 15, 28]], [105.0, 0.0, 8 * math.pi, 3 * math.pi])

    def test_a_shared_frequency_is_the_left_hip_pitchs_for_every_dof(self):
        x = np.linspace(-0.9, 0.9, 42)
        own, shared = probe.reals_from(x), probe.reals_from(x, shared_frequency=True)
        np.testing.assert_allclose(shared[14:28], np.full(14, own[14 + 6]))
        self.assertGreater(np.ptp(own[14:28]), 1.0)  # without it they differ
        np.testing.assert_array_equal(shared[:14], own[:14])
        np.testing.assert_array_equal(shared[28:], own[28:])


class Score(unittest.TestCase):
    def test_standing_still_through_the_watch_scores_one(self):
        self.assertEqual(probe.score_of(episode(), 20.0), 1.0)

    def test_a_held_step_scores_its_length_three_times_over_standing(self):
        s = probe.score_of(episode(steps=[-0.02, 0.10], lift=0.03), 20.0)
        self.assertAlmostEqual(s, 1.0 + 0.03 + 0.30)
        self.assertTrue(probe.held_step(episode(steps=[0.10])))

    def test_a_step_shorter_than_five_centimetres_is_not_a_step(self):
        self.assertEqual(probe.score_of(episode(steps=[0.049]), 20.0), 1.0)
        self.assertFalse(probe.held_step(episode(steps=[0.049])))

    def test_a_step_that_falls_in_the_watch_keeps_under_half_its_credit(self):
        late = episode(steps=[0.30], after=21.0)  # fell 1 s into the watch
        up = 21.0 / 22.0
        self.assertAlmostEqual(probe.score_of(late, 20.0), up + 0.9 * up ** 16)
        self.assertLess(up ** 16, 0.5)
        self.assertFalse(probe.held_step(late))

    def test_a_fall_before_t_counts_its_time_and_not_the_watch(self):
        fall = episode(duration_s=11.0, termination="fall", steps=[0.2])
        self.assertAlmostEqual(probe.score_of(fall, 20.0), 0.5 + 0.6 * 0.5 ** 16)

    def test_drifting_back_costs_and_is_not_a_held_step(self):
        back = episode(steps=[0.12], distance=-0.12)
        self.assertAlmostEqual(probe.score_of(back, 20.0), 1.0 + 0.36 - 0.24)
        self.assertFalse(probe.held_step(back))


class Objective(unittest.TestCase):
    def test_fitness_is_the_episodes_own_f(self):
        self.assertEqual(probe.objective("fitness", dict(episode(), fitness=-12.5), 20.0), -12.5)

    def test_step_and_fitness_adds_f_over_2000_clipped_and_weighted_as_the_step(self):
        held = dict(episode(steps=[0.10]), fitness=1000.0)
        self.assertAlmostEqual(probe.objective("step+fitness", held, 20.0), 1.3 + 0.5)
        drifting = dict(episode(steps=[0.10]), fitness=-5000.0)
        self.assertAlmostEqual(probe.objective("step+fitness", drifting, 20.0), 1.3 - 1.0)
        fall = dict(episode(duration_s=11.0, termination="fall"), fitness=1000.0)
        self.assertAlmostEqual(probe.objective("step+fitness", fall, 20.0),
                               0.5 + 0.5 * 0.5 ** 16)

    def test_walk_pays_each_step_ahead_and_the_distance_weighted_by_time_upright(self):
        self.assertEqual(probe.objective("walk", episode(), 20.0), 1.0)
        ten = episode(steps=[0.08] * 10 + [0.04, -0.1], distance=0.5)
        self.assertAlmostEqual(probe.objective("walk", ten, 20.0), 1.0 + 1.0 + 0.25)
        many = episode(steps=[0.1] * 30, distance=3.0)  # capped: 20 steps, 2 m
        self.assertAlmostEqual(probe.objective("walk", many, 20.0), 1.0 + 2.0 + 1.0)
        # Ten steps and a fall at half of T and the watch rank with standing still.
        fall = episode(duration_s=11.0, termination="fall", steps=[0.08] * 10)
        self.assertAlmostEqual(probe.objective("walk", fall, 20.0), 0.5 * 2.0)


class Cmaes(unittest.TestCase):
    def test_it_finds_the_top_of_a_shifted_bowl_in_42_dimensions(self):
        top = np.linspace(-0.5, 0.5, 42)
        es = probe.Cmaes(42, 0.5, np.random.default_rng(3), lam=16)
        for _ in range(600):
            xs = es.ask()
            es.tell([-np.sum((x - top) ** 2) for x in xs])
        self.assertLess(np.max(np.abs(es.mean - top)), 1e-3)


class RealProbe(unittest.TestCase):
    def run_probe(self, folder, seed):
        out = os.path.join(folder, f"p{seed}")
        r = subprocess.run([sys.executable, os.path.join(ROOT, "study", "open_loop_probe.py"),
                            "--seed", str(seed), "--evals", "48", "--workers", "2",
                            "--strider", STRIDER, "--out", out, *SHORT],
                           capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        return out, json.loads(r.stdout.strip().splitlines()[-1])

    def test_a_bad_key_is_refused_in_replays_line_with_exit_code_2_and_nothing_written(self):
        with tempfile.TemporaryDirectory() as folder:
            out = os.path.join(folder, "bad")
            r = subprocess.run([sys.executable, os.path.join(ROOT, "study", "open_loop_probe.py"),
                                "--seed", "1", "--strider", STRIDER, "--out", out,
                                "--set", "evodyn.joint_friction=-3"],
                               capture_output=True, text=True, timeout=60)
            self.assertEqual(r.returncode, 2)
            self.assertEqual(r.stderr.strip().splitlines(),
                             ["strider: --set: evodyn.joint_friction = -3: must be in [0, 10000]"])
            self.assertEqual(os.listdir(folder), [])

    def test_a_probe_reproduces_from_its_seed_and_its_best_replays_to_its_score(self):
        with tempfile.TemporaryDirectory() as folder:
            a, best = self.run_probe(folder, 5)
            b, _ = self.run_probe(folder, 5)
            c, _ = self.run_probe(folder, 6)
            digest = {}
            for p in (a, b, c):
                with open(p + ".jsonl", "rb") as f:
                    digest[p] = hashlib.sha256(f.read()).hexdigest()
            self.assertEqual(digest[a], digest[b])
            self.assertNotEqual(digest[a], digest[c])
            with open(a + ".jsonl") as f:
                rows = [json.loads(line) for line in f]
            self.assertEqual([row["evals"] for row in rows], [16, 32, 48])
            self.assertAlmostEqual(best["score"], max(row["best_score"] for row in rows))

            empty = os.path.join(folder, "empty.txt")
            with open(empty, "w") as f:
                f.write("# layout: evodyn\n")
            replay = subprocess.run(
                [STRIDER, "replay", "--config", os.path.join(ROOT, "configs", "quick-evodyn.toml"),
                 "--program", empty, "--reals", a + ".reals", "--json",
                 "--set", "fitness.fall_watch_s=2", *SHORT], capture_output=True, text=True)
            self.assertEqual(replay.returncode, 0, replay.stderr)
            again = json.loads(replay.stdout)
            self.assertEqual(again["state_hash"], best["episode"]["state_hash"])
            self.assertEqual(probe.score_of(again, 1.0), best["score"])


if __name__ == "__main__":
    unittest.main()
