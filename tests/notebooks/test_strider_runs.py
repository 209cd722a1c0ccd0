"""notebooks/strider_runs.py against real run files: a one-deme run and a two-rank run
with migration made by the real strider binary, read back both through the module and
directly with h5py, so that the module's reshaping is checked against the file."""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np
import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "notebooks"))
import strider_runs as sr  # noqa: E402

STRIDER = os.environ["STRIDER_BIN"]
MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
# Small but real: P = 8, 60 tournaments of 6 s episodes, a few seconds per run.
TINY = ["--config", os.path.join(ROOT, "configs", "quick.toml"),
        "--set", "population.size=8", "--set", "run.tournaments=60",
        "--set", "termination.duration_s=6", "--set", "run.stats_interval=10",
        "--set", "run.checkpoint_interval=20", "--set", "population.initial_length=32"]
# EvoDyn mode (§3.2), as small: 6 generations of P = 8, 4 s episodes.
TINY_EVODYN = ["--config", os.path.join(ROOT, "configs", "quick-evodyn.toml"),
               "--set", "population.size=8", "--set", "run.generations=6",
               "--set", "termination.duration_s=4", "--set", "run.stats_interval=6",
               "--set", "run.checkpoint_interval=12", "--set", "population.initial_length=32"]


def evolve(out, *extra, ranks=1, config=TINY):
    launch = ["mpirun", "-np", str(ranks), "--oversubscribe"] if ranks > 1 else []
    r = subprocess.run([*launch, STRIDER, "evolve", "--out", out, *config, *extra],
                       capture_output=True, text=True, timeout=600, env=MPI_ENV)
    if r.returncode != 0:
        raise AssertionError(f"strider evolve failed:\n{r.stderr}")


class RunFileTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="strider-runs-test-")
        cls.one = os.path.join(cls.dir, "one.h5")
        cls.two = os.path.join(cls.dir, "two.h5")
        evolve(cls.one, "--set", "run.seed=3")
        evolve(cls.two, "--set", "run.seed=5", "--set", "migration.probability=0.5", ranks=2)
        cls.evodyn = os.path.join(cls.dir, "evodyn.h5")
        evolve(cls.evodyn, config=TINY_EVODYN)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def path(self, name):
        return os.path.join(self.dir, name)

    # -- metadata and the checks on opening

    def test_metadata_are_the_root_attributes_as_python_values(self):
        md = sr.metadata(self.two)
        self.assertEqual(md["format"], "strider-run")
        self.assertEqual(md["schema_version"], 5)
        self.assertEqual((md["mode"], md["seed"], md["ranks"], md["demes"]), ("ode", 5, 2, 2))
        self.assertEqual(md["status"], "complete")
        self.assertIsInstance(md["hosts"], list)
        self.assertEqual(len(md["hosts"]), 2)
        self.assertTrue(all(isinstance(h, str) and h for h in md["hosts"]))
        self.assertIn("[population]", md["config"])
        self.assertIn("size = 8", md["config"])
        self.assertIsInstance(md["strider_version"], str)
        self.assertEqual(sr.metadata(self.one)["demes"], 1)

    def test_a_file_that_is_not_a_run_file_is_refused_naming_it(self):
        other = self.path("other.h5")
        with h5py.File(other, "w") as f:
            f["x"] = np.arange(3)
        with self.assertRaises(ValueError) as e:
            sr.stats(other)
        self.assertIn(other, str(e.exception))
        self.assertIn("not a Strider run file", str(e.exception))

        text = self.path("notes.h5")
        with open(text, "w") as f:
            f.write("not HDF5\n")
        with self.assertRaises(ValueError) as e:
            sr.metadata(text)
        self.assertIn(text, str(e.exception))
        self.assertIn("not an HDF5 file", str(e.exception))

    def test_a_newer_schema_is_refused_naming_file_and_version(self):
        newer = self.path("newer.h5")
        shutil.copy(self.one, newer)
        with h5py.File(newer, "a") as f:
            f.attrs["schema_version"] = np.int64(6)
        for read in (sr.metadata, sr.stats, sr.champions, sr.migrations):
            with self.assertRaises(ValueError) as e:
                read(newer)
            self.assertIn(newer, str(e.exception))
            self.assertIn("schema_version 6", str(e.exception))

    def test_older_files_read_with_the_columns_added_later_at_zero(self):
        older = self.path("older.h5")
        shutil.copy(self.one, older)
        with h5py.File(older, "a") as f:
            rows = f["demes/0/stats"][()]
            later = ("generation", "reused_episodes", "reused_steps")
            keep = [n for n in rows.dtype.names if n not in later]
            del f["demes/0/stats"]
            f["demes/0/stats"] = rows[keep]
            # Schema 4's first step forward and schema 5's weight over a foot, in the
            # champions and /champion.
            table = f["demes/0/champions"]
            rows, attrs = table[()], dict(table.attrs)
            later = ("first_step_ahead_s", "weight_over_foot_s")
            keep = [n for n in rows.dtype.names if n not in later]
            del f["demes/0/champions"]
            f["demes/0/champions"] = rows[keep]
            f["demes/0/champions"].attrs.update(attrs)
            del f["champion"].attrs["first_step_ahead_s"]
            del f["champion"].attrs["weight_over_foot_s"]
            f.attrs["schema_version"] = np.int64(1)
        s = sr.stats(older)
        self.assertTrue((s["generation"] == 0).all())
        self.assertTrue((s["reused_steps"] == 0).all())
        self.assertEqual(len(s), len(sr.stats(self.one)))
        c = sr.champions(older)
        self.assertEqual(len(c), len(sr.champions(self.one)))
        self.assertTrue(c["first_step_ahead_s"].isna().all())
        self.assertIsNone(sr.champion(older)["first_step_ahead_s"])
        self.assertTrue(c[c["deme"] == 0]["weight_over_foot_s"].isna().all())
        self.assertIsNone(sr.champion(older)["weight_over_foot_s"])

    # -- stats and champions

    def test_stats_rows_are_h5py_rows_of_every_deme(self):
        s = sr.stats(self.two)
        with h5py.File(self.two, "r") as f:
            total = 0
            for k in range(2):
                rows = f[f"demes/{k}/stats"][()]
                mine = s[s["deme"] == k].reset_index(drop=True)
                self.assertEqual(len(mine), len(rows))
                self.assertGreater(len(rows), 5)  # 60 tournaments, a row every 10, and 0
                for field in rows.dtype.names:
                    np.testing.assert_array_equal(mine[field].to_numpy(), rows[field], field)
                total += len(rows)
        self.assertEqual(len(s), total)
        self.assertEqual(list(s.columns[:2]), ["deme", "tournament"])

    def test_champions_name_their_termination_and_keep_their_genome(self):
        c = sr.champions(self.two)
        with h5py.File(self.two, "r") as f:
            for k in range(2):
                rows = f[f"demes/{k}/champions"][()]
                names = list(f[f"demes/{k}/champions"].attrs["termination_names"])
                mine = c[c["deme"] == k].reset_index(drop=True)
                self.assertEqual(len(mine), len(rows))
                np.testing.assert_array_equal(mine["fitness"], rows["fitness"])
                np.testing.assert_array_equal(mine["termination_code"], rows["termination"])
                self.assertEqual(list(mine["termination"]),
                                 [names[code] for code in rows["termination"]])
                self.assertEqual(list(mine["program"]), [p.decode() for p in rows["program"]])
                self.assertTrue(all(len(r) == 0 for r in mine["reals"]))  # ODE mode
                # The first step forward's time, NaN where the file has -1 (none).
                at = rows["first_step_ahead_s"]
                np.testing.assert_array_equal(mine["first_step_ahead_s"],
                                              np.where(at == -1.0, np.nan, at))
                np.testing.assert_array_equal(mine["weight_over_foot_s"],
                                              rows["weight_over_foot_s"])
                self.assertTrue((rows["weight_over_foot_s"] >= 0).all())
            self.assertEqual(c["fitness"].max(), f["champion"].attrs["fitness"])
            best = sr.champion(self.two)
            self.assertEqual(best["id"], int(f["champion"].attrs["id"]))
            self.assertIn(best["id"], set(c["id"]))
            self.assertEqual(best["fitness"], c["fitness"].max())
            stored = float(f["champion"].attrs["first_step_ahead_s"])
            self.assertEqual(best["first_step_ahead_s"], None if stored == -1.0 else stored)
            self.assertEqual(best["weight_over_foot_s"],
                             float(f["champion"].attrs["weight_over_foot_s"]))
        self.assertTrue(c["program"].str.contains("\n# layout: ode\n").all())
        self.assertTrue(set(c["termination"]) <= {"time_limit", "fall", "energy", "early_stop",
                                                  "blow_up"})

    # -- migrations

    def test_a_run_without_migrations_keeps_the_columns(self):
        m = sr.migrations(self.one)
        self.assertTrue(m.empty)
        self.assertEqual(list(m.columns), sr.MIGRATION_COLUMNS)
        matrix = sr.migration_matrix(m, 1)
        self.assertEqual(matrix.shape, (1, 1))
        self.assertEqual(int(matrix.to_numpy().sum()), 0)
        outcomes = sr.migrant_outcomes(m, sr.stats(self.one), 1)
        self.assertEqual(list(outcomes["arrivals"]), [0])

    def test_the_migration_matrix_counts_every_arrival(self):
        m = sr.migrations(self.two)
        s = sr.stats(self.two)
        matrix = sr.migration_matrix(m, 2)
        with h5py.File(self.two, "r") as f:
            rows = f["migrations"][()]
        self.assertGreater(len(rows), 0)
        self.assertEqual(len(m), len(rows))
        np.testing.assert_array_equal(m["id"], rows["id"])
        self.assertEqual(int(matrix.to_numpy().sum()), len(rows))
        self.assertEqual(list(np.diag(matrix)), [0, 0])  # no deme migrates to itself
        self.assertEqual(matrix.loc[0, 1], int(np.sum((rows["source"] == 0) &
                                                      (rows["destination"] == 1))))
        last = s.groupby("deme").tail(1).set_index("deme")
        for k in range(2):
            self.assertEqual(int(matrix[k].sum()), int(last.loc[k, "migrants_in"]), k)
            self.assertLessEqual(int(matrix.loc[k].sum()), int(last.loc[k, "migrants_out"]))

    def test_migrant_outcomes_per_destination(self):
        m = sr.migrations(self.two)
        s = sr.stats(self.two)
        outcomes = sr.migrant_outcomes(m, s, 2)
        matrix = sr.migration_matrix(m, 2)
        self.assertEqual(list(outcomes["arrivals"]), list(matrix.sum(axis=0)))
        for k in range(2):
            into = m[m["destination"] == k]
            self.assertEqual(outcomes.loc[k, "produced_best"], int(into["produced_best"].sum()))
            self.assertAlmostEqual(outcomes.loc[k, "mean_migrant_fitness"], into["fitness"].mean())
        arrivals = sr.migrant_arrivals(m, s)
        self.assertEqual(list(arrivals["id"]), list(m["id"]))  # same rows, same order
        self.assertFalse(arrivals["destination_best"].isna().any())

    def test_the_destination_best_is_its_last_stats_row_at_or_before_the_arrival(self):
        stats = pd.DataFrame({"deme": [0, 0, 1, 1, 1], "tournament": [0, 10, 0, 10, 20],
                              "best": [100.0, 150.0, 1.0, 2.0, 3.0]})
        m = pd.DataFrame({"tournament": [5, 5, 5, 5, 5], "source": [0, 0, 0, 0, 1],
                          "destination": [1, 1, 1, 1, 0], "id": [1, 2, 3, 4, 5],
                          "fitness": [1.5, 0.5, 2.0, 9.0, 120.0],
                          "arrival_tournament": [9, 0, 10, 25, 12],
                          "produced_best": [0, 1, 0, 1, 0]})
        a = sr.migrant_arrivals(m, stats)
        self.assertEqual(list(a["destination_best"]), [1.0, 1.0, 2.0, 3.0, 150.0])
        self.assertEqual(list(a["beat_best"]), [True, False, False, True, False])
        o = sr.migrant_outcomes(m, stats, 3)
        self.assertEqual(list(o["arrivals"]), [1, 4, 0])
        self.assertEqual(list(o["produced_best"]), [0, 2, 0])
        self.assertEqual(list(o["beat_best"]), [0, 2, 0])
        self.assertAlmostEqual(o.loc[1, "mean_destination_best"], 7.0 / 4)
        self.assertTrue(np.isnan(o.loc[2, "mean_migrant_fitness"]))

    # -- trajectories

    def test_support_phases_of_a_constructed_contact_array(self):
        t = np.arange(10) * 0.5
        contact = np.array([[1, 1], [1, 1], [1, 0], [1, 0], [1, 0],
                            [1, 1], [0, 1], [0, 0], [0, 1], [0, 1]])
        self.assertEqual(sr.support_phases(t, contact),
                         [(0.0, 1.0, "double"), (1.0, 2.5, "left"), (2.5, 3.0, "double"),
                          (3.0, 3.5, "right"), (3.5, 4.0, "flight"), (4.0, 4.5, "right")])
        self.assertEqual(sr.support_phases(t[:1], contact[:1]), [(0.0, 0.0, "double")])
        self.assertEqual(sr.support_phases([], np.zeros((0, 2))), [])

    def test_the_champion_replays_into_a_trajectory(self):
        traj_path = self.path("champion.traj.h5")
        result = sr.replay_champion(self.two, traj_path, binary=STRIDER)
        self.assertTrue(result["reproduced"])
        t = sr.read_trajectory(traj_path)
        n = len(t.time)
        self.assertEqual(n, result["steps"])  # every step recorded
        self.assertTrue(np.all(np.diff(t.time) > 0))
        for name in ("left_foot", "right_foot", "pelvis", "centre_of_mass"):
            self.assertEqual(getattr(t, name).shape, (n, 3), name)
        self.assertEqual(t.foot_contact.shape, (n, 2))
        self.assertEqual(t.foot_contact.dtype, bool)
        self.assertEqual(t.joint_angles.shape, (n, 26))
        self.assertEqual(len(t.dof_names), 26)
        self.assertEqual(t.attrs["model"], "humanoid26")
        # distance_m is from the start pose; the first sample is after the first step
        self.assertAlmostEqual(t.centre_of_mass[-1, 0] - t.centre_of_mass[0, 0],
                               result["distance_m"], places=3)
        if not t.has_skeleton:  # a trajectory file from before the skeleton datasets
            lines = sr.stick_figure(t, n - 1)
            np.testing.assert_array_equal(lines[0], [t.pelvis[-1], t.left_foot[-1]])
            np.testing.assert_array_equal(lines[1], [t.pelvis[-1], t.right_foot[-1]])

    def test_an_earlier_champion_replays_from_its_program_and_the_run_config(self):
        c = sr.champions(self.two)
        first = c[c["deme"] == 0].iloc[0]
        config = sr.metadata(self.two)["config"]
        result = sr.replay_program(first["program"], config, self.path("first.traj.h5"),
                                   self.dir, reals=first["reals"], binary=STRIDER)
        self.assertEqual(result["fitness"], first["fitness"])
        self.assertEqual(result["steps"], first["steps"])

    def test_evodyn_champions_keep_their_84_reals_and_replay_with_them(self):
        c = sr.champions(self.evodyn)
        with h5py.File(self.evodyn, "r") as f:
            reals = f["demes/0/champion_reals"][()]
            offsets = f["demes/0/champion_real_offsets"][()]
        self.assertEqual(len(c), len(offsets) - 1)
        for i, row in c.iterrows():
            np.testing.assert_array_equal(row["reals"], reals[offsets[i]:offsets[i + 1]])
            self.assertEqual(len(row["reals"]), 84)
        self.assertTrue(c["program"].str.contains("\n# layout: evodyn\n").all())
        last = c.iloc[-1]
        result = sr.replay_program(last["program"], sr.metadata(self.evodyn)["config"],
                                   self.path("evodyn.traj.h5"), self.dir, reals=last["reals"],
                                   binary=STRIDER)
        self.assertEqual(result["fitness"], last["fitness"])
        self.assertEqual(sr.read_trajectory(self.path("evodyn.traj.h5")).attrs["model"],
                         "biped14")

    def test_the_skeleton_is_read_and_drawn_when_the_file_has_it(self):
        traj_path = self.path("skeleton.traj.h5")
        sr.replay_champion(self.one, traj_path, binary=STRIDER)
        n = len(sr.read_trajectory(traj_path).time)
        bodies = np.random.default_rng(1).normal(size=(n, 3, 3))
        anchors = np.random.default_rng(2).normal(size=(n, 2, 3))
        with h5py.File(traj_path, "a") as f:
            for name in ("body_names", "joint_names", "joint_bodies"):
                if name in f:
                    del f[name]
            for name in ("body_positions", "joint_anchors"):
                if name in f["observables"]:
                    del f["observables"][name]
            f.create_dataset("body_names", data=["pelvis", "thigh", "shin"],
                             dtype=h5py.string_dtype())
            f.create_dataset("joint_names", data=["hip", "knee"], dtype=h5py.string_dtype())
            f["joint_bodies"] = np.array([[0, 1], [1, 2]], dtype=np.int64)
            f["observables/body_positions/value"] = bodies
            f["observables/joint_anchors/value"] = anchors
        t = sr.read_trajectory(traj_path)
        self.assertTrue(t.has_skeleton)
        self.assertEqual(t.body_names, ["pelvis", "thigh", "shin"])
        self.assertEqual(t.joint_names, ["hip", "knee"])
        self.assertEqual(t.body_positions.shape, (n, 3, 3))
        lines = sr.stick_figure(t, 4)
        self.assertEqual(len(lines), 2)
        np.testing.assert_array_equal(lines[0], [bodies[4, 0], anchors[4, 0], bodies[4, 1]])
        np.testing.assert_array_equal(lines[1], [bodies[4, 1], anchors[4, 1], bodies[4, 2]])


class CommandTest(unittest.TestCase):
    def test_strider_bin_follows_the_environment_and_says_when_it_is_missing(self):
        self.assertEqual(sr.strider_bin(STRIDER), shutil.which(STRIDER))
        old = os.environ.get("STRIDER_BIN")
        try:
            os.environ["STRIDER_BIN"] = "/nonexistent/strider"
            with self.assertRaises(FileNotFoundError) as e:
                sr.strider_bin()
            self.assertIn("/nonexistent/strider", str(e.exception))
        finally:
            os.environ["STRIDER_BIN"] = old

    def test_a_failing_command_raises_with_its_stderr(self):
        with self.assertRaises(sr.StriderError) as e:
            sr.run_strider("replay", "--from", "/nonexistent/run.h5", binary=STRIDER)
        self.assertIn("/nonexistent/run.h5", str(e.exception))
        self.assertIn("exited with", str(e.exception))


class Table5Test(unittest.TestCase):
    """table5() only lays out what `strider report --json` computed."""

    REPORT = {
        "runs": [],
        "varied": ["population.size", "evolution.crossover"],
        "settings": [
            {"parameters": {"population.size": 128, "evolution.crossover": 0.8},
             "runs": ["d1.h5", "d2.h5"], "n": 2, "max_f_max": 7303.0, "mean_f_max": 6760.0,
             "s_f_max": 480.0, "mean_f_avg": 6535.0,
             "partitions": ["population.size", "evolution.crossover"],
             "best_in": {"population.size": ["max_f_max", "mean_f_max", "mean_f_avg"],
                         "evolution.crossover": ["mean_f_max", "mean_f_avg"]}},
            {"parameters": {"population.size": 8, "evolution.crossover": 0.8},
             "runs": ["p.h5"], "n": 1, "max_f_max": 5728.0, "mean_f_max": 5728.0,
             "s_f_max": None, "mean_f_avg": 3475.0, "partitions": ["population.size"],
             "best_in": {}},
            {"parameters": {"population.size": 128, "evolution.crossover": 0.0},
             "runs": ["c.h5"], "n": 1, "max_f_max": 7943.0, "mean_f_max": 6054.0,
             "s_f_max": None, "mean_f_avg": 4621.0, "partitions": ["evolution.crossover"],
             "best_in": {"evolution.crossover": ["max_f_max"]}},
            {"parameters": {"population.size": 8, "evolution.crossover": 0.0},
             "runs": ["x.h5"], "n": 1, "max_f_max": 1.0, "mean_f_max": 1.0,
             "s_f_max": None, "mean_f_avg": 1.0, "partitions": [], "best_in": {}},
        ],
    }

    def test_each_partition_repeats_the_default_and_marks_its_best(self):
        t = sr.table5(self.REPORT)
        self.assertEqual(list(t.columns), ["partition", "population.size", "evolution.crossover",
                                           "n", "max_f_max", "mean_f_max", "s_f_max",
                                           "mean_f_avg", "best"])
        self.assertEqual(list(t["partition"]), ["population.size"] * 2 +
                         ["evolution.crossover"] * 2 + [""])
        self.assertEqual(list(t["population.size"]), [128, 8, 128, 128, 8])
        self.assertEqual(list(t["best"]), ["max_f_max mean_f_max mean_f_avg", "",
                                           "mean_f_max mean_f_avg", "max_f_max", ""])
        self.assertTrue(np.isnan(t["s_f_max"][1]))
        self.assertEqual(t["s_f_max"][0], 480.0)


if __name__ == "__main__":
    unittest.main()
