"""A disk that fills up mid-run: every write past a file-size limit fails with EFBIG
(RLIMIT_FSIZE, with SIGXFSZ ignored, as a full disk fails them with ENOSPC). Strider
must say so in one line, exit 2, leave no half-written file under a real name, keep what
it wrote before, and never call a run complete that is not."""

import glob
import os
import resource
import shutil
import signal
import subprocess
import tempfile
import unittest

import h5py

STRIDER = os.environ["STRIDER_BIN"]
CONFIGS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "configs")
QUICK = os.path.join(CONFIGS, "quick.toml")


def limited(limit):
    def apply():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return apply


def strider(*args, limit=None, cwd=None):
    return subprocess.run([STRIDER, *args], capture_output=True, text=True, timeout=600,
                          preexec_fn=limited(limit) if limit else None, cwd=cwd)


class FullDiskTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        # MPI's start-up writes files of its own: the smallest limit it starts under.
        cls.limit = None
        with tempfile.TemporaryDirectory() as d:
            for limit in (1 << 20, 2 << 20, 4 << 20, 8 << 20, 16 << 20, 32 << 20):
                r = strider("evolve", "--config", QUICK, "--out", os.path.join(d, "probe.h5"),
                            "--overwrite", "--set", "population.size=4", "--set",
                            "run.tournaments=1", "--set", "termination.duration_s=0.1",
                            limit=limit)
                if r.returncode == 0:
                    cls.limit = limit
                    break
        assert cls.limit, "strider evolve does not start under a 32 MiB file-size limit"

    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)

    def path(self, name):
        return os.path.join(self.dir.name, name)

    def assert_one_line(self, r, needle):
        self.assertEqual(r.returncode, 2, r.stderr)
        lines = [l for l in r.stderr.splitlines() if l.startswith("strider:")]
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertIn(needle, lines[0])

    def assert_no_temporaries(self):
        left = glob.glob(os.path.join(self.dir.name, "**", ".*tmp*"), recursive=True)
        self.assertEqual(left, [], "no temporary file is left behind")

    def test_a_checkpoint_that_does_not_fit_stops_the_run_and_keeps_the_file_honest(self):
        out = self.path("big.h5")
        # About 4.2 KB per individual of ⟨L_i⟩ = 1024 in a checkpoint: one past the limit.
        population = min(1000000, int(1.5 * self.limit / 4000))
        r = strider("evolve", "--config", QUICK, "--out", out, "--set",
                    f"population.size={population}", "--set", "population.initial_length=1024",
                    "--set", "run.tournaments=40", "--set", "run.checkpoint_interval=20",
                    "--set", "termination.duration_s=0.1", limit=self.limit)
        self.assert_one_line(r, "File too large")
        self.assertIn("checkpoint", r.stderr)
        self.assert_no_temporaries()
        with h5py.File(out, "r") as f:  # what was written before is whole, and not "complete"
            self.assertEqual(f.attrs["status"], "running")
            self.assertEqual(int(f["demes/0"].attrs["checkpoint_tournament"]), -1)
        for bin_file in glob.glob(out + ".checkpoint/*.bin"):
            self.assertLessEqual(os.path.getsize(bin_file), self.limit)
        r = strider("evolve", "--config", QUICK, "--out", out, "--resume")
        self.assert_one_line(r, "no checkpoint yet")

    def test_a_run_file_that_stops_fitting_keeps_its_last_complete_version(self):
        out = self.path("run.h5")
        # The run file grows by a statistics row each tournament until it passes the limit.
        sets = ["--set", "population.size=8", "--set", "run.stats_interval=1", "--set",
                "run.checkpoint_interval=1000", "--set", "termination.duration_s=0.1",
                "--set", "population.initial_length=8"]
        limit = self.limit
        first = strider("evolve", "--config", QUICK, "--out", out, *sets, "--set",
                        "run.tournaments=1000000", limit=limit)
        self.assert_one_line(first, "File too large")
        self.assert_no_temporaries()
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "running")
            rows = len(f["demes/0/stats"])
            committed = int(f["demes/0"].attrs["checkpoint_tournament"])
            t = list(f["demes/0/stats"]["tournament"])
        self.assertGreater(rows, 100)
        self.assertGreaterEqual(committed, 0)
        self.assertEqual(t, sorted(set(t)))
        self.assertLessEqual(os.path.getsize(out), limit)

    def test_a_recording_that_does_not_fit_leaves_no_file(self):
        program = self.path("idle.txt")  # no instructions: the robot stands as long as asked
        with open(program, "w") as f:
            f.write("# layout: ode\n")
        record = self.path("walk.h5")
        r = strider("replay", "--program", program, "--config", QUICK, "--seconds", "600",
                    "--no-budget", "--record", record, limit=self.limit)
        self.assert_one_line(r, "walk.h5")
        self.assertFalse(os.path.exists(record))
        self.assert_no_temporaries()


if __name__ == "__main__":
    unittest.main()
