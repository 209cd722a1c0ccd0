"""The cluster scripts (cluster/): they parse, the Table 4 sweep has the paper's tasks, and a
task really runs, resumes, and on SIGUSR1 checkpoints and asks Slurm to requeue it (with a
stand-in `scontrol`). No Slurm is needed: STRIDER_LAUNCHER=none runs strider as one rank."""

import glob
import os
import re
import shlex
import shutil
import signal
import subprocess
import tempfile
import time
import tomllib
import unittest

import h5py

STRIDER = os.environ["STRIDER_BIN"]
ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
CLUSTER = os.path.join(ROOT, "cluster")
SWEEP_TASK = os.path.join(CLUSTER, "sweep-task.sh")
LIB = os.path.join(CLUSTER, "lib.sh")
# The scripts that run (lib.sh is only sourced by them).
SCRIPTS = sorted(set(glob.glob(os.path.join(CLUSTER, "*.sh")) +
                     glob.glob(os.path.join(CLUSTER, "*.sbatch"))) - {LIB})

# Table 4: the paper's name, the config key, the four values, the default (Table 5's).
FACTORS = {
    "P": ("population.size", [8, 32, 128, 512], 128),
    "<L_i>": ("population.initial_length", [32, 64, 128, 256], 128),
    "p_c": ("evolution.crossover", [0.0, 0.2, 0.8, 1.0], 0.8),
    "r_mut": ("evolution.mutation", [0.1, 0.2, 0.4, 0.8], 0.2),
    "E_i": ("termination.energy_budget", [32, 128, 256, 512], 128),
}
KEYS = [key for key, _, _ in FACTORS.values()]
DEFAULT = tuple(default for _, _, default in FACTORS.values())

# A real but tiny run: P = 8 and 6 tournaments of 2 s episodes, about 0.3 s. The factors
# shrunk here are P and <L_i>, so the tests run tasks whose own factor is another one.
SHRINK = ("run.tournaments=6 population.size=8 population.initial_length=16 "
          "termination.duration_s=2 run.stats_interval=2 run.checkpoint_interval=2")
# The same, long enough to be stopped by a signal part way.
LONG = SHRINK.replace("run.tournaments=6", "run.tournaments=100000")

RMUT_04_RUN_2 = 34  # setting rmut-0.4 (r_mut = 0.4), its second run
PC_00_RUN_1 = 21    # setting pc-0.0 (p_c = 0.0), its first run


def clean_env(**extra):
    """The environment without any Slurm job or Strider setting that the caller may be in."""
    env = {k: v for k, v in os.environ.items()
           if not k.startswith("SLURM_") and not k.startswith("STRIDER_")}
    env["STRIDER_BIN"] = STRIDER
    env.update(extra)
    return env


def run(args, cwd=None, **env):
    return subprocess.run(args, capture_output=True, text=True, timeout=120, cwd=cwd,
                          env=clean_env(**env))


def number(text):
    return float(text) if "." in text else int(text)


def effective(sets):
    """The value each key ends with after a list of key=value overrides: the last one wins."""
    values = {}
    for s in sets:
        key, value = s.split("=", 1)
        values[key] = value
    return values


def command_sets(command):
    """The --set overrides of a printed command line, in order."""
    words = shlex.split(command)
    return [words[i + 1] for i, w in enumerate(words) if w == "--set"]


def sweep_list(**env):
    r = run([SWEEP_TASK, "--list"], **env)
    assert r.returncode == 0, r.stderr
    tasks = []
    for line in r.stdout.splitlines():
        if line.startswith("#"):
            continue
        task_id, name, run_number, seed, out, *overrides = line.split()
        tasks.append({"id": int(task_id), "name": name, "run": int(run_number),
                      "seed": int(seed), "out": out, "overrides": overrides})
    return tasks


class ScriptsTest(unittest.TestCase):
    def test_every_script_parses_with_bash_n(self):
        self.assertEqual(len(SCRIPTS), 4, SCRIPTS)
        for script in SCRIPTS + [LIB]:
            with self.subTest(script=os.path.basename(script)):
                r = run(["bash", "-n", script])
                self.assertEqual(r.returncode, 0, r.stderr)

    @unittest.skipUnless(shutil.which("shellcheck"), "shellcheck is not installed")
    def test_shellcheck_finds_nothing(self):
        # -x -P SCRIPTDIR: follow `source lib.sh`, so lib.sh's variables are known.
        r = run(["shellcheck", "-x", "-P", "SCRIPTDIR", *SCRIPTS])
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)

    def test_the_scripts_that_run_are_executable_and_lib_sh_is_only_sourced(self):
        for script in SCRIPTS:
            self.assertTrue(os.access(script, os.X_OK), script)
        self.assertFalse(os.access(LIB, os.X_OK))

    def test_batch_scripts_ask_for_the_warning_signal_requeue_and_an_appended_log(self):
        for name in ["strider-run.sbatch", "table4-sweep.sbatch"]:
            with open(os.path.join(CLUSTER, name)) as f:
                directives = [line.split(None, 1)[1].strip() for line in f
                              if line.startswith("#SBATCH ")]
            with self.subTest(script=name):
                for wanted in ["--signal=B:USR1@300", "--requeue", "--open-mode=append"]:
                    self.assertIn(wanted, directives)
                for prefix in ["--ntasks=", "--time=", "--job-name=", "--output="]:
                    self.assertTrue(any(d.startswith(prefix) for d in directives), prefix)

    def test_the_array_covers_exactly_the_sweep_tasks(self):
        with open(os.path.join(CLUSTER, "table4-sweep.sbatch")) as f:
            array = re.search(r"^#SBATCH --array=(\S+)$", f.read(), re.M).group(1)
        self.assertEqual(array, f"0-{len(sweep_list()) - 1}")


class SweepListTest(unittest.TestCase):
    def test_48_tasks_with_distinct_seeds_and_outputs(self):
        tasks = sweep_list()
        self.assertEqual(len(tasks), 48)
        self.assertEqual([t["id"] for t in tasks], list(range(48)))
        self.assertEqual(len({t["seed"] for t in tasks}), 48)
        self.assertEqual(len({t["out"] for t in tasks}), 48)
        self.assertEqual([t["seed"] for t in tasks], list(range(1, 49)), "seed = 1 + task id")
        for t in tasks:
            self.assertEqual(t["out"], f"sweep/{t['name']}/run-{t['run']}.h5")
            self.assertEqual(t["overrides"][-1], f"run.seed={t['seed']}")

    def test_16_settings_of_three_runs_each_factor_varied_alone_through_its_four_values(self):
        settings = {}
        for t in sweep_list():
            values = effective(t["overrides"])
            self.assertEqual(sorted(k for k in values if k != "run.seed"), sorted(KEYS),
                             "every task sets all five factors")
            setting = tuple(number(values[k]) for k in KEYS)
            settings.setdefault(setting, set()).add((t["name"], t["run"]))
        self.assertEqual(len(settings), 16)
        for setting, runs in settings.items():
            self.assertEqual(len(runs), 3, setting)
            self.assertEqual(len({name for name, _ in runs}), 1, "one name per setting")
        self.assertEqual({name for name, _ in settings[DEFAULT]}, {"default"})
        # Table 5's partitions: each factor through its four values, the others at default.
        for i, (paper_name, (key, values, _)) in enumerate(FACTORS.items()):
            with self.subTest(factor=paper_name):
                seen = [s[i] for s in settings
                        if all(s[j] == DEFAULT[j] for j in range(len(KEYS)) if j != i)]
                self.assertEqual(sorted(seen), values)
        # 20 Table 5 rows: 5 partitions × 4 values, the default row shared by all five.
        self.assertEqual(sum(len(v) for _, v, _ in FACTORS.values()), 20)

    def test_setting_names_are_readable(self):
        names = {t["name"] for t in sweep_list()}
        for name in ["default", "P-8", "P-512", "L-32", "L-256", "pc-0.0", "pc-1.0",
                     "rmut-0.1", "rmut-0.8", "Ei-32", "Ei-512"]:
            self.assertIn(name, names)

    def test_seeds_start_at_STRIDER_SEED_BASE_and_outputs_go_under_STRIDER_SWEEP_DIR(self):
        tasks = sweep_list(STRIDER_SEED_BASE="1000", STRIDER_SWEEP_DIR="/data/t4")
        self.assertEqual([t["seed"] for t in tasks], list(range(1000, 1048)))
        self.assertTrue(all(t["out"].startswith("/data/t4/") for t in tasks))

    def test_a_task_id_outside_0_to_47_or_a_bad_argument_exits_2(self):
        for args in (["48"], ["-1"], ["x"], [], ["--dry-run"], ["--list", "3"]):
            with self.subTest(args=args):
                r = run([SWEEP_TASK, *args])
                self.assertEqual(r.returncode, 2, r.stdout + r.stderr)


class DryRunTest(unittest.TestCase):
    def dry_run(self, task_id, **env):
        r = run([SWEEP_TASK, "--dry-run", str(task_id)], **env)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r.stdout.strip()

    def test_the_setting_factor_wins_over_STRIDER_SETS_and_the_seed_comes_last(self):
        command = self.dry_run(RMUT_04_RUN_2, STRIDER_SETS="evolution.mutation=0.9 run.seed=7 "
                               "termination.energy_budget=64")
        sets = command_sets(command)
        values = effective(sets)
        self.assertEqual(values["evolution.mutation"], "0.4")
        self.assertEqual(values["run.seed"], str(1 + RMUT_04_RUN_2))
        # A factor the setting holds fixed can be changed by STRIDER_SETS.
        self.assertEqual(values["termination.energy_budget"], "64")
        self.assertEqual(sets[-1], f"run.seed={1 + RMUT_04_RUN_2}")
        self.assertIn(f"--config {ROOT}/configs/paper-ode.toml", command)

    def test_launchers(self):
        words = shlex.split(self.dry_run(0))
        self.assertEqual(words[:3], ["srun", "--kill-on-bad-exit=1", STRIDER])
        words = shlex.split(self.dry_run(0, STRIDER_LAUNCHER="mpirun", SLURM_NTASKS="4"))
        self.assertEqual(words[:6], ["mpirun", "-np", "4", "-x", "HDF5_USE_FILE_LOCKING", STRIDER])
        words = shlex.split(self.dry_run(0, STRIDER_LAUNCHER="srun",
                                         STRIDER_LAUNCHER_ARGS="--mpi=pmix"))
        self.assertEqual(words[:4], ["srun", "--kill-on-bad-exit=1", "--mpi=pmix", STRIDER])
        words = shlex.split(self.dry_run(0, STRIDER_LAUNCHER="none"))
        self.assertEqual(words[:2], [STRIDER, "evolve"])
        for env in ({"STRIDER_LAUNCHER": "pbsdsh"}, {"STRIDER_LAUNCHER": "mpirun"}):
            with self.subTest(env=env):
                self.assertEqual(run([SWEEP_TASK, "--dry-run", "0"], **env).returncode, 2)

    def test_the_array_script_runs_its_task_through_sweep_task(self):
        r = run(["bash", os.path.join(CLUSTER, "table4-sweep.sbatch"), "--dry-run"],
                SLURM_ARRAY_TASK_ID="5", SLURM_SUBMIT_DIR=ROOT)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout.strip(), self.dry_run(5))
        r = run(["bash", os.path.join(CLUSTER, "table4-sweep.sbatch"), "--dry-run"])
        self.assertEqual(r.returncode, 2)

    def test_the_run_script_and_the_hostfile_script_resume_an_existing_run_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "r.h5")
            hostfile = os.path.join(tmp, "hosts")
            shutil.copy(os.path.join(CLUSTER, "hostfile.example"), hostfile)
            env = dict(STRIDER_OUT=out, STRIDER_SETS="run.seed=3  population.size=64",
                       STRIDER_LAUNCHER_ARGS="--verbose", STRIDER_HOSTFILE=hostfile,
                       STRIDER_NP="16", SLURM_SUBMIT_DIR=ROOT)
            batch = ["bash", os.path.join(CLUSTER, "strider-run.sbatch"), "--dry-run"]
            hosts = [os.path.join(CLUSTER, "mpirun-hostfile.sh"), "--dry-run"]
            fresh = [shlex.split(run(c, **env).stdout) for c in (batch, hosts)]
            self.assertEqual(fresh[0][:4], ["srun", "--kill-on-bad-exit=1", "--verbose", STRIDER])
            self.assertEqual(fresh[1][:9], ["mpirun", "--hostfile", hostfile, "-x",
                                            "HDF5_USE_FILE_LOCKING", "-np", "16", "--verbose",
                                            STRIDER])
            for words in fresh:
                self.assertEqual(command_sets(" ".join(words)), ["run.seed=3", "population.size=64"])
                self.assertEqual(words[-2:], ["--out", out])
                self.assertNotIn("--overwrite", words)
            open(out, "w").close()
            for c in (batch, hosts):
                self.assertEqual(shlex.split(run(c, **env).stdout)[-3:], ["--out", out, "--resume"])
            default = shlex.split(run(batch, SLURM_SUBMIT_DIR=ROOT).stdout)
            self.assertEqual(default[-2:], ["--out", "runs/paper-ode.h5"])


class RealRunTest(unittest.TestCase):
    """One sweep task run for real, as one rank without a launcher."""

    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)
        self.sweep = os.path.join(self.dir.name, "sweep")
        # A stand-in scontrol that writes down how it was called.
        self.bin = os.path.join(self.dir.name, "bin")
        os.mkdir(self.bin)
        self.scontrol_log = os.path.join(self.dir.name, "scontrol.log")
        with open(os.path.join(self.bin, "scontrol"), "w") as f:
            f.write(f'#!/bin/sh\necho "$@" >> {shlex.quote(self.scontrol_log)}\n')
        os.chmod(os.path.join(self.bin, "scontrol"), 0o755)

    def env(self, sets=SHRINK, **extra):
        return dict(STRIDER_LAUNCHER="none", STRIDER_SWEEP_DIR=self.sweep, STRIDER_SETS=sets,
                    STRIDER_SEED_BASE="100", **extra)

    def task(self, task_id, sets=SHRINK, **extra):
        return run([SWEEP_TASK, str(task_id)], cwd=self.dir.name, **self.env(sets, **extra))

    def test_a_task_runs_to_a_complete_run_file_with_its_setting_and_resumes_when_run_again(self):
        r = self.task(RMUT_04_RUN_2)
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(self.sweep, "rmut-0.4", "run-2.h5")
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "complete")
            self.assertEqual(int(f.attrs["seed"]), 100 + RMUT_04_RUN_2)
            config = tomllib.loads(f.attrs["config"])
            stats = f["demes/0/stats"][()]
        self.assertEqual(config["evolution"]["mutation"], 0.4)       # r_mut: the task's own
        self.assertEqual(config["evolution"]["crossover"], 0.8)      # p_c: Table 4's default
        self.assertEqual(config["termination"]["energy_budget"], 128.0)  # E_i: not the base's 256
        self.assertEqual(config["run"]["seed"], 100 + RMUT_04_RUN_2)
        self.assertEqual(config["population"]["size"], 8)           # shrunk by STRIDER_SETS
        self.assertEqual(config["run"]["tournaments"], 6)

        # Its file exists now: the task resumes it, and resuming a complete run ends at once.
        dry = run([SWEEP_TASK, "--dry-run", str(RMUT_04_RUN_2)], **self.env())
        self.assertEqual(shlex.split(dry.stdout)[-3:], ["--out", out, "--resume"])
        r = self.task(RMUT_04_RUN_2)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(f"resuming {out} at tournament 6 of 6", r.stderr)
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "complete")
            self.assertEqual(f["demes/0/stats"][()].tolist(), stats.tolist(), "nothing added")

    def start_long_task(self, task_id, **extra):
        p = subprocess.Popen([SWEEP_TASK, str(task_id)], cwd=self.dir.name, text=True,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             env=clean_env(**self.env(LONG, **extra)))
        self.addCleanup(lambda: p.poll() is None and p.kill())
        return p

    def wait_for(self, run_file, p, deme=0, tournament=0):
        """Until deme `deme` has a checkpoint at `tournament` or later. Older ones are
        removed once a newer one is committed, so any file that far counts."""
        pattern = re.compile(rf"deme-{deme}\.t(\d+)\.bin")
        folder = run_file + ".checkpoint"
        deadline = time.monotonic() + 60
        while True:
            names = os.listdir(folder) if os.path.isdir(folder) else []
            if any(m and int(m.group(1)) >= tournament for m in map(pattern.fullmatch, names)):
                return
            self.assertIsNone(p.poll(), "the task ended before its first checkpoint")
            self.assertLess(time.monotonic(), deadline, f"no checkpoint {tournament} in {folder}")
            time.sleep(0.02)

    def test_sigusr1_to_the_task_checkpoints_every_rank_and_requeues_the_job(self):
        out = os.path.join(self.sweep, "pc-0.0", "run-1.h5")
        p = self.start_long_task(PC_00_RUN_1, SLURM_JOB_ID="4242",
                                 PATH=self.bin + os.pathsep + os.environ["PATH"])
        self.wait_for(out, p)
        p.send_signal(signal.SIGUSR1)  # what --signal=B:USR1@300 does
        stdout, stderr = p.communicate(timeout=60)
        self.assertEqual(p.returncode, 0, stderr)
        self.assertIn("stopped by signal", stdout)
        with open(self.scontrol_log) as f:
            self.assertEqual(f.read().split(), ["requeue", "4242"])
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "interrupted")
        dry = run([SWEEP_TASK, "--dry-run", str(PC_00_RUN_1)], **self.env(LONG))
        self.assertEqual(shlex.split(dry.stdout)[-1], "--resume", "the requeued task resumes")

    def test_sigterm_to_the_task_checkpoints_and_does_not_requeue(self):
        out = os.path.join(self.sweep, "pc-0.0", "run-1.h5")
        p = self.start_long_task(PC_00_RUN_1, SLURM_JOB_ID="4242",
                                 PATH=self.bin + os.pathsep + os.environ["PATH"])
        self.wait_for(out, p)
        p.send_signal(signal.SIGTERM)  # what scancel does
        stdout, stderr = p.communicate(timeout=60)
        self.assertEqual(p.returncode, 0, stderr)
        self.assertIn("stopped by signal", stdout)
        self.assertFalse(os.path.exists(self.scontrol_log), "a cancelled job is not requeued")
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "interrupted")

    def test_a_failing_run_passes_its_exit_status_on(self):
        r = self.task(RMUT_04_RUN_2, sets="population.size=2")  # below the allowed range
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.sweep, "rmut-0.4", "run-2.h5")))

    def test_the_run_script_runs_locally_and_resumes(self):
        out = os.path.join(self.dir.name, "runs", "one.h5")
        batch = ["bash", os.path.join(CLUSTER, "strider-run.sbatch")]
        env = dict(STRIDER_LAUNCHER="none", STRIDER_OUT=out, STRIDER_SETS=SHRINK,
                   STRIDER_CONFIG=os.path.join(ROOT, "configs", "quick.toml"))
        for attempt in ("fresh", "resume"):
            with self.subTest(attempt=attempt):
                r = run(batch, cwd=self.dir.name, **env)
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertEqual("resuming" in r.stderr, attempt == "resume", r.stderr)
                with h5py.File(out, "r") as f:
                    self.assertEqual(f.attrs["status"], "complete")
                    self.assertEqual(int(f.attrs["seed"]), 7)  # quick.toml's

    @unittest.skipUnless(shutil.which("mpirun"), "Open MPI's mpirun is not installed")
    def test_the_run_script_on_two_ranks_through_mpirun_stops_on_sigusr1_and_requeues(self):
        out = os.path.join(self.dir.name, "runs", "two.h5")
        env = clean_env(STRIDER_LAUNCHER="mpirun", STRIDER_LAUNCHER_ARGS="--oversubscribe",
                        SLURM_NTASKS="2", SLURM_JOB_ID="4242", STRIDER_OUT=out,
                        STRIDER_SETS=LONG, OMPI_ALLOW_RUN_AS_ROOT="1",
                        OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                        PATH=self.bin + os.pathsep + os.environ["PATH"],
                        STRIDER_CONFIG=os.path.join(ROOT, "configs", "quick.toml"))
        p = subprocess.Popen(["bash", os.path.join(CLUSTER, "strider-run.sbatch")],
                             cwd=self.dir.name, text=True, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, env=env)
        self.addCleanup(lambda: p.poll() is None and p.kill())
        for k in (0, 1):
            self.wait_for(out, p, deme=k, tournament=2)
        p.send_signal(signal.SIGUSR1)  # what --signal=B:USR1@300 does
        stdout, stderr = p.communicate(timeout=120)
        self.assertEqual(p.returncode, 0, stderr)
        self.assertIn("stopped by signal", stdout)
        self.assertIn("mpirun -np 2 strider evolve --resume", stdout)
        with open(self.scontrol_log) as f:
            self.assertEqual(f.read().split(), ["requeue", "4242"])
        with h5py.File(out, "r") as f:
            self.assertEqual(f.attrs["status"], "interrupted")
            self.assertEqual(int(f.attrs["ranks"]), 2)
            for k in (0, 1):
                self.assertGreaterEqual(int(f[f"demes/{k}"].attrs["checkpoint_tournament"]), 2)


if __name__ == "__main__":
    unittest.main()
