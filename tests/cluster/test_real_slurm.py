"""The cluster scripts under a real Slurm: a one-node cluster started by the test on this
machine (slurm_cluster.py: Debian's Slurm 22.05 daemons and a munged of its own), real
`sbatch` of cluster/strider-run.sbatch with two tasks launched by srun (PMIx), a clean
stop by `scancel --signal=TERM`, a `scontrol requeue` after which the job resumes and
completes its exact budget, and one array task of the Table 4 sweep."""

import os
import re
import tempfile
import time
import tomllib
import unittest

import h5py

from slurm_cluster import SlurmCluster, missing_programs

STRIDER = os.environ["STRIDER_BIN"]
ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
RUN_SCRIPT = os.path.join(ROOT, "cluster", "strider-run.sbatch")
SWEEP_SCRIPT = os.path.join(ROOT, "cluster", "table4-sweep.sbatch")
QUICK = os.path.join(ROOT, "configs", "quick.toml")
# Small but real: P = 8 per deme, 2 s episodes; S = 10 and C = 20 tournaments.
SMALL = ("population.size=8 population.initial_length=16 termination.duration_s=2 "
         "run.stats_interval=10 run.checkpoint_interval=20")
ENDED = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY"}


@unittest.skipIf(os.geteuid() != 0, "slurmd runs jobs as their user: the cluster needs root")
class RealSlurmTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        missing = missing_programs()
        if missing:
            raise RuntimeError(f"no {', '.join(missing)}: scripts/setup.sh installs slurm-wlm "
                               "and munge")
        cls.tmp = tempfile.TemporaryDirectory()
        cls.cluster = SlurmCluster(cls.tmp.name)
        try:
            cls.cluster.start()
        except Exception:
            cls.cluster.stop()
            cls.tmp.cleanup()
            raise

    @classmethod
    def tearDownClass(cls):
        cls.cluster.stop()
        cls.tmp.cleanup()

    def setUp(self):
        self.work = tempfile.mkdtemp(dir=self.tmp.name)
        os.mkdir(os.path.join(self.work, "logs"))  # the scripts' --output folder

    def job_env(self, out, sets, **extra):
        return dict(STRIDER_HOME=ROOT, STRIDER_BIN=STRIDER, STRIDER_CONFIG=QUICK,
                    STRIDER_OUT=out, STRIDER_SETS=sets, OMPI_ALLOW_RUN_AS_ROOT="1",
                    OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", **extra)

    def log(self, job_id):
        name = os.path.join(self.work, "logs", f"strider-{job_id}.log")
        with open(name) as f:
            return f.read()

    def wait_for_checkpoints(self, job_id, out, demes, tournament, timeout=120):
        """Until every deme has a checkpoint file at `tournament` or later."""
        folder = out + ".checkpoint"
        deadline = time.monotonic() + timeout
        while True:
            names = os.listdir(folder) if os.path.isdir(folder) else []
            done = {int(m.group(1)) for m in (re.fullmatch(r"deme-(\d+)\.t(\d+)\.bin", n)
                                               for n in names)
                    if m and int(m.group(2)) >= tournament}
            if done >= set(range(demes)):
                return
            state = self.cluster.job(job_id).get("JobState")
            self.assertNotIn(state, ENDED, self.log(job_id) if state in ENDED else "")
            self.assertLess(time.monotonic(), deadline, self.cluster.logs())
            time.sleep(0.2)

    def test_an_sbatch_of_two_tasks_runs_two_demes_to_a_complete_run_file(self):
        out = os.path.join(self.work, "runs", "two.h5")
        job = self.cluster.sbatch(["--ntasks=2", RUN_SCRIPT], self.work,
                                  self.job_env(out, SMALL + " run.tournaments=40"))
        fields = self.cluster.wait_for(job, ENDED)
        self.assertEqual(fields["JobState"], "COMPLETED", self.log(job))
        self.assertEqual(fields["ExitCode"], "0:0")
        self.assertIn("run complete: 2 demes × 40 tournaments", self.log(job))
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "complete")
            self.assertEqual(int(f.attrs["ranks"]), 2)
            for k in (0, 1):
                self.assertEqual(int(f[f"demes/{k}/stats"]["tournament"][-1]), 40)

    def test_scancel_signal_term_stops_every_rank_with_a_checkpoint_and_no_requeue(self):
        out = os.path.join(self.work, "runs", "stopped.h5")
        job = self.cluster.sbatch(["--ntasks=2", RUN_SCRIPT], self.work,
                                  self.job_env(out, SMALL + " run.tournaments=100000"))
        self.wait_for_checkpoints(job, out, demes=2, tournament=20)
        self.cluster.check(["scancel", "--signal=TERM", job])
        fields = self.cluster.wait_for(job, ENDED)
        log = self.log(job)
        self.assertEqual(fields["JobState"], "COMPLETED", log)  # the ranks exited 0
        self.assertEqual(fields["Restarts"], "0", "not requeued")
        self.assertIn("stopped by signal 15", log)
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "interrupted")
            for k in (0, 1):
                stopped = int(f[f"demes/{k}/stats"]["tournament"][-1])
                self.assertGreaterEqual(stopped, 20)
                self.assertEqual(int(f[f"demes/{k}"].attrs["checkpoint_tournament"]), stopped)

    def test_a_requeued_job_resumes_and_completes_its_exact_budget(self):
        out = os.path.join(self.work, "runs", "requeued.h5")
        budget = 600
        job = self.cluster.sbatch(["--ntasks=2", RUN_SCRIPT], self.work,
                                  self.job_env(out, SMALL + f" run.tournaments={budget}"))
        self.wait_for_checkpoints(job, out, demes=2, tournament=40)
        self.cluster.check(["scontrol", "requeue", job])
        # Slurm holds a requeued job for about two minutes (Reason=BeginTime); an
        # administrator's update lets it start at once. It then finds its run file and
        # resumes it, by itself.
        self.cluster.wait_for(job, {"PENDING"}, timeout=120)
        self.cluster.check(["scontrol", "update", f"JobId={job}", "StartTime=now"])
        deadline = time.monotonic() + 300
        while True:
            fields = self.cluster.job(job)
            if fields["JobState"] in ENDED and fields.get("Restarts") != "0":
                break
            self.assertLess(time.monotonic(), deadline, fields)
            time.sleep(0.3)
        log = self.log(job)
        self.assertEqual(fields["JobState"], "COMPLETED", log)
        self.assertEqual(fields["Restarts"], "1")
        self.assertIn("restart 1", log)
        resumed = re.search(r"resuming .*requeued\.h5 at tournaments (\d+), (\d+) of 600", log)
        self.assertIsNotNone(resumed, log)
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "complete")
            for k in (0, 1):
                # Every S-th row, and the row at the checkpoint where the stop came.
                stop = int(resumed.group(1 + k))
                self.assertGreaterEqual(stop, 40)
                stats = f[f"demes/{k}/stats"]
                self.assertEqual(list(stats["tournament"]),
                                 sorted(set(range(0, budget + 1, 10)) | {stop}),
                                 f"deme {k}: no row lost, none twice")
                self.assertEqual(int(stats["evaluations"][-1]), 8 + 2 * budget)

    def test_one_array_task_of_the_table4_sweep(self):
        sweep = os.path.join(self.work, "sweep")
        task = 34  # setting rmut-0.4 (r_mut = 0.4), its second run
        env = dict(STRIDER_HOME=ROOT, STRIDER_BIN=STRIDER, STRIDER_SWEEP_DIR=sweep,
                   STRIDER_SEED_BASE="100",
                   STRIDER_SETS="run.tournaments=6 population.size=8 "
                                "population.initial_length=16 termination.duration_s=2 "
                                "run.stats_interval=2 run.checkpoint_interval=2")
        job = self.cluster.sbatch([f"--array={task}", SWEEP_SCRIPT], self.work, env)
        fields = self.cluster.wait_for(f"{job}_{task}", ENDED)
        self.assertEqual(fields["JobState"], "COMPLETED", self.cluster.logs())
        with h5py.File(os.path.join(sweep, "rmut-0.4", "run-2.h5"), "r") as f:
            self.assertEqual(f.attrs["status"], "complete")
            self.assertEqual(int(f.attrs["seed"]), 100 + task)
            config = tomllib.loads(f.attrs["config"])
        self.assertEqual(config["evolution"]["mutation"], 0.4)
        self.assertEqual(config["run"]["tournaments"], 6)


if __name__ == "__main__":
    unittest.main()
