"""`strider report` over real run files: one run's summary, and a sweep's Table 5 checked
against the run files as h5py reads them."""

import csv
import io
import json
import os
import shutil
import statistics
import subprocess
import tempfile
import unittest

import h5py

STRIDER = os.environ["STRIDER_BIN"]
CONFIGS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "configs")
TINY = ["--config", os.path.join(CONFIGS, "quick.toml"), "--set", "run.tournaments=40",
        "--set", "termination.duration_s=4", "--set", "run.stats_interval=10",
        "--set", "run.checkpoint_interval=20"]
# A miniature Table 4: a default setting and one change of each of three keys, plus a
# setting that changes two keys at once (in no partition). The default has two runs.
DEFAULT = {"population.size": 8, "population.initial_length": 16, "evolution.crossover": 0.8}
SWEEP = [
    ("default-s1", {}, 1),
    ("default-s2", {}, 2),
    ("p12", {"population.size": 12}, 1),
    ("l8", {"population.initial_length": 8}, 1),
    ("pc0", {"evolution.crossover": 0.0}, 1),
    ("p12-l8", {"population.size": 12, "population.initial_length": 8}, 1),
]


def strider(*args):
    return subprocess.run([STRIDER, *args], capture_output=True, text=True, timeout=600)


def last_rows(path):
    with h5py.File(path, "r") as f:
        return [f[f"demes/{k}/stats"][-1] for k in range(int(f.attrs["demes"]))]


class ReportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.files = {}
        for name, changes, seed in SWEEP:
            out = os.path.join(cls.tmp.name, name + ".h5")
            sets = []
            for key, value in {**DEFAULT, **changes, "run.seed": seed}.items():
                sets += ["--set", f"{key}={value}"]
            r = strider("evolve", "--out", out, *TINY, *sets)
            assert r.returncode == 0, r.stderr
            cls.files[name] = out

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def report(self, *args):
        r = strider("report", *args)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r.stdout

    def assert_refused(self, args, needle):
        r = strider("report", *args)
        self.assertEqual(r.returncode, 2, r.stdout)
        lines = r.stderr.splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertTrue(lines[0].startswith("strider: "), lines[0])
        self.assertIn(needle, lines[0])
        self.assertEqual(r.stdout, "")

    def test_one_run_summarises_its_last_statistics_and_champion(self):
        path = self.files["p12"]
        data = json.loads(self.report(path, "--json"))
        (run,) = data["runs"]
        (row,) = last_rows(path)
        self.assertEqual(run["tournaments"], 40)
        self.assertEqual(run["demes"][0]["best"], row["best"])
        self.assertEqual(run["demes"][0]["mean"], row["mean"])
        self.assertEqual(run["demes"][0]["evaluations"], row["evaluations"])
        self.assertEqual(run["f_max"], row["best"])
        self.assertEqual(run["f_avg"], row["mean"])
        with h5py.File(path, "r") as f:
            best = f["demes/0/champions"][-1]
            self.assertEqual(run["champion"]["fitness"], best["fitness"])
            self.assertEqual(run["champion"]["id"], int(best["id"]))
            self.assertEqual(run["seed"], int(f.attrs["seed"]))
        self.assertEqual(data["varied"], [])
        text = self.report(path)
        self.assertIn("ode mode, seed 1, 1 rank, complete", text)
        self.assertIn(f"fitness {run['champion']['fitness']:.6g}", text)
        rows = list(csv.DictReader(io.StringIO(self.report(path, "--csv"))))
        self.assertEqual(len(rows), 1)
        self.assertEqual(float(rows[0]["best"]), row["best"])

    def test_a_sweep_gives_table_5_per_setting(self):
        data = json.loads(self.report(*self.files.values(), "--json"))
        self.assertEqual(data["varied"], ["population.size", "population.initial_length",
                                          "evolution.crossover"])
        self.assertEqual(data["defaults"], DEFAULT)
        self.assertEqual(len(data["settings"]), 5)
        by_params = {json.dumps(s["parameters"], sort_keys=True): s for s in data["settings"]}
        for name, changes, _ in SWEEP:
            if name == "default-s2":
                continue
            setting = by_params[json.dumps({**DEFAULT, **changes}, sort_keys=True)]
            members = [self.files[name]] + ([self.files["default-s2"]] if not changes else [])
            self.assertEqual(sorted(setting["runs"]), sorted(members))
            f_max = [max(r["best"] for r in last_rows(p)) for p in members]
            f_avg = [statistics.fmean(r["mean"] for r in last_rows(p)) for p in members]
            self.assertEqual(setting["max_f_max"], max(f_max))
            self.assertAlmostEqual(setting["mean_f_max"], statistics.fmean(f_max), places=12)
            self.assertAlmostEqual(setting["mean_f_avg"], statistics.fmean(f_avg), places=12)
            if len(members) > 1:  # the sample deviation, n − 1 (as Table 5's s(f_max))
                self.assertAlmostEqual(setting["s_f_max"], statistics.stdev(f_max), places=9)
            else:
                self.assertIsNone(setting["s_f_max"])
            # The default is in every partition; a one-key change in its key's only; the
            # two-key change in none.
            expected = list(data["varied"]) if not changes else (
                list(changes) if len(changes) == 1 else [])
            self.assertEqual(setting["partitions"], expected, name)

    def test_the_best_of_each_partition_is_marked(self):
        data = json.loads(self.report(*self.files.values(), "--json"))
        for key in data["varied"]:
            members = [s for s in data["settings"] if key in s["partitions"]]
            self.assertEqual(len(members), 2)  # the default and the one change
            for column in ("max_f_max", "mean_f_max", "mean_f_avg"):
                top = max(s[column] for s in members)
                marked = [s for s in members if column in s["best_in"][key]]
                self.assertEqual([s[column] for s in marked], [top] * len(marked))
                self.assertGreaterEqual(len(marked), 1)
        text = self.report(*self.files.values())
        self.assertIn("Table 5 over 6 runs in 5 settings", text)
        self.assertIn("population.initial_length varied", text)
        self.assertIn("settings in no partition", text)
        rows = list(csv.DictReader(io.StringIO(self.report(*self.files.values(), "--csv"))))
        self.assertEqual(len(rows), 5)
        self.assertEqual(set(rows[0]), {"population.size", "population.initial_length",
                                        "evolution.crossover", "n", "max_f_max", "mean_f_max",
                                        "s_f_max", "mean_f_avg"})

    def test_bad_input_gets_one_line_and_exit_2(self):
        tmp = self.tmp.name
        good = self.files["p12"]
        self.assert_refused([os.path.join(tmp, "missing.h5")], "missing.h5")
        plain = os.path.join(tmp, "plain.h5")
        with h5py.File(plain, "w") as f:
            f["x"] = 1
        self.assert_refused([plain], "plain.h5")
        newer = os.path.join(tmp, "newer.h5")
        shutil.copy(good, newer)
        with h5py.File(newer, "r+") as f:
            f.attrs["schema_version"] = 99
        self.assert_refused([newer], "newer.h5")
        broken = os.path.join(tmp, "broken.h5")
        shutil.copy(good, broken)
        with h5py.File(broken, "r+") as f:
            del f["demes/0/stats"]
        self.assert_refused([broken], "broken.h5")
        self.assert_refused([good, good], "given twice")
        self.assert_refused([good, "--json", "--csv"], "not both")
        r = strider("report")
        self.assertEqual(r.returncode, 2)


if __name__ == "__main__":
    unittest.main()
