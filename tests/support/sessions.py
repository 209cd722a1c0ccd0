"""Processes of a session, for tests that kill a whole mpirun job: Open MPI puts each
rank in a process group of its own, so killing mpirun's group leaves the ranks."""

import os
import signal
import time


def session_members(sid):
    """Pids of the live processes of session `sid` (zombies are dead)."""
    pids = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[3]) == sid and fields[0] != "Z":
            pids.append(int(pid))
    return pids


def command_line(pid):
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            return f.read().split(b"\0")
    except OSError:
        return []


def ranks_of(sid):
    """The strider processes (the ranks) of session `sid`, without mpirun."""
    return [pid for pid in session_members(sid)
            if any(part.endswith(b"strider") for part in command_line(pid)[:1])]


def kill_session(sid, deadline_s=30):
    """SIGKILL to every process of session `sid`, until none is left."""
    deadline = time.monotonic() + deadline_s
    while (members := session_members(sid)) and time.monotonic() < deadline:
        for pid in members:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        time.sleep(0.05)
