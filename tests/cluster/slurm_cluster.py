"""A one-node Slurm cluster on this machine, for the tests: Debian's Slurm 22.05 daemons
(slurmctld, slurmd) and a munged of its own, all configured in one temporary folder
(private munge socket and key, free ports, state, spool, logs), started by start() and
stopped by stop(). Nothing of the machine's own Slurm or munge set-up is used or
touched. Needs root (slurmd runs jobs as their user) and the packages slurm-wlm and
munge (scripts/setup.sh installs them)."""

import os
import re
import secrets
import shutil
import socket
import subprocess
import time

DAEMONS = ("munged", "slurmctld", "slurmd", "sbatch", "scontrol", "scancel", "sinfo")


def missing_programs():
    """The programs a cluster needs that are not installed."""
    return [p for p in DAEMONS if shutil.which(p) is None]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class SlurmCluster:
    def __init__(self, folder):
        self.folder = folder
        self.node = socket.gethostname().split(".")[0]
        self.conf = os.path.join(folder, "slurm.conf")
        self.munge_socket = os.path.join(folder, "munge.socket")
        self.pids = []

    def path(self, name):
        return os.path.join(self.folder, name)

    def env(self, **extra):
        """The environment for Slurm's commands, and for the jobs they start."""
        env = {k: v for k, v in os.environ.items()
               if not k.startswith("SLURM_") and not k.startswith("STRIDER_")}
        env["SLURM_CONF"] = self.conf
        env.update(extra)
        return env

    def start(self, cpus=2):
        for name in ("state", "spool", "log"):
            os.makedirs(self.path(name), exist_ok=True)
        key = self.path("munge.key")
        with open(key, "wb") as f:
            f.write(secrets.token_bytes(1024))
        os.chmod(key, 0o600)
        self.check(["munged", "--force", f"--socket={self.munge_socket}", f"--key-file={key}",
                    f"--pid-file={self.path('munged.pid')}",
                    f"--log-file={self.path('log/munged.log')}",
                    f"--seed-file={self.path('munged.seed')}"])
        with open(self.conf, "w") as f:
            f.write(f"""ClusterName=strider-test
SlurmctldHost={self.node}(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={self.munge_socket}
CredType=cred/munge
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
StateSaveLocation={self.path('state')}
SlurmdSpoolDir={self.path('spool')}
SlurmctldPidFile={self.path('slurmctld.pid')}
SlurmdPidFile={self.path('slurmd.pid')}
SlurmctldLogFile={self.path('log/slurmctld.log')}
SlurmdLogFile={self.path('log/slurmd.log')}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
MpiDefault=pmix
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
KillWait=10
MinJobAge=600
NodeName={self.node} NodeAddr=127.0.0.1 CPUs={cpus} State=UNKNOWN
PartitionName=test Nodes={self.node} Default=YES MaxTime=INFINITE State=UP OverSubscribe=FORCE:4
""")
        self.check(["slurmctld", "-c"])  # -c: a clean state, no jobs from an earlier cluster
        self.check(["slurmd"])
        deadline = time.monotonic() + 60
        while "idle" not in self.run(["sinfo", "-h", "-o", "%T"]).stdout:
            if time.monotonic() > deadline:
                raise RuntimeError("the test cluster's node did not come up:\n" + self.logs())
            time.sleep(0.3)

    def stop(self):
        for name in ("slurmd.pid", "slurmctld.pid", "munged.pid"):
            try:
                with open(self.path(name)) as f:
                    pid = int(f.read().split()[0])
                os.kill(pid, 15)
                for _ in range(100):  # up to 10 s for it to go
                    os.kill(pid, 0)
                    time.sleep(0.1)
            except (OSError, ValueError, IndexError):
                pass

    def logs(self):
        text = []
        for name in ("slurmctld.log", "slurmd.log", "munged.log"):
            try:
                with open(self.path(os.path.join("log", name))) as f:
                    text.append(f"== {name}\n" + f.read()[-3000:])
            except OSError:
                pass
        return "\n".join(text)

    def run(self, args, **extra):
        return subprocess.run(args, capture_output=True, text=True, timeout=60,
                              env=self.env(**extra))

    def check(self, args, **extra):
        r = self.run(args, **extra)
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(args)} failed ({r.returncode}): {r.stderr}\n"
                               + self.logs())
        return r.stdout

    def sbatch(self, args, cwd, env):
        """Submits a job; returns its id."""
        r = subprocess.run(["sbatch", "--parsable", *args], capture_output=True, text=True,
                           timeout=60, cwd=cwd, env=self.env(**env))
        if r.returncode != 0:
            raise RuntimeError(f"sbatch {args} failed: {r.stderr}")
        return r.stdout.strip().split(";")[0]

    def job(self, job_id):
        """scontrol's fields of a job (array tasks: of the first one), e.g. JobState,
        ExitCode, Restarts."""
        out = self.check(["scontrol", "-o", "show", "job", job_id])
        return dict(re.findall(r"(\w+)=(\S*)", out.splitlines()[0]))

    def wait_for(self, job_id, states, timeout=300):
        """Waits until the job is in one of `states`; returns its fields."""
        deadline = time.monotonic() + timeout
        while True:
            fields = self.job(job_id)
            if fields.get("JobState") in states:
                return fields
            if time.monotonic() > deadline:
                raise AssertionError(f"job {job_id} still {fields.get('JobState')} after "
                                     f"{timeout} s, not {states}:\n{self.logs()}")
            time.sleep(0.3)
