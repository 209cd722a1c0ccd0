"""Reading Strider's run files and trajectories for the notebooks.

The notebooks in this folder import this module so that each of them reads a run
file the same way, and so that the reading is tested once (tests/notebooks). It
only reads what `strider evolve` and `strider replay --record` wrote
(docs/hdf5-layout.md, docs/trajectory-format.md) and reshapes it for pandas and
matplotlib; everything Strider computes (episodes, Table 5's statistics) comes from
the `strider` command itself, through run_strider().
"""

import json
import os
import shutil
import subprocess
import types

import h5py
import numpy as np
import pandas as pd

FORMAT = "strider-run"
SCHEMA_VERSION = 5  # the newest schema this module reads (docs/hdf5-layout.md)

# Stats columns that older run files lack, and the value the layout says they read as:
# `generation` came with schema 2, the EvoDyn termination counters with codes 5-7, the
# prefix-reuse counts with schema 3.
_STATS_ADDED_LATER = ("generation", "terminations_upper_body_below_waist",
                      "terminations_lateral_deviation", "terminations_long_first_step",
                      "reused_episodes", "reused_steps")

# The file's first_step_ahead_s for an episode without a step forward (finite numbers
# only); this module gives NaN (champions) or None (champion) instead, as for files of
# schema 1-3, which did not measure it.
_NO_STEP_AHEAD = -1.0
# weight_over_foot_s came with schema 5: older files read as NaN (champions) or None
# (champion), not measured.

MIGRATION_COLUMNS = ["tournament", "source", "destination", "id", "fitness",
                     "arrival_tournament", "produced_best"]


# ---------------------------------------------------------------------------- run files

def open_run(path):
    """Open a run file read-only after checking that it is one a reader may trust.

    h5py would open any HDF5 file; a notebook pointed at the wrong file should say so
    in one line instead of failing later on a missing group. Use it as a context
    manager: `with open_run(path) as f: ...`.
    """
    try:
        f = h5py.File(path, "r")
    except FileNotFoundError:
        raise
    except OSError as e:
        raise ValueError(f"{path}: not an HDF5 file ({e})") from None
    try:
        fmt = f.attrs.get("format")
        if fmt != FORMAT:
            raise ValueError(f"{path}: not a Strider run file (root attribute format is "
                             f"{fmt!r}, expected {FORMAT!r})")
        version = f.attrs.get("schema_version")
        if version is None:
            raise ValueError(f"{path}: run file without a schema_version attribute")
        if int(version) > SCHEMA_VERSION:
            raise ValueError(f"{path}: schema_version {int(version)} is newer than this "
                             f"reader's {SCHEMA_VERSION}; update notebooks/strider_runs.py")
    except Exception:
        f.close()
        raise
    return f


def _plain(value):
    """An HDF5 attribute as a plain Python value (str, int, float, list)."""
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray):
        return [_plain(v) for v in value.tolist()]
    if isinstance(value, np.generic):
        return value.item()
    return value


def metadata(path):
    """Every root attribute: config (TOML text), hosts, versions, mode, seed, ranks, ..."""
    with open_run(path) as f:
        return {name: _plain(value) for name, value in f.attrs.items()}


def _table(dataset):
    """A compound dataset as a DataFrame, its vlen strings as str (h5py gives bytes)."""
    frame = pd.DataFrame(dataset[()])
    for column in frame.columns:
        if frame[column].dtype == object:
            frame[column] = [v.decode() if isinstance(v, bytes) else v for v in frame[column]]
    return frame


def _demes(f):
    return range(int(f.attrs["demes"]))


def stats(path):
    """Every deme's statistics rows, one DataFrame with a `deme` column first."""
    with open_run(path) as f:
        frames = []
        for k in _demes(f):
            frame = _table(f[f"demes/{k}/stats"])
            for column in _STATS_ADDED_LATER:
                if column not in frame.columns:
                    frame[column] = 0
            frame.insert(0, "deme", k)
            frames.append(frame)
    return pd.concat(frames, ignore_index=True)


def champions(path):
    """Every deme's champions (each new best), with `deme`, `termination` as its name
    (the integer code stays in `termination_code`), `reals`, the EvoDyn real genes
    of each row as a numpy array (empty in ODE mode), needed to replay it,
    `first_step_ahead_s`, when its first step forward touched down (NaN without one),
    and `weight_over_foot_s`, the seconds with its weight over a foot (NaN before
    schema 5)."""
    with open_run(path) as f:
        frames = []
        for k in _demes(f):
            group = f[f"demes/{k}"]
            frame = _table(group["champions"])
            names = [_plain(n) for n in group["champions"].attrs["termination_names"]]
            frame.insert(0, "deme", k)
            frame["termination_code"] = frame["termination"].astype(int)
            frame["termination"] = [names[c] for c in frame["termination_code"]]
            reals = group["champion_reals"][()]
            offsets = group["champion_real_offsets"][()]
            frame["reals"] = [reals[offsets[i]:offsets[i + 1]] for i in range(len(frame))]
            if "first_step_ahead_s" in frame.columns:
                at = frame["first_step_ahead_s"].astype("float64")
                frame["first_step_ahead_s"] = at.where(at != _NO_STEP_AHEAD, np.nan)
            else:
                frame["first_step_ahead_s"] = np.nan
            if "weight_over_foot_s" not in frame.columns:
                frame["weight_over_foot_s"] = np.nan
            frames.append(frame)
    return pd.concat(frames, ignore_index=True)


def champion(path):
    """The run's overall champion: the attributes of /champion (deme, id, fitness,
    program, ..., first_step_ahead_s None without a step forward, weight_over_foot_s
    None before schema 5), or None while the run has none."""
    with open_run(path) as f:
        if "champion" not in f:
            return None
        best = {name: _plain(value) for name, value in f["champion"].attrs.items()}
    if best.get("first_step_ahead_s", _NO_STEP_AHEAD) == _NO_STEP_AHEAD:
        best["first_step_ahead_s"] = None
    best.setdefault("weight_over_foot_s", None)
    return best


def migrations(path):
    """One row per migrant arrival; an empty DataFrame with the same columns when the
    run had none, so that code grouping by source or destination still works."""
    with open_run(path) as f:
        frame = _table(f["migrations"])
    if frame.empty:
        frame = pd.DataFrame({c: pd.Series(dtype="int64") for c in MIGRATION_COLUMNS})
        frame["fitness"] = frame["fitness"].astype("float64")
    return frame


def migration_matrix(migrations_df, demes):
    """Arrivals counted by source (rows) and destination (columns), demes × demes,
    zeros included, so that every deme appears even if it sent or received nothing."""
    index = pd.Index(range(demes), name="source")
    columns = pd.Index(range(demes), name="destination")
    counts = (migrations_df.groupby(["source", "destination"]).size()
              .unstack(fill_value=0) if len(migrations_df) else pd.DataFrame())
    return counts.reindex(index=index, columns=columns, fill_value=0).astype(int)


def migrant_arrivals(migrations_df, stats_df):
    """Each arrival with `destination_best`: the destination's best fitness at its last
    statistics row at or before the arrival (stats rows come every S tournaments, so
    this is the best the migrant had to beat, as recorded), and `beat_best`."""
    columns = list(migrations_df.columns) + ["destination_best", "beat_best"]
    if migrations_df.empty:
        return pd.DataFrame({c: pd.Series(dtype="float64") for c in columns})
    left = migrations_df.reset_index().sort_values("arrival_tournament")
    right = (stats_df[["deme", "tournament", "best"]]
             .rename(columns={"deme": "destination", "tournament": "arrival_tournament",
                              "best": "destination_best"})
             .sort_values("arrival_tournament"))
    merged = pd.merge_asof(left, right, on="arrival_tournament", by="destination",
                           direction="backward")
    merged = merged.sort_values("index").set_index("index").rename_axis(None)
    merged["beat_best"] = merged["fitness"] > merged["destination_best"]
    return merged[columns]


def migrant_outcomes(migrations_df, stats_df, demes):
    """Per destination deme: arrivals, how many produced its present best
    (`produced_best`), how many arrived fitter than its best, and the migrants' mean
    fitness against the destination's mean best at their arrivals."""
    arrivals = migrant_arrivals(migrations_df, stats_df)
    grouped = arrivals.groupby("destination")
    out = pd.DataFrame({
        "arrivals": grouped.size(),
        "produced_best": grouped["produced_best"].sum(),
        "beat_best": grouped["beat_best"].sum(),
        "mean_migrant_fitness": grouped["fitness"].mean(),
        "mean_destination_best": grouped["destination_best"].mean(),
    })
    out = out.reindex(pd.Index(range(demes), name="destination"))
    counts = ["arrivals", "produced_best", "beat_best"]
    out[counts] = out[counts].fillna(0).astype(int)
    return out


# ---------------------------------------------------------------------------- trajectories

def read_trajectory(path):
    """A recorded episode (strider replay --record) as numpy arrays.

    Positions are (N, 3) in m with z up; foot_contact is (N, 2) bool (left, right).
    The skeleton (body_names, joint_names, joint_bodies, body_positions (N, B, 3),
    joint_anchors (N, J, 3)) is None in files that do not have it; has_skeleton says
    which, and stick_figure() draws whichever is there.
    """
    with h5py.File(path, "r") as f:
        obs = f["observables"]

        def value(name):
            return obs[name]["value"][()] if name in obs else None

        def names(name):
            return [str(s) for s in f[name].asstr()[()]] if name in f else None

        t = types.SimpleNamespace(
            attrs={name: _plain(v) for name, v in f.attrs.items()},
            time=obs["pelvis/time"][()],
            left_foot=value("left_foot"),
            right_foot=value("right_foot"),
            pelvis=value("pelvis"),
            centre_of_mass=value("centre_of_mass"),
            foot_contact=value("foot_contact").astype(bool),
            joint_angles=value("joint_angles"),
            dof_names=names("dof_names"),
            body_names=names("body_names"),
            joint_names=names("joint_names"),
            joint_bodies=f["joint_bodies"][()] if "joint_bodies" in f else None,
            body_positions=value("body_positions"),
            joint_anchors=value("joint_anchors"),
        )
    t.has_skeleton = all(x is not None for x in (t.joint_bodies, t.body_positions,
                                                 t.joint_anchors))
    return t


def stick_figure(traj, i):
    """Polylines ((k, 3) arrays, world frame) that draw the robot at sample i.

    With the skeleton: for each joint, parent body centre -> joint anchor -> child body
    centre. Without it (older trajectory files): each leg as pelvis -> foot and the
    centre of mass as a one-point line, which is all such a file knows.
    """
    if traj.has_skeleton:
        bodies, anchors = traj.body_positions[i], traj.joint_anchors[i]
        lines = []
        for j, (parent, child) in enumerate(traj.joint_bodies):
            points = [bodies[p] for p in (parent,) if p >= 0] + [anchors[j]]
            points += [bodies[c] for c in (child,) if c >= 0]
            lines.append(np.array(points))
        return lines
    pelvis = traj.pelvis[i]
    return [np.array([pelvis, traj.left_foot[i]]), np.array([pelvis, traj.right_foot[i]]),
            np.array([traj.centre_of_mass[i]])]


def stick_figure_names(traj):
    """What each polyline of stick_figure() is (the joint's name, or "left leg", ...),
    so that a plot can tell left from right."""
    if traj.has_skeleton:
        return list(traj.joint_names) if traj.joint_names else [
            f"joint {j}" for j in range(len(traj.joint_bodies))]
    return ["left leg", "right leg", "centre of mass"]


SUPPORT_KINDS = {(True, True): "double", (True, False): "left",
                 (False, True): "right", (False, False): "flight"}


def support_phases(time, foot_contact):
    """The episode cut into support phases: a list of (start, end, kind).

    kind is "double" (both feet on the ground), "left" (only the left foot: the right
    one swings), "right" or "flight". A phase starts at the first sample with its
    contact state and ends where the next phase starts (the last one at the last
    sample), so the phases tile [time[0], time[-1]] without gaps.
    """
    time = np.asarray(time)
    contact = np.asarray(foot_contact).astype(bool)
    if len(time) == 0:
        return []
    state = contact[:, 0].astype(int) * 2 + contact[:, 1]
    starts = np.concatenate([[0], np.flatnonzero(np.diff(state)) + 1])
    ends = np.concatenate([starts[1:], [len(time) - 1]])
    return [(float(time[s]), float(time[e]),
             SUPPORT_KINDS[(bool(contact[s, 0]), bool(contact[s, 1]))])
            for s, e in zip(starts, ends)]


# ---------------------------------------------------------------------------- the command

class StriderError(RuntimeError):
    """A strider command that failed; the message carries the command and its stderr."""


def strider_bin(candidate=None):
    """The strider executable: candidate, else $STRIDER_BIN, else `strider` on PATH."""
    name = candidate or os.environ.get("STRIDER_BIN") or "strider"
    found = shutil.which(name)
    if found is None:
        raise FileNotFoundError(
            f"strider executable {name!r} not found: build it (cmake --build build) and set "
            "STRIDER_BIN=build/src/app/strider, or put strider on PATH")
    return found


def run_strider(*args, binary=None, timeout=None):
    """Run `strider ARGS...` and return its CompletedProcess (text stdout and stderr);
    a non-zero exit raises StriderError with the command and what strider printed."""
    command = [strider_bin(binary), *map(str, args)]
    r = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        raise StriderError(f"{' '.join(command)} exited with {r.returncode}:\n{r.stderr}")
    return r


def replay_champion(run_path, record, binary=None):
    """Replay a run's overall champion into the trajectory file `record`; the JSON
    result (fitness, distance_m, ..., recorded_fitness, reproduced)."""
    r = run_strider("replay", "--from", run_path, "--record", record, "--json", binary=binary)
    return json.loads(r.stdout)


def replay_program(program, config_toml, record, workdir, reals=None, binary=None):
    """Replay one program (its text) with a configuration (TOML text) into `record`.

    The run file stores every champion's program and the run's configuration, so any
    earlier champion can be replayed; EvoDyn-mode champions also need their 84 reals,
    written one per line at full precision. Returns the JSON result.
    """
    stem = os.path.join(workdir, os.path.splitext(os.path.basename(record))[0])
    with open(stem + ".program.txt", "w") as f:
        f.write(program)
    with open(stem + ".config.toml", "w") as f:
        f.write(config_toml)
    args = ["replay", "--program", stem + ".program.txt", "--config", stem + ".config.toml",
            "--record", record, "--json"]
    if reals is not None and len(reals):
        with open(stem + ".reals.txt", "w") as f:
            f.write("".join(f"{float(x)!r}\n" for x in reals))
        args += ["--reals", stem + ".reals.txt"]
    return json.loads(run_strider(*args, binary=binary).stdout)


# ---------------------------------------------------------------------------- sweeps

TABLE5_COLUMNS = ["max_f_max", "mean_f_max", "s_f_max", "mean_f_avg"]


def report(paths, binary=None):
    """`strider report --json RUN.h5 ...`: Table 5's statistics, computed by Strider."""
    return json.loads(run_strider("report", "--json", *paths, binary=binary).stdout)


def table5(report_json):
    """The report's settings laid out as Table 5: one block of rows per partition (the
    settings that differ from the default in at most that parameter, so the default
    setting appears in every block, as in the paper), the varied parameters, the four
    columns, and `best`: the columns in which the row is best of its partition.
    Settings in no partition come last, with partition "" and no marks."""
    varied = list(report_json["varied"])
    rows = []
    for p in varied + [""]:
        for s in report_json["settings"]:
            if (p and p in s["partitions"]) or (not p and not s["partitions"]):
                best = s.get("best_in", {}).get(p, []) if p else []
                rows.append({"partition": p,
                             **{k: s["parameters"].get(k) for k in varied},
                             "n": s["n"], **{c: s[c] for c in TABLE5_COLUMNS},
                             "best": " ".join(c for c in TABLE5_COLUMNS if c in best)})
    frame = pd.DataFrame(rows, columns=["partition", *varied, "n", *TABLE5_COLUMNS, "best"])
    frame["s_f_max"] = frame["s_f_max"].astype(float)  # null (n = 1) becomes NaN
    return frame
