"""The island model end to end: `mpirun -np 2 strider evolve` with real ranks, real
episodes, real migrants, one HDF5 run file written by rank 0 and read back with h5py."""

import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sessions import kill_session  # noqa: E402

STRIDER = os.environ["STRIDER_BIN"]
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")
# Small but real: P = 8 per deme, 6 s episodes, 80 tournaments per deme.
SMALL = ["--set", "population.size=8", "--set", "run.tournaments=80",
         "--set", "termination.duration_s=6", "--set", "run.stats_interval=10",
         "--set", "run.checkpoint_interval=20", "--set", "population.initial_length=32"]
# Migration often enough that a short run sees plenty of it.
BUSY = ["--set", "migration.probability=0.5"]
SYNC = ["--set", "migration.mode=sync", "--set", "migration.sync_interval=10"]
# Stats fields that depend only on the seed (not on timing or on the evaluation cache,
# which starts empty after a resume).
SEEDED = ["tournament", "evaluations", "best", "mean", "median", "std", "worst",
          "mean_length", "mean_effective_length", "migrants_in", "migrants_out"]


def mpirun(np_, *args, **kw):
    return subprocess.run(["mpirun", "-np", str(np_), "--oversubscribe", STRIDER, *args],
                          capture_output=True, text=True, timeout=900, env=ENV, **kw)


def strider_lines(stderr):
    return [line for line in stderr.splitlines() if line.startswith("strider:")]


class IslandTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)

    def path(self, name):
        return os.path.join(self.dir.name, name)

    def evolve(self, out, *extra, ranks=2):
        r = mpirun(ranks, "evolve", "--out", out, *SMALL, *extra)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r

    def assert_same_run(self, a, b, stats_fields=SEEDED, demes=2):
        with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
            self.assertEqual(len(fa["demes"]), demes)
            self.assertEqual(len(fb["demes"]), demes)
            for k in map(str, range(demes)):
                for field in stats_fields:
                    self.assertEqual(list(fa[f"demes/{k}/stats"][field]),
                                     list(fb[f"demes/{k}/stats"][field]), f"deme {k} {field}")
                ca, cb = fa[f"demes/{k}/champions"], fb[f"demes/{k}/champions"]
                for field in ca.dtype.names:
                    self.assertEqual(list(ca[field]), list(cb[field]), f"champions {field}")
            # Each destination's rows in arrival order (rows of different destinations
            # interleave as the reports reach rank 0).
            ma, mb = fa["migrations"][()], fb["migrations"][()]
            self.assertGreater(len(ma), 0)
            for k in range(demes):
                ra, rb = ma[ma["destination"] == k], mb[mb["destination"] == k]
                for field in ma.dtype.names:
                    self.assertEqual(list(ra[field]), list(rb[field]), f"migrations {field}")
            self.assertEqual(fa["champion"].attrs["program"], fb["champion"].attrs["program"])

    def test_two_ranks_write_both_demes_and_exchange_migrants(self):
        out = self.path("two.h5")
        r = self.evolve(out, *BUSY)
        self.assertEqual(r.stdout.count("run complete: 2 demes"), 1, "rank 0 alone prints")
        self.assertIn("deme 1:", r.stdout)
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "complete")
            self.assertEqual(int(f.attrs["ranks"]), 2)
            self.assertEqual(len(f.attrs["hosts"]), 2)
            self.assertIn("Open MPI", str(f.attrs["mpi_version"]))
            champions = []
            for k in (0, 1):
                stats = f[f"demes/{k}/stats"]
                self.assertEqual(list(stats["tournament"]), list(range(0, 81, 10)))
                self.assertEqual(int(stats["evaluations"][-1]), 8 + 2 * 80)
                self.assertGreater(int(stats["migrants_in"][-1]), 0, f"deme {k} received")
                self.assertGreater(int(stats["migrants_out"][-1]), 0, f"deme {k} sent")
                champions.append(float(f[f"demes/{k}/champions"]["fitness"][-1]))
            m = f["migrations"]
            self.assertEqual(set(m["destination"]), {0, 1})
            self.assertTrue(all(m["source"] != m["destination"]))
            # Every migrant that entered a deme is in the table (none is refused here).
            for k in (0, 1):
                arrived = int(np.sum(m["destination"] == k))
                self.assertEqual(arrived, int(f[f"demes/{k}/stats"]["migrants_in"][-1]))
                self.assertEqual(int(f[f"demes/{k}"].attrs["rejected_messages"]), 0)
            # The overall champion is the better of the demes' last champions.
            self.assertEqual(float(f["champion"].attrs["fitness"]), max(champions))
            # A migrant's line became a deme's best: with p_mig = 0.5 and the best
            # leaving, the weaker deme's best descends from the stronger one's.
            self.assertTrue(any(m["produced_best"]), "some migrant's line produced a best")
            for k in (0, 1):
                best = f[f"demes/{k}/champions"][-1]
                if int(best["origin_deme"]) != k:  # the best is itself an arrival
                    ids = m["id"][(m["destination"] == k) & (m["produced_best"] == 1)]
                    self.assertIn(int(best["id"]), list(ids))

    def test_sync_mode_gives_one_run_per_seed(self):
        a, b, c = self.path("a.h5"), self.path("b.h5"), self.path("c.h5")
        self.evolve(a, *BUSY, *SYNC)
        self.evolve(b, *BUSY, *SYNC)
        self.assert_same_run(a, b)
        self.evolve(c, *BUSY, *SYNC, "--set", "run.seed=2")
        with h5py.File(a, "r") as fa, h5py.File(c, "r") as fc:
            self.assertNotEqual(list(fa["demes/1/stats"]["mean"]),
                                list(fc["demes/1/stats"]["mean"]), "another seed, another run")

    def test_prefix_reuse_gives_the_same_run_files_on_one_and_two_ranks(self):
        reuse = ["--set", "evolution.prefix_reuse=true"]
        off, on = self.path("off.h5"), self.path("on.h5")
        plain = self.evolve(off, *BUSY, *SYNC)
        reusing = self.evolve(on, *BUSY, *SYNC, *reuse)
        self.assert_same_run(off, on)
        # The progress line and the summary say how much reuse spared.
        self.assertRegex(reusing.stderr, r"reused \d+ %")
        self.assertNotIn("reused", plain.stderr)
        self.assertRegex(reusing.stdout, r"\(\d+ from the cache, \d+ from a parent's episode\)")
        self.assertRegex(plain.stdout, r"\(\d+ from the cache\)")
        with h5py.File(off, "r") as fa, h5py.File(on, "r") as fb:
            for k in ("0", "1"):
                a, b = fa[f"demes/{k}/stats"], fb[f"demes/{k}/stats"]
                self.assertLess(int(b["simulated"][-1]), int(a["simulated"][-1]), f"deme {k}")
                self.assertEqual(int(b["simulated"][-1]) + int(b["cache_hits"][-1]),
                                 int(a["simulated"][-1]) + int(a["cache_hits"][-1]))
                # The reuse counts: what was not simulated, in episodes and in steps.
                self.assertEqual(int(a["reused_steps"][-1]), 0)
                self.assertEqual(int(b["simulated"][-1]) + int(b["reused_episodes"][-1]),
                                 int(a["simulated"][-1]), f"deme {k}")
                self.assertEqual(int(b["simulated_steps"][-1]) + int(b["reused_steps"][-1]),
                                 int(a["simulated_steps"][-1]), f"deme {k}")
        # One rank, one deme: the same with and without.
        one_off, one_on = self.path("1off.h5"), self.path("1on.h5")
        for out, extra in ((one_off, []), (one_on, reuse)):
            r = subprocess.run([STRIDER, "evolve", "--out", out, *SMALL, *extra],
                               capture_output=True, text=True, timeout=900, env=ENV)
            self.assertEqual(r.returncode, 0, r.stderr)
        with h5py.File(one_off, "r") as fa, h5py.File(one_on, "r") as fb:
            for field in SEEDED:
                self.assertEqual(list(fa["demes/0/stats"][field]),
                                 list(fb["demes/0/stats"][field]), field)
            for field in fa["demes/0/champions"].dtype.names:
                self.assertEqual(list(fa["demes/0/champions"][field]),
                                 list(fb["demes/0/champions"][field]), field)
            self.assertLess(int(fb["demes/0/stats"]["simulated"][-1]),
                            int(fa["demes/0/stats"]["simulated"][-1]))

    def test_sync_run_stopped_by_sigusr1_resumes_into_the_uninterrupted_run(self):
        whole, cut = self.path("whole.h5"), self.path("cut.h5")
        longer = [*BUSY, *SYNC, "--set", "run.tournaments=400"]
        self.evolve(whole, *longer)
        p = subprocess.Popen(["mpirun", "-np", "2", "--oversubscribe", STRIDER, "evolve",
                              "--out", cut, *SMALL, *longer], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=ENV)
        time.sleep(2.5)
        p.send_signal(signal.SIGUSR1)  # what Slurm's --signal=B:USR1 passes on
        stdout, stderr = p.communicate(timeout=300)
        self.assertEqual(p.returncode, 0, stderr)
        self.assertIn("mpirun -np 2 strider evolve --resume", stdout)
        with h5py.File(cut, "r") as f:
            self.assertEqual(f.attrs["status"], "interrupted")
            stops = [int(f[f"demes/{k}"].attrs["checkpoint_tournament"]) for k in (0, 1)]
        self.assertEqual(stops[0], stops[1], "one global checkpoint")
        self.assertLess(stops[0], 400)
        self.assertEqual(stops[0] % 10, 0, "at an epoch boundary")
        r = mpirun(2, "evolve", "--out", cut, "--resume", *SMALL, *longer)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("resuming", r.stderr)
        self.assert_same_run(whole, cut)

    def test_async_run_killed_resumes_with_no_gap_and_no_duplicate(self):
        cut = self.path("cut.h5")
        longer = [*BUSY, "--set", "run.tournaments=400"]
        p = subprocess.Popen(["mpirun", "-np", "2", "--oversubscribe", STRIDER, "evolve",
                              "--out", cut, *SMALL, *longer], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, env=ENV, start_new_session=True)
        time.sleep(3.0)
        # mpirun and both ranks at once: Open MPI puts each rank in a process group of
        # its own, so the whole session is killed, and waited for, before the resume.
        kill_session(p.pid)
        p.wait(timeout=60)
        with h5py.File(cut, "r") as f:
            self.assertEqual(f.attrs["status"], "running")
            committed = [int(f[f"demes/{k}"].attrs["checkpoint_tournament"]) for k in (0, 1)]
        r = mpirun(2, "evolve", "--out", cut, "--resume", *SMALL, *longer)
        self.assertEqual(r.returncode, 0, r.stderr)
        with h5py.File(cut, "r") as f:
            self.assertEqual(f.attrs["status"], "complete")
            for k in (0, 1):
                t = list(f[f"demes/{k}/stats"]["tournament"])
                self.assertEqual(t, list(range(0, 401, 10)), f"deme {k}: no gap, no duplicate")
                self.assertEqual(int(f[f"demes/{k}/stats"]["evaluations"][-1]), 8 + 2 * 400)
                fitness = list(f[f"demes/{k}/champions"]["fitness"])
                self.assertEqual(fitness, sorted(fitness))
            arrival = f["migrations"]["arrival_tournament"]
            for k in (0, 1):
                into = arrival[f["migrations"]["destination"] == k]
                self.assertEqual(list(into), sorted(into))
        self.assertTrue(all(c >= 0 for c in committed), committed)

    def test_a_signal_to_one_rank_alone_stops_every_deme(self):
        out = self.path("one-signal.h5")
        # Not through mpirun: rank 1 alone hears it.
        p, stdout, stderr = self.signal_one_rank(2, 1, out, [*BUSY])
        self.assertEqual(p.returncode, 0, stderr)
        self.assertIn(f"stopped by signal {int(signal.SIGUSR1)}", stdout)
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "interrupted")
            self.assertGreaterEqual(int(f["demes/1"].attrs["checkpoint_tournament"]), 20)
            for k in (0, 1):
                # Each deme stopped part way and committed a checkpoint where it stopped.
                stopped = int(f[f"demes/{k}/stats"]["tournament"][-1])
                self.assertLess(stopped, 100000)
                self.assertEqual(int(f[f"demes/{k}"].attrs["checkpoint_tournament"]), stopped)

    def four_demes_on_two_ranks(self, name, args):
        """Starts a run of `args` on two ranks, as cut.h5 in folder NAME-np2 (with empty
        NAME-np1 and NAME-np4 for resumed copies: a relative --out, since run.output is
        part of the configuration a checkpoint was written with), and returns once deme 3
        has checkpointed at 40: the process, the folders by ranks, and the run file."""
        folders = {n: self.path(f"{name}-np{n}") for n in (2, 1, 4)}
        for folder in folders.values():
            os.mkdir(folder)
        cut = os.path.join(folders[2], "cut.h5")
        p = subprocess.Popen(["mpirun", "-np", "2", "--oversubscribe", STRIDER, "evolve",
                              "--out", "cut.h5", *SMALL, *args], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, env=ENV, cwd=folders[2],
                             start_new_session=True)
        self.addCleanup(lambda: p.poll() is None and kill_session(p.pid))
        deadline = time.monotonic() + 120
        while not self.checkpointed(cut, deme=3, tournament=40):
            self.assertLess(time.monotonic(), deadline)
            self.assertIsNone(p.poll())
            time.sleep(0.05)
        return p, folders, cut

    def resume_copies(self, cut, folders, args, budget):
        """Resumes a copy of the run in `cut` (relative name cut.h5) on 1 and on 4 ranks,
        each in its folder, and checks that each completes its 4 demes' exact budget."""
        for n in (1, 4):
            copy = os.path.join(folders[n], "cut.h5")
            shutil.copy(cut, copy)
            shutil.copytree(cut + ".checkpoint", copy + ".checkpoint")
            r = subprocess.run(["mpirun", "-np", str(n), "--oversubscribe", STRIDER, "evolve",
                                "--out", "cut.h5", "--resume", *SMALL, *args],
                               capture_output=True, text=True, timeout=900, env=ENV,
                               cwd=folders[n])
            self.assertEqual(r.returncode, 0, r.stderr)
            with h5py.File(copy, "r") as f:
                self.assertEqual(f.attrs["status"], "complete")
                for k in range(4):
                    stats = f[f"demes/{k}/stats"]
                    self.assertEqual(list(stats["tournament"]), list(range(0, budget + 1, 10)),
                                     f"np {n}, deme {k}: no gap, no duplicate")
                    self.assertEqual(int(stats["evaluations"][-1]), 8 + 2 * budget)
                rows = [f[f"demes/{k}/stats"][()].tolist() for k in range(4)]
            # A complete run resumed again ends at once, with nothing added.
            again = subprocess.run(["mpirun", "-np", str(n), "--oversubscribe", STRIDER,
                                    "evolve", "--out", "cut.h5", "--resume", *SMALL, *args],
                                   capture_output=True, text=True, timeout=900, env=ENV,
                                   cwd=folders[n])
            self.assertEqual(again.returncode, 0, again.stderr)
            with h5py.File(copy, "r") as f:
                self.assertEqual([f[f"demes/{k}/stats"][()].tolist() for k in range(4)], rows)
            yield copy

    def signal_one_rank(self, ranks, rank, out, extra):
        """Starts a long run on `ranks` ranks, and once deme 1 has checkpointed at 20
        sends SIGUSR1 to rank `rank` alone; returns the process and its output."""
        p = subprocess.Popen(["mpirun", "-np", str(ranks), "--oversubscribe", STRIDER, "evolve",
                              "--out", out, *SMALL, *extra, "--set", "run.tournaments=100000"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
        self.addCleanup(lambda: p.poll() is None and p.kill())
        pid = None
        deadline = time.monotonic() + 60
        while pid is None or not self.checkpointed(out, deme=1, tournament=20):
            self.assertLess(time.monotonic(), deadline)
            self.assertIsNone(p.poll())
            pid = pid or self.pid_of_rank(rank, out)
            time.sleep(0.05)
        os.kill(pid, signal.SIGUSR1)
        stdout, stderr = p.communicate(timeout=120)
        return p, stdout, stderr

    @staticmethod
    def checkpointed(out, deme, tournament):
        """Deme `deme` has a checkpoint file at `tournament` or later (older ones are
        removed once a newer one is committed)."""
        folder = out + ".checkpoint"
        names = os.listdir(folder) if os.path.isdir(folder) else []
        return any(m and int(m.group(1)) >= tournament
                   for m in (re.fullmatch(rf"deme-{deme}\.t(\d+)\.bin", n) for n in names))

    @staticmethod
    def pid_of_rank(rank, out):
        """The process of `strider evolve --out OUT` that Open MPI made rank `rank`."""
        for pid in filter(str.isdigit, os.listdir("/proc")):
            try:
                with open(f"/proc/{pid}/cmdline", "rb") as f:
                    if out.encode() not in f.read().split(b"\0"):
                        continue
                with open(f"/proc/{pid}/environ", "rb") as f:
                    if f"OMPI_COMM_WORLD_RANK={rank}".encode() in f.read().split(b"\0"):
                        return int(pid)
            except OSError:
                continue
        return None

    def test_generational_demes_migrate_per_generation_and_sync_gives_one_run(self):
        a, b = self.path("ga.h5"), self.path("gb.h5")
        generational = ["--set", "evolution.replacement_scheme=generational",
                        "--set", "run.generations=20", "--set", "evolution.elitism=1",
                        *BUSY, *SYNC]
        r = self.evolve(a, *generational)
        self.assertIn("(20 generations)", r.stdout)
        self.evolve(b, *generational)
        self.assert_same_run(a, b, SEEDED + ["generation"])
        with h5py.File(a, "r") as f:
            self.assertEqual(f.attrs["status"], "complete")
            for k in (0, 1):
                stats = f[f"demes/{k}/stats"]
                # P = 8, E = 1: 7 children a generation from 4 tournaments.
                self.assertEqual(int(stats["generation"][-1]), 20)
                self.assertEqual(int(stats["tournament"][-1]), 20 * 4)
                self.assertEqual(int(stats["evaluations"][-1]), 8 + 20 * 7)
                self.assertGreater(int(stats["migrants_in"][-1]), 0)
                best = list(stats["best"])
                self.assertEqual(best, sorted(best), "the elite keeps the best")

    def test_evodyn_mode_evolves_on_two_ranks_and_replay_reproduces_its_champion(self):
        out = self.path("evodyn.h5")
        quick = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "configs",
                             "quick-evodyn.toml")
        r = mpirun(2, "evolve", "--config", quick, "--out", out,
                   "--set", "evolution.replacement_scheme=generational",
                   "--set", "run.generations=6", "--set", "population.size=12",
                   "--set", "run.stats_interval=10", "--set", "run.checkpoint_interval=20",
                   *BUSY)
        self.assertEqual(r.returncode, 0, r.stderr)
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "complete")
            self.assertEqual(f.attrs["mode"], "evodyn")
            for k in (0, 1):
                stats = f[f"demes/{k}/stats"]
                self.assertEqual(int(stats["generation"][-1]), 6)
                self.assertEqual(int(stats["evaluations"][-1]), 12 + 6 * 11)
            self.assertEqual(len(f["champion/reals"]), 84)
        replay = subprocess.run([STRIDER, "replay", "--from", out, "--json"],
                                capture_output=True, text=True, timeout=120)
        self.assertEqual(replay.returncode, 0, replay.stderr)
        self.assertIn('"reproduced": true', replay.stdout)

    def test_four_demes_give_one_run_on_one_two_and_four_ranks(self):
        four = [*BUSY, *SYNC, "--set", "run.demes=4"]
        dedicated = ["--set", "run.collector_rank=dedicated"]
        runs = {n: self.path(f"np{n}.h5") for n in (1, 2, 4, 3)}
        for n, out in runs.items():
            # Three ranks: rank 0 keeps the run file, ranks 1 and 2 two demes each. Four:
            # commits written at most every 2 s, which changes no record.
            extra = {3: dedicated, 4: ["--set", "run.flush_interval_s=2"]}.get(n, [])
            r = self.evolve(out, *four, *extra, ranks=n)
            self.assertIn("run complete: 4 demes", r.stdout)
            with h5py.File(out, "r") as f:
                self.assertEqual(int(f.attrs["ranks"]), n)
                self.assertIn("demes = 4", f.attrs["config"])
                for k in range(4):
                    stats = f[f"demes/{k}/stats"]
                    self.assertEqual(list(stats["tournament"]), list(range(0, 81, 10)))
                    self.assertGreater(int(stats["migrants_in"][-1]), 0, f"deme {k}")
        self.assert_same_run(runs[1], runs[2], demes=4)
        self.assert_same_run(runs[1], runs[4], demes=4)
        self.assert_same_run(runs[1], runs[3], demes=4)
        # Two ranks of two demes each are not four ranks of one: another D, another run.
        self.evolve(self.path("d2.h5"), *BUSY, *SYNC)
        with h5py.File(runs[2], "r") as f4, h5py.File(self.path("d2.h5"), "r") as f2:
            self.assertNotEqual(list(f4["demes/1/stats"]["mean"]),
                                list(f2["demes/1/stats"]["mean"]))

    def test_four_demes_stopped_on_two_ranks_resume_on_one_and_on_four(self):
        longer = [*BUSY, *SYNC, "--set", "run.demes=4", "--set", "run.tournaments=200"]
        whole = self.path("whole.h5")
        self.evolve(whole, *longer, ranks=1)
        p, folders, cut = self.four_demes_on_two_ranks("stop", longer)
        p.send_signal(signal.SIGUSR1)
        p.wait(timeout=300)
        self.assertEqual(p.returncode, 0)
        with h5py.File(cut, "r") as f:
            self.assertEqual(f.attrs["status"], "interrupted")
            stops = {int(f[f"demes/{k}"].attrs["checkpoint_tournament"]) for k in range(4)}
        self.assertEqual(len(stops), 1, "one global checkpoint")
        self.assertLess(stops.pop(), 200)
        # The stopped run, twice: resumed on one rank, and on four.
        for copy in self.resume_copies(cut, folders, longer, budget=200):
            self.assert_same_run(whole, copy, demes=4)

    def test_a_dedicated_rank_0_alone_signalled_stops_a_sync_run(self):
        out = self.path("dedicated.h5")
        # The collector alone hears it.
        p, stdout, stderr = self.signal_one_rank(
            3, 0, out, [*BUSY, *SYNC, "--set", "run.collector_rank=dedicated"])
        self.assertEqual(p.returncode, 0, stderr)
        self.assertIn(f"stopped by signal {int(signal.SIGUSR1)}", stdout)
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "interrupted")
            self.assertEqual(len(f["demes"]), 2, "D = ranks − 1 by default")
            stops = {int(f[f"demes/{k}"].attrs["checkpoint_tournament"]) for k in (0, 1)}
            self.assertEqual(len(stops), 1, "one global checkpoint")
            self.assertEqual(stops.pop() % 10, 0, "at an epoch boundary")

    def test_four_demes_killed_on_two_ranks_resume_on_one_and_on_four(self):
        longer = [*BUSY, "--set", "run.demes=4", "--set", "run.tournaments=200"]
        p, folders, cut = self.four_demes_on_two_ranks("kill", longer)
        kill_session(p.pid)  # mpirun and both ranks, kill -9
        p.wait(timeout=60)
        with h5py.File(cut, "r") as f:
            self.assertEqual(f.attrs["status"], "running")
        self.assertEqual(len(list(self.resume_copies(cut, folders, longer, budget=200))), 2)

    def test_resume_on_more_ranks_than_demes_is_refused_in_one_line(self):
        out = self.path("two.h5")
        self.evolve(out)
        before = os.path.getmtime(out)
        for ranks, extra, says in [(4, [], "launch at most 2 ranks"),
                                   (1, ["--set", "run.demes=3"], "it is a run of 2 demes")]:
            with self.subTest(ranks=ranks):
                r = mpirun(ranks, "evolve", "--out", out, "--resume", *SMALL, *extra)
                self.assertEqual(r.returncode, 2)
                lines = strider_lines(r.stderr)
                self.assertEqual(len(lines), 1, r.stderr)
                self.assertIn(says, lines[0])
                self.assertEqual(os.path.getmtime(out), before, "the run file is untouched")

    def test_bad_input_on_two_ranks_prints_one_line_and_exits_2(self):
        out = self.path("bad.h5")
        for bad, says in [(["--set", "migration.probability=1.5"], "migration.probability"),
                          (["--set", "migration.migrants=9"], "population.size"),
                          ([*SYNC, "--set", "run.checkpoint_interval=25"], "multiple"),
                          (["--set", "run.demes=1"], "launch at most 1 rank")]:
            with self.subTest(bad=bad):
                r = mpirun(2, "evolve", "--out", out, *SMALL, *bad)
                self.assertEqual(r.returncode, 2, r.stderr)
                lines = strider_lines(r.stderr)
                self.assertEqual(len(lines), 1, r.stderr)
                self.assertIn(says, lines[0])
                self.assertFalse(os.path.exists(out))
        # A dedicated collector on one rank would leave no rank for the demes.
        r = subprocess.run([STRIDER, "evolve", "--out", out, *SMALL,
                            "--set", "run.collector_rank=dedicated"],
                           capture_output=True, text=True, timeout=120, env=ENV)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertEqual(len(strider_lines(r.stderr)), 1, r.stderr)
        self.assertIn("needs at least 2 ranks", r.stderr)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
