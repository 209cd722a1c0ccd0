"""The notebooks executed headless, as CI and a user without a browser run them
(`jupyter nbconvert --execute`), on a real two-rank run and a real tiny sweep: a cell
that raises fails the test, and every figure each notebook promises must be there."""

import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest
from concurrent.futures import ThreadPoolExecutor

from PIL import Image

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NOTEBOOKS = os.path.join(ROOT, "notebooks")
STRIDER = os.environ["STRIDER_BIN"]
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           PYDEVD_DISABLE_FILE_VALIDATION="1")  # quiets the kernel's debugger notice
# A few seconds per run: P = 8, 60 tournaments of at most 6 s episodes.
TINY = ["--config", os.path.join(ROOT, "configs", "quick.toml"),
        "--set", "population.size=8", "--set", "run.tournaments=60",
        "--set", "termination.duration_s=6", "--set", "run.stats_interval=10",
        "--set", "run.checkpoint_interval=20", "--set", "population.initial_length=32"]

FIGURES = {
    "run_overview": ["overview_fitness.png", "overview_length.png",
                     "overview_terminations.png", "overview_migration.png"],
    "gait": ["gait_feet.png", "gait_distance.png", "gait_snapshots.png",
             "gait_animation.gif", "gait_view.html"],
    "sweep_table5": ["sweep_table5.csv", "sweep_table5.png"],
}


def run(command, env=ENV):
    r = subprocess.run(command, capture_output=True, text=True, timeout=900, env=env)
    if r.returncode != 0:
        raise AssertionError(f"{' '.join(command)} failed:\n{r.stdout}\n{r.stderr}")
    return r


class NotebooksTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="strider-notebooks-test-")
        cls.dir = cls.tmp.name
        cls.run_file = os.path.join(cls.dir, "two.h5")
        cls.sweep = os.path.join(cls.dir, "sweep")
        jobs = [["mpirun", "-np", "2", "--oversubscribe", STRIDER, "evolve",
                 "--out", cls.run_file, *TINY, "--set", "migration.probability=0.5"]]
        for size in (8, 12):  # 2 settings × 2 runs, laid out as cluster/sweep-task.sh does
            os.makedirs(os.path.join(cls.sweep, f"P-{size}"))
            for seed in (1, 2):
                jobs.append([STRIDER, "evolve", "--out",
                             os.path.join(cls.sweep, f"P-{size}", f"run-{seed}.h5"), *TINY,
                             "--set", f"population.size={size}", "--set", f"run.seed={seed}"])
        with ThreadPoolExecutor(2) as pool:  # the two cores
            list(pool.map(run, jobs))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def execute(self, notebook, figures, **env):
        """Execute notebooks/NOTEBOOK.ipynb with the STRIDER_* variables, its figures into
        `figures`; returns the executed notebook's JSON."""
        out = os.path.join(self.dir, "executed-" + os.path.basename(figures))
        run([sys.executable, "-m", "nbconvert", "--to", "notebook", "--execute",
             "--ExecutePreprocessor.timeout=600", "--output-dir", out,
             os.path.join(NOTEBOOKS, notebook + ".ipynb")],
            env=dict(ENV, STRIDER_BIN=STRIDER, STRIDER_FIGURES=figures,
                     TMPDIR=self.dir, **env))  # the gait notebook's replays go there
        for name in FIGURES[notebook]:
            path = os.path.join(figures, name)
            self.assertTrue(os.path.isfile(path), f"{notebook}: no {name}")
            self.assertGreater(os.path.getsize(path), 0, f"{notebook}: {name} is empty")
        with open(os.path.join(out, notebook + ".ipynb")) as f:
            return json.load(f)

    @staticmethod
    def text_of(executed):
        """Everything the cells printed or displayed as text."""
        parts = []
        for cell in executed["cells"]:
            for output in cell.get("outputs", []):
                parts += output.get("text", [])
                for kind in ("text/plain", "text/markdown", "text/html"):
                    parts += output.get("data", {}).get(kind, [])
        return "".join(parts)

    def test_run_overview(self):
        executed = self.execute("run_overview", os.path.join(self.dir, "overview"),
                                STRIDER_RUN=self.run_file)
        text = self.text_of(executed)
        self.assertIn("[population]", text)  # the configuration is shown
        self.assertIn("Open MPI", text)  # and the versions
        self.assertNotIn("No migrations", text)

    def test_run_overview_of_a_run_without_migrations(self):
        one = os.path.join(self.sweep, "P-8", "run-1.h5")
        figures = os.path.join(self.dir, "overview-one")
        executed = self.execute("run_overview", figures, STRIDER_RUN=one)
        self.assertIn("No migrations", self.text_of(executed))

    def test_gait(self):
        figures = os.path.join(self.dir, "gait")
        executed = self.execute("gait", figures, STRIDER_RUN=self.run_file)
        self.assertIn("reproduced", self.text_of(executed))
        with Image.open(os.path.join(figures, "gait_animation.gif")) as gif:
            self.assertGreater(gif.n_frames, 1)
            self.assertLessEqual(gif.n_frames, 60)
        self.assertIn("<iframe srcdoc=", self.text_of(executed))  # the 3-D viewer inline

    def test_sweep_table5(self):
        # The numbers are strider report's (the real command); the notebook lays them out.
        figures = os.path.join(self.dir, "sweep")
        text = self.text_of(self.execute("sweep_table5", figures, STRIDER_SWEEP=self.sweep))
        self.assertIn("font-weight: bold", text)  # the best of the partition, in the table
        with open(os.path.join(figures, "sweep_table5.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 2)
        self.assertEqual(sorted(int(r["population.size"]) for r in rows), [8, 12])
        self.assertEqual([r["n"] for r in rows], ["2", "2"])
        self.assertEqual([r["partition"] for r in rows], ["population.size"] * 2)
        marked = [r["best"].split() for r in rows]
        self.assertIn("max_f_max", marked[0] + marked[1])  # one of the two is the best
        self.assertEqual(len([m for m in marked if "max_f_max" in m]), 1)


class CommittedNotebooksTest(unittest.TestCase):
    def test_they_are_committed_without_outputs_as_the_generator_writes_them(self):
        r = subprocess.run([sys.executable, os.path.join(NOTEBOOKS, "make_notebooks.py"),
                            "--check"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        for notebook in FIGURES:
            with open(os.path.join(NOTEBOOKS, notebook + ".ipynb")) as f:
                nb = json.load(f)
            self.assertEqual(nb["nbformat"], 4)
            code = [c for c in nb["cells"] if c["cell_type"] == "code"]
            self.assertTrue(all(c["outputs"] == [] and c["execution_count"] is None
                                for c in code), notebook)
            self.assertIn("parameters", code[0]["metadata"].get("tags", []), notebook)
            self.assertIn("STRIDER_FIGURES", "".join(code[0]["source"]), notebook)


if __name__ == "__main__":
    unittest.main()
