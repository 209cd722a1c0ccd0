"""`strider evolve`, `strider config show` and `replay --from` end to end: real episodes,
real HDF5 run files read back with h5py, real signals."""

import hashlib
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import h5py

STRIDER = os.environ["STRIDER_BIN"]
CONFIGS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "configs")
# A small but real run: P = 8, 60 tournaments, 6 s episodes.
SMALL = ["--set", "population.size=8", "--set", "run.tournaments=60",
         "--set", "termination.duration_s=6", "--set", "run.stats_interval=10",
         "--set", "run.checkpoint_interval=20", "--set", "population.initial_length=32"]


def strider(*args, **kw):
    return subprocess.run([STRIDER, *args], capture_output=True, text=True, timeout=600, **kw)


class RunsInAFolder(unittest.TestCase):
    """A temporary folder per test, and evolve() with the class's SETTINGS."""

    SETTINGS = SMALL

    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)

    def path(self, name):
        return os.path.join(self.dir.name, name)

    def evolve(self, out, *extra):
        r = strider("evolve", "--out", out, *self.SETTINGS, *extra)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r


class EvolveTest(RunsInAFolder):

    def test_a_run_writes_a_complete_run_file_that_h5py_reads(self):
        out = self.path("run.h5")
        r = self.evolve(out)
        self.assertIn("run complete: 60 tournaments", r.stdout)
        self.assertIn(f"strider replay --from {out}", r.stdout)
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["format"], "strider-run")
            self.assertEqual(f.attrs["status"], "complete")
            self.assertIn("size = 8", f.attrs["config"])
            stats = f["demes/0/stats"][:]
            self.assertEqual(list(stats["tournament"]), [0, 10, 20, 30, 40, 50, 60])
            best = list(stats["best"])
            self.assertEqual(best, sorted(best), "the best never gets worse in a steady state")
            self.assertTrue(all(stats["mean"] <= stats["best"]))
            self.assertEqual(int(stats["evaluations"][-1]), 8 + 2 * 60)
            champions = f["demes/0/champions"][:]
            self.assertEqual(list(champions["fitness"]), sorted(champions["fitness"]))
            self.assertAlmostEqual(float(f["champion"].attrs["fitness"]), float(best[-1]))

    def test_same_seed_same_run_and_replay_reproduces_the_champion(self):
        a, b = self.path("a.h5"), self.path("b.h5")
        self.evolve(a)
        self.evolve(b)
        with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
            for field in ["best", "mean", "median", "std", "worst", "mean_effective_length"]:
                self.assertEqual(list(fa["demes/0/stats"][field]), list(fb["demes/0/stats"][field]))
        r = strider("replay", "--from", a, "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        replay = json.loads(r.stdout)
        self.assertTrue(replay["reproduced"], replay)
        self.assertEqual(replay["fitness"], replay["recorded_fitness"])
        # One deme: its last champion is the run's.
        r = strider("replay", "--from", a, "--deme", "0", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(json.loads(r.stdout), replay)
        for deme in ("1", "-1"):
            r = strider("replay", "--from", a, "--deme", deme)
            self.assertEqual(r.returncode, 2)
            self.assertEqual(r.stderr, f"strider: --deme {deme}: {a} has champions for demes 0…0\n")

    def test_an_annealed_support_ends_with_a_champion_that_replays_without_it(self):
        out = self.path("annealed.h5")
        self.evolve(out, "--set", "shaping.torso_stiffness=300", "--set", "shaping.torso_damping=10",
                    "--set", "shaping.weight_share=0.8", "--set", "shaping.anneal_tournaments=40",
                    "--set", "shaping.anneal_stages=2")
        with h5py.File(out, "r") as f:
            stats = f["demes/0/stats"][:]
            # P at the start, 2 per tournament, and P again at tournaments 20 and 40.
            self.assertEqual(int(stats["evaluations"][-1]), 8 + 2 * 60 + 2 * 8)
            champions = f["demes/0/champions"][:]
            self.assertIn(20, list(champions["tournament"]))
            self.assertIn(40, list(champions["tournament"]))
            self.assertGreaterEqual(int(f["champion"].attrs["tournament"]), 40)
        # The champion replays exactly with the support of its stage (none), and the same
        # program with the whole support is another episode.
        r = strider("replay", "--from", out, "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        replay = json.loads(r.stdout)
        self.assertTrue(replay["reproduced"], replay)
        r = strider("replay", "--from", out, "--json", "--set", "shaping.anneal_tournaments=0")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotEqual(json.loads(r.stdout)["state_hash"], replay["state_hash"])
        # survey --from takes each subject's stage too: the champions come out as recorded
        # (the first under the whole support, the last under none), and the population
        # (checkpoint 60: no support) as the last stats row says.
        r = strider("survey", "--from", out, "--champions", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual([e["fitness"] for e in json.loads(r.stdout)["episodes"]],
                         [float(x) for x in champions["fitness"]])
        r = strider("survey", "--from", out, "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        fitness = [e["fitness"] for e in json.loads(r.stdout)["episodes"]]
        self.assertEqual(max(fitness), float(stats["best"][-1]))
        self.assertAlmostEqual(sum(fitness) / len(fitness), float(stats["mean"][-1]), places=9)

    def test_an_existing_run_file_is_never_overwritten_silently(self):
        out = self.path("run.h5")
        self.evolve(out)
        before = os.path.getmtime(out), os.path.getsize(out)
        r = strider("evolve", "--out", out, *SMALL)
        self.assertEqual(r.returncode, 2)
        self.assertIn("--overwrite", r.stderr)
        self.assertEqual((os.path.getmtime(out), os.path.getsize(out)), before)
        self.evolve(out, "--overwrite")

    def test_bad_config_exits_2_with_one_line_and_no_file(self):
        out = self.path("run.h5")
        for bad in (["--set", "population.size=2"], ["--set", "popluation.size=8"],
                    ["--set", "evolution.crossover=1.5"], ["--config", self.path("none.toml")]):
            with self.subTest(bad=bad):
                r = strider("evolve", "--out", out, *bad)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
                self.assertFalse(os.path.exists(out))

    def test_sigterm_stops_cleanly_and_resume_ends_as_an_uninterrupted_run(self):
        whole, cut = self.path("whole.h5"), self.path("cut.h5")
        longer = SMALL + ["--set", "run.tournaments=600"]
        r = strider("evolve", "--out", whole, *longer)
        self.assertEqual(r.returncode, 0, r.stderr)

        p = subprocess.Popen([STRIDER, "evolve", "--out", cut, *longer],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(1.0)
        p.send_signal(signal.SIGTERM)
        stdout, stderr = p.communicate(timeout=120)
        self.assertEqual(p.returncode, 0, stderr)
        # The whole run takes several seconds here: the signal comes part way.
        self.assertNotIn("run complete", stdout)
        self.assertIn("--resume", stdout)
        with h5py.File(cut, "r") as f:
            self.assertEqual(f.attrs["status"], "interrupted")
            stopped_at = int(f["demes/0/stats"]["tournament"][-1])
        self.assertLess(stopped_at, 600)
        r = strider("evolve", "--out", cut, "--resume", *longer)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(f"resuming {cut} at tournament", r.stderr)
        with h5py.File(whole, "r") as fw, h5py.File(cut, "r") as fc:
            self.assertEqual(fc.attrs["status"], "complete")
            sw, sc = fw["demes/0/stats"][-1], fc["demes/0/stats"][-1]
            for field in ["tournament", "evaluations", "best", "mean", "median", "std", "worst",
                          "mean_length", "mean_effective_length"]:
                self.assertEqual(sw[field], sc[field], field)
            t = list(fc["demes/0/stats"]["tournament"])
            self.assertEqual(t, sorted(set(t)), "strictly increasing, no duplicates")
            self.assertEqual(fw["champion"].attrs["program"], fc["champion"].attrs["program"])

    def test_after_kill_9_the_run_file_opens_and_resume_completes_the_run(self):
        whole, cut = self.path("whole.h5"), self.path("cut.h5")
        longer = SMALL + ["--set", "run.tournaments=600"]
        self.assertEqual(strider("evolve", "--out", whole, *longer).returncode, 0)
        p = subprocess.Popen([STRIDER, "evolve", "--out", cut, *longer],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(1.5)
        p.kill()
        p.wait(timeout=60)
        with h5py.File(cut, "r") as f:  # the last flushed file, complete as such
            self.assertEqual(f.attrs["status"], "running")
            t = list(f["demes/0/stats"]["tournament"])
            self.assertEqual(t, sorted(set(t)))
        r = strider("evolve", "--out", cut, "--resume", *longer)
        self.assertEqual(r.returncode, 0, r.stderr)
        with h5py.File(whole, "r") as fw, h5py.File(cut, "r") as fc:
            self.assertEqual(fc.attrs["status"], "complete")
            self.assertEqual(list(fw["demes/0/stats"]["tournament"]),
                             list(fc["demes/0/stats"]["tournament"]), "no gap, no duplicate")
            for field in ["best", "mean", "median", "std", "worst", "mean_effective_length"]:
                self.assertEqual(list(fw["demes/0/stats"][field]),
                                 list(fc["demes/0/stats"][field]), field)

    def test_a_run_in_progress_refuses_a_second_writer_and_a_stop_frees_it(self):
        out = self.path("busy.h5")
        longer = SMALL + ["--set", "run.tournaments=1000"]
        p = subprocess.Popen([STRIDER, "evolve", "--out", out, *longer],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        self.addCleanup(p.kill)
        deadline = time.monotonic() + 60
        while not os.path.exists(out) and time.monotonic() < deadline:
            time.sleep(0.05)
        for second in (["--resume"], ["--overwrite"]):
            with self.subTest(second=second):
                r = strider("evolve", "--out", out, *longer, *second)
                self.assertEqual(r.returncode, 2, r.stderr)
                lines = r.stderr.strip().splitlines()
                self.assertEqual(len(lines), 1, r.stderr)
                self.assertIn(f"{out} is in use by another strider process (pid {p.pid} on ",
                              lines[0])
        p.send_signal(signal.SIGTERM)
        self.assertEqual(p.wait(timeout=120), 0, p.stderr.read())
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "interrupted", "the refused writers left it alone")
        r = strider("evolve", "--out", out, "--resume", *longer)
        self.assertEqual(r.returncode, 0, r.stderr)

    @unittest.skipUnless(shutil.which("mpirun"), "Open MPI's mpirun is not installed")
    def test_under_mpirun_with_one_rank_the_run_is_the_same(self):
        direct, launched = self.path("direct.h5"), self.path("mpirun.h5")
        self.evolve(direct)
        env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        r = subprocess.run(["mpirun", "-np", "1", "--oversubscribe", STRIDER, "evolve",
                            "--out", launched, *SMALL], capture_output=True, text=True,
                           timeout=600, env=env)
        self.assertEqual(r.returncode, 0, r.stderr)
        with h5py.File(direct, "r") as fd, h5py.File(launched, "r") as fm:
            self.assertEqual(fm.attrs["status"], "complete")
            for field in ["tournament", "best", "mean", "median", "worst"]:
                self.assertEqual(list(fd["demes/0/stats"][field]),
                                 list(fm["demes/0/stats"][field]), field)

    def test_resume_refuses_another_configuration_unless_forced(self):
        out = self.path("run.h5")
        self.evolve(out)
        r = strider("evolve", "--out", out, "--resume", *SMALL, "--set", "evolution.mutation=0.5")
        self.assertEqual(r.returncode, 2)
        self.assertIn("another configuration", r.stderr)

    def test_config_show_prints_a_config_that_reads_back(self):
        r = strider("config", "show", os.path.join(CONFIGS, "quick.toml"), "--set", "run.seed=99")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("seed = 99", r.stdout)
        shown = self.path("shown.toml")
        with open(shown, "w") as f:
            f.write(r.stdout)
        again = strider("config", "show", shown)
        self.assertEqual(again.stdout, r.stdout)
        paper = strider("config", "show", os.path.join(CONFIGS, "paper-ode.toml"))
        for line in ["size = 128", "initial_length = 128", "crossover = 0.8", "mutation = 0.2",
                     "tournaments = 25000", "energy_budget = 256.0", "kappa = 0.12",
                     "interval_steps = 8", "max_torque = 10.0", "dt = 0.009",
                     "duration_s = 36.0", "early_stop_fc = 20.0", "early_stop_ic = 1000"]:
            self.assertIn(line, paper.stdout)



# EvoDyn mode's quick config (§3.2: biped14, 20 s episodes, the generational EA of
# §3.2.4 with one elite), shrunk: P = 12 (11 children, 6 tournaments of 4 a generation).
EVODYN = ["--config", os.path.join(CONFIGS, "quick-evodyn.toml"), "--set", "population.size=12",
          "--set", "run.stats_interval=6", "--set", "run.checkpoint_interval=12"]
# Stats fields fixed by the seed alone (not by timing, nor by the cache, empty after a resume).
EVODYN_SEEDED = ["tournament", "generation", "evaluations", "best", "mean", "median", "std",
                 "worst", "mean_length", "mean_effective_length"]


def run_hash(path):
    """One hash of what a seed determines: the seeded stats, every champion and its genome."""
    h = hashlib.sha256()
    with h5py.File(path, "r") as f:
        stats = f["demes/0/stats"]
        for field in EVODYN_SEEDED:
            h.update(stats[field][()].tobytes())
        champions = f["demes/0/champions"]
        for field in ("tournament", "fitness", "id", "state_hash"):
            h.update(champions[field][()].tobytes())
        h.update(f["demes/0/champion_instructions"][()].tobytes())
        h.update(f["demes/0/champion_reals"][()].tobytes())
    return h.hexdigest()


class SensorExtensionsEvolveTest(RunsInAFolder):
    """The §5 sensors and a phase clock as registers after the paper's (lgp::ode_layout_with
    after r67, lgp::evodyn_layout_with after r70): the run file says which layout its
    programs are for, and a program for an extended layout is refused without it."""

    EXTENDED = ["--set", "sensors.tilt=true", "--set", "sensors.touch=true",
                "--set", "sensors.clock_period_s=0.8"]
    # EvoDyn mode's touch sensors are the paper's own (r63–r70): tilt and the clock follow.
    EVODYN_EXTENDED = ["--set", "sensors.tilt=true", "--set", "sensors.clock_period_s=1"]

    def check_layout_recorded(self, out, mode, layout, with_it, without_it):
        """`out`'s champion replays exactly; exported, it replays under `with_it` and is
        refused in one line under `without_it`."""
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["mode"], mode)
            self.assertEqual(f.attrs["layout"], layout)
            self.assertGreater(len(f["demes/0/champions"]), 0)
        r = strider("replay", "--from", out, "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(json.loads(r.stdout)["reproduced"])
        r = strider("export", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(f"# layout: {layout}", r.stdout)
        program = self.path("champion.txt")
        with open(program, "w") as f:
            f.write(r.stdout)
        r = strider("replay", "--program", program, *with_it, "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        r = strider("replay", "--program", program, *without_it, "--json")
        self.assertEqual(r.returncode, 2)
        self.assertIn(f"layout {layout}", r.stderr)
        self.assertEqual(len(r.stderr.splitlines()), 1, r.stderr)

    def test_a_run_with_extended_sensors_records_its_layout_and_replays_exactly(self):
        out = self.path("run.h5")
        self.evolve(out, *self.EXTENDED)
        self.check_layout_recorded(out, "ode", "ode+touch+tilt+clock",
                                   [*self.SETTINGS, *self.EXTENDED], [])

    def test_a_paper_run_has_no_layout_attribute(self):
        out = self.path("run.h5")
        self.evolve(out)
        with h5py.File(out, "r") as f:
            self.assertNotIn("layout", f.attrs)

    def test_an_evodyn_run_with_tilt_and_the_clock_records_its_layout_and_replays_exactly(self):
        out = self.path("run.h5")
        evodyn = [*EVODYN, "--set", "run.generations=2"]
        r = strider("evolve", "--out", out, *evodyn, *self.EVODYN_EXTENDED)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.check_layout_recorded(out, "evodyn", "evodyn+tilt+clock",
                                   [*evodyn, *self.EVODYN_EXTENDED], evodyn)


class EvoDynEvolveTest(RunsInAFolder):
    """EvoDyn mode end to end on one rank: generational invariants, a seed's hash,
    a stop and resume that lands on the same run, and the champion replayed exactly."""

    SETTINGS = EVODYN

    def test_generations_the_elite_and_the_real_chromosome(self):
        out = self.path("e.h5")
        self.evolve(out, "--set", "run.generations=5")
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["mode"], "evodyn")
            self.assertEqual(f.attrs["status"], "complete")
            stats = f["demes/0/stats"]
            self.assertEqual(list(stats["generation"]), list(range(6)))
            self.assertEqual(list(stats["tournament"]), [6 * g for g in range(6)])
            self.assertEqual(int(stats["evaluations"][-1]), 12 + 5 * 11)
            best = list(stats["best"])
            self.assertEqual(best, sorted(best), "E = 1: the best never goes down")
            offsets = f["demes/0/champion_real_offsets"][()]
            self.assertEqual(set(offsets[1:] - offsets[:-1]), {84})
            self.assertEqual(len(f["champion/reals"]), 84)
            steps = f["demes/0/champions"]["steps"]
            self.assertTrue(all(0 < s <= 10000 for s in steps), "T = 20 s at dt = 0.002 s")
        r = strider("replay", "--from", out, "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(json.loads(r.stdout)["reproduced"], r.stdout)

    def test_a_seed_gives_one_hash_and_a_stopped_run_resumes_into_it(self):
        whole, again, other, cut = (self.path(n) for n in ("w.h5", "a.h5", "o.h5", "c.h5"))
        budget = ["--set", "run.generations=12"]
        self.evolve(whole, *budget)
        self.evolve(again, *budget)
        self.assertEqual(run_hash(whole), run_hash(again))
        self.evolve(other, *budget, "--set", "run.seed=8")
        self.assertNotEqual(run_hash(whole), run_hash(other))

        p = subprocess.Popen([STRIDER, "evolve", "--out", cut, *EVODYN, *budget],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and p.poll() is None:
            time.sleep(0.05)
            try:  # stop it once it has committed a checkpoint past the start
                with h5py.File(cut, "r") as f:
                    if int(f["demes/0"].attrs["checkpoint_tournament"]) > 0:
                        break
            except (OSError, KeyError):
                pass
        p.send_signal(signal.SIGTERM)
        _, stderr = p.communicate(timeout=120)
        self.assertEqual(p.returncode, 0, stderr)
        with h5py.File(cut, "r") as f:
            self.assertEqual(f.attrs["status"], "interrupted", "the stop came before the end")
        self.evolve(cut, *budget, "--resume")
        self.assertEqual(run_hash(cut), run_hash(whole))


if __name__ == "__main__":
    unittest.main()
