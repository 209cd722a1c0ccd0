"""`strider survey` run as a user runs it: real episodes of random programs and of a real
run's population and champions, read back against the run file with h5py."""

import json
import os
import subprocess
import tempfile
import unittest

import h5py

STRIDER = os.environ["STRIDER_BIN"]
CONFIGS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "configs")
QUICK = os.path.join(CONFIGS, "quick.toml")
# Short episodes, so that a survey of a few dozen takes seconds.
SHORT = ["--set", "termination.duration_s=12", "--set", "population.initial_length=32"]


def strider(*args):
    return subprocess.run([STRIDER, *args], capture_output=True, text=True, timeout=600)


def survey(*args):
    r = strider("survey", "--json", *args)
    if r.returncode != 0:
        raise AssertionError(r.stderr)
    return json.loads(r.stdout)


class SurveyOfRandomPrograms(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.s = survey("--config", QUICK, *SHORT, "--programs", "24")

    def test_every_episode_is_counted_once_in_its_termination(self):
        s = self.s
        self.assertEqual(s["count"], 24)
        self.assertEqual(len(s["episodes"]), 24)
        self.assertEqual(sum(s["terminations"].values()), 24)
        for name, n in s["terminations"].items():
            self.assertEqual(n, sum(e["termination"] == name for e in s["episodes"]), name)
        self.assertEqual(s["lasted"], s["terminations"]["time_limit"])
        self.assertAlmostEqual(s["lasted_share"], s["lasted"] / 24)
        self.assertEqual(s["full_steps"], round(12 / 0.009))

    def test_the_spreads_are_the_episodes_own(self):
        s = self.s
        kept = [e for e in s["episodes"] if e["termination"] != "blow_up"]
        fitness = sorted(e["fitness"] for e in kept)
        self.assertEqual(s["fitness"]["count"], len(kept))
        self.assertEqual(s["fitness"]["min"], fitness[0])
        self.assertEqual(s["fitness"]["max"], fitness[-1])
        self.assertAlmostEqual(s["fitness"]["mean"], sum(fitness) / len(fitness))
        self.assertLessEqual(s["fitness"]["p25"], s["fitness"]["median"])
        self.assertLessEqual(s["fitness"]["median"], s["fitness"]["p75"])
        falls = [e["duration_s"] for e in kept if e["termination"] == "fall"]
        self.assertEqual(s["fall_time"]["count"], len(falls))
        if falls:
            self.assertEqual(s["fall_time"]["max"], max(falls))

    def test_foot_lifts_are_counted_per_episode(self):
        s = self.s
        kept = [e for e in s["episodes"] if e["termination"] != "blow_up"]
        self.assertEqual(s["lifted"], sum(e["foot_lifts"] > 0 for e in kept))
        self.assertEqual(s["stepped_ahead"], sum(e["foot_lifts_ahead"] > 0 for e in kept))
        self.assertEqual(s["lasted_stepping_ahead"],
                         sum(e["foot_lifts_ahead"] > 0 and e["termination"] == "time_limit"
                             for e in kept))
        for e in kept:
            self.assertLessEqual(e["foot_lifts_ahead"], e["foot_lifts"])
            # The first step forward is timed exactly when there was one, within the episode.
            self.assertEqual(e["first_step_ahead_s"] is not None, e["foot_lifts_ahead"] > 0)
            if e["first_step_ahead_s"] is not None:
                self.assertGreater(e["first_step_ahead_s"], 0.0)
                self.assertLessEqual(e["first_step_ahead_s"], e["duration_s"])
            # Seconds of double support, each counted by a share of at most 1.
            self.assertGreaterEqual(e["weight_over_foot_s"], 0.0)
            self.assertLessEqual(e["weight_over_foot_s"], e["duration_s"] + 1e-9)
        self.assertEqual(s["foot_lifts"]["max"], max(e["foot_lifts"] for e in kept))
        self.assertEqual(s["max_foot_lift"]["max"], max(e["max_foot_lift_m"] for e in kept))
        self.assertGreaterEqual(s["max_foot_lift"]["min"], 0.0)
        # One weight shift per lift, and the spread is over each lifting episode's first.
        for e in s["episodes"]:
            self.assertEqual(len(e["weight_shifts_m"]), e["foot_lifts"])
        first = [e["weight_shifts_m"][0] for e in kept if e["foot_lifts"] > 0]
        self.assertEqual(s["first_weight_shift"]["count"], len(first))
        if first:
            self.assertEqual(s["first_weight_shift"]["min"], min(first))
            self.assertEqual(s["first_weight_shift"]["max"], max(first))
        # The weight over a foot, spread over every episode but the blow-ups.
        over = [e["weight_over_foot_s"] for e in kept]
        self.assertEqual(s["weight_over_foot"]["count"], len(over))
        self.assertEqual(s["weight_over_foot"]["max"], max(over))
        self.assertEqual(s["weight_over_foot"]["min"], min(over))

    def test_eq2_counts_f_at_step_ic_against_fc(self):
        s = self.s
        self.assertEqual((s["i_c"], s["F_c"]), (1000, 20.0))
        reached = [e for e in s["episodes"]
                   if e["fitness_at_ic"] is not None and e["termination"] != "blow_up"]
        self.assertEqual(s["reached_ic"], len(reached))
        self.assertEqual(s["passed_ic"], sum(e["fitness_at_ic"] >= 20.0 for e in reached))
        for e in s["episodes"]:
            if e["fitness_at_ic"] is None:
                self.assertLess(e["steps"], 1000)
            else:
                self.assertGreaterEqual(e["steps"], 1000)

    def test_a_seed_gives_the_same_survey_and_another_seed_another(self):
        again = survey("--config", QUICK, *SHORT, "--programs", "24")
        self.assertEqual(again["episodes"], self.s["episodes"])
        other = survey("--config", QUICK, *SHORT, "--programs", "24", "--seed", "8")
        self.assertNotEqual(other["episodes"], self.s["episodes"])

    def test_start_x_lets_a_standing_robot_pass_eq2(self):
        # Standing pays 2·start_x per step: every episode that reaches i_c passes F_c.
        s = survey("--config", QUICK, *SHORT, "--programs", "24", "--set", "model.start_x=0.5")
        self.assertEqual(s["passed_ic"], s["reached_ic"])
        here = {(e["termination"], e["steps"]) for e in self.s["episodes"]
                if e["termination"] == "fall"}
        there = {(e["termination"], e["steps"]) for e in s["episodes"]
                 if e["termination"] == "fall"}
        self.assertTrue(here, "no fall among 24 random programs")
        # The same falls at the same steps: the robot's place does not change the physics.
        self.assertGreaterEqual(len(here & there), len(here) - 2)

    def test_the_text_report_names_the_counts(self):
        r = strider("survey", "--config", QUICK, *SHORT, "--programs", "6")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("6 random programs", r.stdout)
        self.assertIn("lasted T", r.stdout)
        self.assertIn("F(i_c)", r.stdout)


class SurveyInEvoDynMode(unittest.TestCase):

    def test_random_programs_come_with_their_84_reals_and_evodyns_terminations(self):
        evodyn = os.path.join(CONFIGS, "quick-evodyn.toml")
        s = survey("--config", evodyn, "--programs", "6")
        self.assertEqual((s["mode"], s["count"], s["full_steps"]), ("evodyn", 6, 10000))
        self.assertEqual(sum(s["terminations"].values()), 6)
        # Without torques the biped falls in 0.91 s; random sinusoids end it too, by a
        # fall or the upper body below the waist (§3.2.3), not by ODE mode's budgets.
        self.assertEqual(s["terminations"]["energy"] + s["terminations"]["early_stop"], 0)
        r = strider("survey", "--config", evodyn, "--programs", "3")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("Eq. 2", r.stdout)


class SurveyOfARun(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.run_file = os.path.join(cls.dir.name, "run.h5")
        r = strider("evolve", "--config", QUICK, *SHORT, "--set", "population.size=8",
                    "--set", "run.tournaments=30", "--set", "run.checkpoint_interval=30",
                    "--out", cls.run_file)
        if r.returncode != 0:
            raise AssertionError(r.stderr)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_the_first_p_random_programs_are_deme_0s_initial_population(self):
        s = survey("--config", QUICK, *SHORT, "--programs", "8")
        with h5py.File(self.run_file, "r") as f:
            champions = f["demes/0/champions"][()]
        initial_best = max(c["fitness"] for c in champions if c["tournament"] == 0)
        self.assertEqual(max(e["fitness"] for e in s["episodes"]), initial_best)

    def test_the_champions_come_out_as_the_run_recorded_them(self):
        s = survey("--from", self.run_file, "--champions")
        with h5py.File(self.run_file, "r") as f:
            recorded = [float(c["fitness"]) for c in f["demes/0/champions"][()]]
        self.assertEqual([e["fitness"] for e in s["episodes"]], recorded)

    def test_the_population_is_the_committed_checkpoints(self):
        s = survey("--from", self.run_file)
        self.assertEqual(s["count"], 8)
        with h5py.File(self.run_file, "r") as f:
            best = float(f["demes/0/champions"]["fitness"][-1])
        # Steady state never loses its best: the last population holds the champion.
        self.assertEqual(max(e["fitness"] for e in s["episodes"]), best)

    def test_set_changes_the_stored_configuration(self):
        s = survey("--from", self.run_file, "--champions", "--set", "termination.duration_s=1")
        self.assertTrue(all(e["steps"] <= round(1 / 0.009) for e in s["episodes"]))


class SurveyRefusesBadInput(unittest.TestCase):

    def check_refused(self, *args, says):
        r = strider("survey", *args)
        self.assertEqual(r.returncode, 2, r.stdout)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertIn(says, r.stderr)

    def test_bad_input_gets_one_line_and_exit_2(self):
        self.check_refused("--config", QUICK, "--programs", "0", says="--programs 0")
        self.check_refused("--config", QUICK, "--champions", says="--champions goes with --from")
        self.check_refused("--from", "/nonexistent/run.h5", says="/nonexistent/run.h5")
        self.check_refused("--from", "/nonexistent/run.h5", "--config", QUICK,
                           says="--config goes without --from")
        self.check_refused("--config", QUICK, "--set", "model.start_x=1000", says="model.start_x")
        self.check_refused("--config", QUICK, "--seed", "-1", says="--seed")


if __name__ == "__main__":
    unittest.main()
