#!/usr/bin/python3
"""Writes the notebooks of this folder (run_overview, gait, sweep_table5) from the cell
sources below, with no outputs, so that the committed .ipynb files are reviewable as
Python and a change to a notebook is a change here.

    notebooks/make_notebooks.py          rewrite the .ipynb files
    notebooks/make_notebooks.py --check  exit 1 if a committed .ipynb differs from here
"""

import os
import sys

import nbformat

HERE = os.path.dirname(os.path.abspath(__file__))

SETUP = '''\
import os

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import Image, Markdown, display

import strider_runs as sr

os.makedirs(STRIDER_FIGURES, exist_ok=True)


def save(fig, name):
    """Save a figure under its fixed name in STRIDER_FIGURES."""
    path = os.path.join(STRIDER_FIGURES, name)
    fig.savefig(path, dpi=100, bbox_inches="tight")
    print("saved", path)'''

# ------------------------------------------------------------------------- run_overview

OVERVIEW = [
    ("markdown", '''\
# Run overview

What one `strider evolve` run did, read from its run file (`docs/hdf5-layout.md`):
fitness and program length of every deme over the tournaments, why the episodes
ended, what migration did between the demes, and what the run was (configuration,
hosts, versions). Figures are saved in `STRIDER_FIGURES` under fixed names.'''),
    ("parameters", '''\
# Parameters: each can be overridden by the environment variable of the same name.
import os

STRIDER_RUN = os.environ.get("STRIDER_RUN", "../runs/quick.h5")  # the run file
STRIDER_FIGURES = os.environ.get("STRIDER_FIGURES", "figures")  # where figures are saved'''),
    ("code", SETUP + '''


md = sr.metadata(STRIDER_RUN)
stats = sr.stats(STRIDER_RUN)
champions = sr.champions(STRIDER_RUN)
demes = md["demes"]
fitness_label = "fitness (Eq. 5)" if md["mode"] == "ode" else "fitness (Eq. 8)"
colours = plt.cm.tab10.colors
name = os.path.basename(STRIDER_RUN)'''),
    ("markdown", "## The run"),
    ("code", '''\
keys = ["status", "mode", "seed", "ranks", "demes", "created", "command_line",
        "strider_version", "git_hash", "ode_version", "hdf5_version", "mpi_version",
        "schema_version"]
with pd.option_context("display.max_colwidth", None):
    display(pd.Series({k: md.get(k) for k in keys}, name="value").to_frame())
display(pd.DataFrame({"host": md["hosts"]}).rename_axis("rank"))
last = champions.groupby("deme").tail(1).set_index("deme")
display(last[["tournament", "fitness", "distance_m", "mean_speed_mps", "duration_s",
              "termination"]].rename_axis("deme's last champion"))'''),
    ("code", '''\
print(md["config"])  # the resolved configuration (strider config show)'''),
    ("markdown", "## Fitness"),
    ("code", '''\
# One blown-up episode (worst fitness, docs/episode.md) drags a population's mean far
# below every other value, so the axis follows the best and median and says what it cut.
fig, ax = plt.subplots(figsize=(8, 4.5))
for k, s in stats.groupby("deme"):
    ax.plot(s["tournament"], s["best"], color=colours[k % 10], label=f"deme {k} best")
    ax.plot(s["tournament"], s["median"], color=colours[k % 10], ls=":",
            label=f"deme {k} median")
    ax.plot(s["tournament"], s["mean"], color=colours[k % 10], ls="--", alpha=0.7,
            label=f"deme {k} mean")
shown = pd.concat([stats["best"], stats["median"]])
low, high = shown.min(), shown.max()
margin = 0.05 * (high - low) if high > low else 1.0
ax.set_ylim(low - margin, high + margin)
cut = int((stats["mean"] < low - margin).sum())
ax.set(xlabel="tournaments", ylabel=fitness_label,
       title=f"{name}: best, median and mean fitness of each deme")
if cut:
    ax.text(0.01, 0.97, f"{cut} mean values below the axis (blown-up episodes pull the mean down)",
            transform=ax.transAxes, fontsize="small", color="0.3", va="top")
ax.grid(alpha=0.3)
ax.legend(ncol=3 if demes > 1 else 1, fontsize="small")
save(fig, "overview_fitness.png")'''),
    ("markdown", "## Program length"),
    ("code", '''\
fig, ax = plt.subplots(figsize=(8, 4.5))
for k, s in stats.groupby("deme"):
    ax.plot(s["tournament"], s["mean_length"], color=colours[k % 10],
            label=f"deme {k} length")
    ax.plot(s["tournament"], s["mean_effective_length"], color=colours[k % 10], ls="--",
            label=f"deme {k} effective length")
ax.set(xlabel="tournaments", ylabel="mean program length (instructions)",
       title=f"{name}: program length and effective length (introns removed)")
ax.set_ylim(bottom=0)
ax.grid(alpha=0.3)
ax.legend(ncol=2 if demes > 1 else 1, fontsize="small")
save(fig, "overview_length.png")'''),
    ("markdown", '''\
## Why episodes ended

The `terminations_*` columns count episodes since the start of the run; their
differences between statistics rows are the episodes of each interval, shown here as
shares (the first row is the initial population).'''),
    ("code", '''\
reasons = [c for c in stats.columns if c.startswith("terminations_")]
used = [c for c in reasons if stats[c].max() > 0]
fig, axes = plt.subplots(demes, 1, figsize=(8, 2.8 * demes + 0.6), sharex=True,
                         squeeze=False)
for k, s in stats.groupby("deme"):
    counts = s[used].diff().fillna(s[used])
    total = counts.sum(axis=1)
    shares = counts[total > 0].div(total[total > 0], axis=0)
    ax = axes[k, 0]
    ax.stackplot(s["tournament"][total > 0], shares.T.to_numpy(),
                 labels=[c.removeprefix("terminations_") for c in used],
                 colors=[plt.cm.tab10.colors[reasons.index(c) % 10] for c in used])
    ax.set(ylabel="share of episodes", ylim=(0, 1), title=f"deme {k}")
axes[-1, 0].set_xlabel("tournaments")
axes[0, 0].legend(loc="upper left", bbox_to_anchor=(1.01, 1), title="ended by")
fig.suptitle(f"{name}: termination reasons per statistics interval")
fig.tight_layout()
save(fig, "overview_terminations.png")'''),
    ("markdown", '''\
## Migration

Which deme sent migrants to which, and how they fared at their destination: their
fitness against the destination's best at its last statistics row before the
arrival, and how many of them are ancestors of the destination's present best
(`produced_best`).'''),
    ("code", '''\
mig = sr.migrations(STRIDER_RUN)
if mig.empty:
    display(Markdown(f"**No migrations** in this run ({md['demes']} deme(s)): nothing moved "
                     "between demes."))
    fig, ax = plt.subplots(figsize=(6, 2))
    ax.axis("off")
    ax.text(0.5, 0.5, f"no migrations in {name}", ha="center", va="center", fontsize=14)
    ax.set_title("migration")
else:
    matrix = sr.migration_matrix(mig, demes)
    outcomes = sr.migrant_outcomes(mig, stats, demes)
    arrivals = sr.migrant_arrivals(mig, stats)
    display(matrix)
    display(outcomes)
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(15, 4.5))
    im = a1.imshow(matrix.to_numpy(), cmap="Blues")
    for (i, j), n in np.ndenumerate(matrix.to_numpy()):
        a1.text(j, i, str(n), ha="center", va="center",
                color="white" if n > matrix.to_numpy().max() / 2 else "black")
    a1.set(xticks=range(demes), yticks=range(demes), xlabel="destination deme",
           ylabel="source deme", title=f"migrants: {len(mig)} arrivals")
    fig.colorbar(im, ax=a1, label="migrants", shrink=0.8)
    x = np.arange(demes)
    a2.bar(x - 0.27, outcomes["arrivals"], 0.27, label="arrived")
    a2.bar(x, outcomes["beat_best"], 0.27, label="fitter than its best")
    a2.bar(x + 0.27, outcomes["produced_best"], 0.27, label="ancestor of its best")
    a2.set(xticks=x, xlabel="destination deme", ylabel="migrants",
           title="how migrants fared")
    a2.legend(fontsize="small")
    for k, a in arrivals.groupby("destination"):
        a3.scatter(a["destination_best"], a["fitness"], s=14, color=colours[k % 10],
                   label=f"into deme {k}")
    low = min(arrivals["destination_best"].min(), arrivals["fitness"].min())
    high = max(arrivals["destination_best"].max(), arrivals["fitness"].max())
    a3.plot([low, high], [low, high], "k:", lw=1, label="as fit as the best")
    a3.set(xlabel=f"destination's best at arrival, {fitness_label}",
           ylabel=f"migrant's {fitness_label}", title="migrant against the best")
    a3.legend(fontsize="small")
    fig.suptitle(f"{name}: migration")
    fig.tight_layout()
save(fig, "overview_migration.png")'''),
]

# ------------------------------------------------------------------------- gait

GAIT = [
    ("markdown", '''\
# The champion's gait

Replays the run's champion with `strider replay --from RUN --record`, then draws
as the paper's Fig. 5 (bottom) the feet's heights h(t) with the support phases, as
its Fig. 6 the distance d(t) covered by the champion and by two other champions
of the run (replayed from the program text and the configuration stored in the run
file), a strip of stick-figure snapshots, an animation and the 3-D viewer.'''),
    ("parameters", '''\
# Parameters: each can be overridden by the environment variable of the same name.
import os

STRIDER_RUN = os.environ.get("STRIDER_RUN", "../runs/quick.h5")  # the run file
STRIDER_BIN = os.environ.get("STRIDER_BIN", "strider")  # the strider executable
STRIDER_FIGURES = os.environ.get("STRIDER_FIGURES", "figures")  # where figures are saved'''),
    ("code", SETUP + '''


import tempfile

from matplotlib.animation import FuncAnimation, PillowWriter
from matplotlib.patches import Patch

binary = sr.strider_bin(STRIDER_BIN)
workdir = tempfile.mkdtemp(prefix="strider-gait-")  # trajectories and program files
md = sr.metadata(STRIDER_RUN)
name = os.path.basename(STRIDER_RUN)
print("strider:", binary, "\\nreplays in:", workdir)'''),
    ("markdown", "## Replaying the champion"),
    ("code", '''\
champion_traj = os.path.join(workdir, "champion.traj.h5")
result = sr.replay_champion(STRIDER_RUN, champion_traj, binary=binary)
display(pd.DataFrame({"champion replay": result}))
assert result["reproduced"], "the replay did not reproduce the champion's recorded fitness"
traj = sr.read_trajectory(champion_traj)
phases = pd.DataFrame(sr.support_phases(traj.time, traj.foot_contact),
                      columns=["start_s", "end_s", "kind"])
phases["duration_s"] = phases["end_s"] - phases["start_s"]
print(f"{len(traj.time)} samples; figure drawn from",
      "the skeleton" if traj.has_skeleton else "pelvis, feet and centre of mass")
display(phases.groupby("kind")["duration_s"].agg(["count", "sum"])
        .rename(columns={"count": "phases", "sum": "total time (s)"}))'''),
    ("markdown", '''\
## Feet heights and support phases (Fig. 5, bottom)

The height of each foot body's centre above the ground; the background marks the
support phases: double support, left support (the right foot swings), right support
and flight. The lower panel shows a 4 s window from the middle of the episode.'''),
    ("code", '''\
PHASE_COLOURS = {"double": "0.8", "left": "tab:blue", "right": "tab:orange",
                 "flight": "tab:red"}
PHASE_LABELS = {"double": "double support", "left": "left support (right foot swings)",
                "right": "right support (left foot swings)", "flight": "flight"}
middle = traj.time[len(traj.time) // 2]
window = (max(traj.time[0], middle - 2), min(traj.time[-1], middle + 2))
fig, axes = plt.subplots(2, 1, figsize=(10, 6.5))
for ax, (t0, t1) in zip(axes, [(traj.time[0], traj.time[-1]), window]):
    ax.plot(traj.time, traj.left_foot[:, 2], "k-", lw=1.2, label="left foot")
    ax.plot(traj.time, traj.right_foot[:, 2], "k--", lw=1.2, label="right foot")
    for start, end, kind in phases[["start_s", "end_s", "kind"]].itertuples(index=False):
        if end >= t0 and start <= t1:
            ax.axvspan(start, end, color=PHASE_COLOURS[kind], alpha=0.25, lw=0)
            if t1 - t0 <= 5:
                ax.axvline(start, color="0.4", lw=0.5)
    ax.set(xlim=(t0, t1), xlabel="t (s)", ylabel="h(t) (m)")
axes[0].set_title(f"{name}: champion's feet heights, fitness {result['fitness']:.1f}")
axes[1].set_title(f"window {window[0]:.1f}-{window[1]:.1f} s, phase boundaries as lines")
handles = axes[0].get_legend_handles_labels()[0] + [
    Patch(color=c, alpha=0.25, label=PHASE_LABELS[k]) for k, c in PHASE_COLOURS.items()]
axes[0].legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1),
               fontsize="small")
fig.tight_layout()
save(fig, "gait_feet.png")'''),
    ("markdown", '''\
## Covered distance (Fig. 6)

d(t): the centre of mass's x minus its start, for the champion and for two other
champions of the run, deme 0's first (from the initial population) and the middle
one of the other champion rows (deme 0's listed first), replayed with `strider replay --program F --config C` from the program text and the
configuration the run file stores (and the reals, in EvoDyn mode).'''),
    ("code", '''\
rows = sr.champions(STRIDER_RUN)
others = (rows[rows["id"] != sr.champion(STRIDER_RUN)["id"]]  # deme 0's rows first
          .sort_values("deme", key=lambda d: d != 0, kind="stable")
          .drop_duplicates("id"))  # a migrant can be a champion in two demes
curves = [("champion", result["fitness"], traj)]
replays = []
for i in sorted({0, len(others) // 2}) if len(others) else []:
    row = others.iloc[i]
    path = os.path.join(workdir, f"champion-row-{i}.traj.h5")
    r = sr.replay_program(row["program"], md["config"], path, workdir, reals=row["reals"],
                          binary=binary)
    replays.append({"deme": row["deme"], "tournament": row["tournament"],
                    "recorded": row["fitness"], "replayed": r["fitness"],
                    "distance_m": r["distance_m"]})
    curves.append((f"deme {row['deme']}'s champion at tournament {row['tournament']}",
                   r["fitness"], sr.read_trajectory(path)))
replays = pd.DataFrame(replays)
display(replays)
assert replays.empty or (replays["recorded"] == replays["replayed"]).all(), \
    "a replay did not reproduce its recorded fitness"

fig, ax = plt.subplots(figsize=(9, 4.5))
for (label, fitness, t), style in zip(curves, ["-", "--", ":"]):
    d = t.centre_of_mass[:, 0] - t.centre_of_mass[0, 0]
    ax.plot(t.time, d, "k" + style, label=f"{label}: fitness {fitness:.1f}")
ax.set(xlabel="t (s)", ylabel="d(t) (m)", title=f"{name}: covered distance")
ax.axhline(0, color="0.6", lw=0.5)
ax.grid(alpha=0.3)
ax.legend(fontsize="small")
save(fig, "gait_distance.png")'''),
    ("markdown", '''\
## Stick figure

Seen from the side (x forward, z up). With the skeleton datasets of newer trajectory
files, every joint is drawn as parent body → joint anchor → child body; older files
give only the legs (pelvis → feet) and the centre of mass (the dot).'''),
    ("code", '''\
def side_colour(name):
    """Left limbs blue, right limbs orange (the feet's colours above), the rest black."""
    name = name.lower()
    return "tab:blue" if "left" in name else "tab:orange" if "right" in name else "k"


def draw(ax, i, lines=None):
    """Draw (or, given the Line2D objects, update) the stick figure at sample i."""
    polylines = sr.stick_figure(traj, i)
    if lines is None:
        lines = [ax.plot([], [], "o-" if len(p) > 1 else "o", color=side_colour(n), lw=1.5,
                         ms=2.5)[0]
                 for p, n in zip(polylines, sr.stick_figure_names(traj))]
    for line, p in zip(lines, polylines):
        line.set_data(p[:, 0], p[:, 2])
    return lines


def phase_at(i):
    return PHASE_LABELS[sr.SUPPORT_KINDS[tuple(bool(c) for c in traj.foot_contact[i])]]


top = 1.15 * max(np.max(traj.pelvis[:, 2]), np.max(traj.centre_of_mass[:, 2]),
                 np.max(traj.body_positions[:, :, 2]) if traj.has_skeleton else 0)
half = 0.55 * top
snapshots = np.linspace(0, len(traj.time) - 1, 8).astype(int)
fig, axes = plt.subplots(1, len(snapshots), figsize=(16, 3.6), sharey=True)
for ax, i in zip(axes, snapshots):
    x = traj.pelvis[i, 0]
    draw(ax, i)
    ax.axhline(0, color="0.5", lw=1)
    ax.set(xlim=(x - half, x + half), ylim=(-0.05, top), aspect="equal", xlabel="x (m)")
    ax.set_title(f"t = {traj.time[i]:.2f} s\\n{phase_at(i).split(' (')[0]}", fontsize=9)
    ax.tick_params(labelsize=7)
axes[0].set_ylabel("z (m)")
fig.suptitle(f"{name}: the champion at {len(snapshots)} instants "
             "(left side blue, right side orange)")
save(fig, "gait_snapshots.png")'''),
    ("code", '''\
frames = np.linspace(0, len(traj.time) - 1, 60).astype(int)
fig, ax = plt.subplots(figsize=(4, 3.4))
lines = draw(ax, frames[0])
ax.set(ylim=(-0.05, top), aspect="equal", xlabel="x (m)", ylabel="z (m)")
ax.axhline(0, color="0.5", lw=1)
marks = np.arange(np.floor(traj.pelvis[:, 0].min()) - 1, traj.pelvis[:, 0].max() + 1, 0.25)
ax.plot(marks, np.zeros_like(marks), "|", color="0.5", ms=6)  # so that progress shows
label = ax.set_title("", fontsize=8)
ax.tick_params(labelsize=7)
fig.subplots_adjust(left=0.17, right=0.97, bottom=0.16, top=0.9)


def frame(i):
    draw(ax, i, lines)
    x = traj.pelvis[i, 0]
    ax.set_xlim(x - half, x + half)
    label.set_text(f"t = {traj.time[i]:.2f} s, {phase_at(i).split(' (')[0]}")
    return lines + [label]


animation = FuncAnimation(fig, frame, frames=frames, blit=False)
gif = os.path.join(STRIDER_FIGURES, "gait_animation.gif")
animation.save(gif, writer=PillowWriter(fps=12), dpi=60)
plt.close(fig)
print("saved", gif)
display(Image(filename=gif))'''),
    ("markdown", '''\
## In 3-D

`strider view` replays the champion once more and writes the gait viewer: one HTML file
that plays the episode with every body's shape, the feet coloured while they touch, the
centre of mass, h(t) and d(t) beside it (play/pause, speed, timeline, camera; drag to
turn the view). It is shown here inline and saved as `gait_view.html`, which opens in
any browser, offline.'''),
    ("code", '''\
import html

from IPython.display import HTML

page = os.path.join(STRIDER_FIGURES, "gait_view.html")
print(sr.run_strider("view", STRIDER_RUN, "--out", page, binary=binary).stdout.strip())
with open(page, encoding="utf-8") as f:
    srcdoc = html.escape(f.read(), quote=True)
display(HTML(f'<iframe srcdoc="{srcdoc}" style="width: 100%; height: 640px; '
             'border: 1px solid #ccc"></iframe>'))'''),
]

# ------------------------------------------------------------------------- sweep_table5

SWEEP = [
    ("markdown", '''\
# Parameter sweep: Table 5

A folder of sweep run files (e.g. `cluster/table4-sweep.sbatch`'s
`sweep/<setting>/run-<r>.h5`) summarised as the paper's Table 5: per setting the best
fitness of any of its runs max(f_max), the mean over its runs of their best fitness
mean f_max and its sample standard deviation s(f_max), and the mean over its runs of
the population's mean fitness mean f_avg. The numbers are computed by
`strider report --json`; this notebook only lays them out. As in the paper, each
partition holds the settings that differ from the default in one parameter (so the
default setting appears in every partition), and the best of each partition is
marked (bold, and in the `best` column).'''),
    ("parameters", '''\
# Parameters: each can be overridden by the environment variable of the same name.
import os

STRIDER_SWEEP = os.environ.get("STRIDER_SWEEP", "../sweep")  # folder of run files (searched recursively)
STRIDER_BIN = os.environ.get("STRIDER_BIN", "strider")  # the strider executable
STRIDER_FIGURES = os.environ.get("STRIDER_FIGURES", "figures")  # where figures are saved'''),
    ("code", SETUP + '''


import glob

binary = sr.strider_bin(STRIDER_BIN)
files = sorted(glob.glob(os.path.join(STRIDER_SWEEP, "**", "*.h5"), recursive=True))
assert files, f"no run files (*.h5) under {STRIDER_SWEEP}"
report = sr.report(files, binary=binary)
print(len(files), "run files; varied parameters:", ", ".join(report["varied"]) or "none")
if report.get("defaults"):
    print("default setting:", ", ".join(f"{k} = {v}" for k, v in report["defaults"].items()))'''),
    ("markdown", "## The runs"),
    ("code", '''\
runs = pd.DataFrame(report["runs"])
display(runs[["file", "status", "mode", "seed", "tournaments", "f_max", "f_avg"]])
unfinished = runs[runs["status"] != "complete"]
if len(unfinished):
    display(Markdown(f"**{len(unfinished)} run(s) not complete**: their figures are those "
                     "of the tournaments done so far."))'''),
    ("markdown", "## Table 5"),
    ("code", '''\
table = sr.table5(report)
csv = os.path.join(STRIDER_FIGURES, "sweep_table5.csv")
table.to_csv(csv, index=False)
print("saved", csv)

PAPER_NAMES = {"max_f_max": "max(f_max)", "mean_f_max": "mean f_max",
               "s_f_max": "s(f_max)", "mean_f_avg": "mean f_avg"}


def bold_best(row):
    marked = row["best"].split()
    return ["font-weight: bold" if c in marked else "" for c in row.index]


display(table.style.apply(bold_best, axis=1)
        .format("{:.1f}", subset=sr.TABLE5_COLUMNS, na_rep="-")
        .relabel_index([PAPER_NAMES.get(c, c) for c in table.columns], axis=1)
        .hide(axis="index"))'''),
    ("code", '''\
def setting_label(row):
    keys = [row["partition"]] if row["partition"] else report["varied"]
    return "\\n".join(f"{k} = {row[k]}" for k in keys)


gap = np.concatenate([[0], np.cumsum(table["partition"].ne(table["partition"].shift())
                                     .to_numpy()[1:])])
x = np.arange(len(table)) + 0.6 * gap  # a gap between partitions
width = 0.27
fig, ax = plt.subplots(figsize=(max(6, 1.3 * len(table) + 2), 4.8))
bars = [("max_f_max", None, "max(f_max)"), ("mean_f_max", "s_f_max", "mean f_max ± s(f_max)"),
        ("mean_f_avg", None, "mean f_avg")]
for offset, (column, error, label) in zip((-width, 0, width), bars):
    ax.bar(x + offset, table[column], width, label=label,
           yerr=None if error is None else table[error].fillna(0), capsize=3)
    tops = table[column] + (0 if error is None else table[error].fillna(0))
    for xi, value, best in zip(x + offset, tops, table["best"]):
        if column in best.split():
            ax.annotate("★", (xi, value), ha="center", va="bottom", fontsize=11,
                        xytext=(0, 2), textcoords="offset points")
ax.set_xticks(x, [setting_label(r) for _, r in table.iterrows()], fontsize=8)
ax.set(ylabel="fitness (Eq. 5)" if set(runs["mode"]) == {"ode"} else "fitness",
       title=f"{os.path.basename(os.path.normpath(STRIDER_SWEEP))}: Table 5 "
             "(★ best of its partition)")
ax.legend(fontsize="small")
ax.grid(axis="y", alpha=0.3)
save(fig, "sweep_table5.png")'''),
]

NOTEBOOKS = {"run_overview.ipynb": OVERVIEW, "gait.ipynb": GAIT,
             "sweep_table5.ipynb": SWEEP}


def notebook(cells):
    nb = nbformat.v4.new_notebook()
    nb.metadata = {"kernelspec": {"display_name": "Python 3", "language": "python",
                                  "name": "python3"},
                   "language_info": {"name": "python"}}
    for kind, source in cells:
        if kind == "markdown":
            nb.cells.append(nbformat.v4.new_markdown_cell(source))
        else:
            cell = nbformat.v4.new_code_cell(source)
            if kind == "parameters":
                cell.metadata["tags"] = ["parameters"]  # papermill's convention
            nb.cells.append(cell)
    for i, cell in enumerate(nb.cells):
        cell["id"] = f"cell-{i}"  # stable ids: regenerating changes nothing
    nbformat.validate(nb)
    return nbformat.writes(nb) + "\n"


def main(argv):
    check = argv[1:] == ["--check"]
    stale = []
    for filename, cells in NOTEBOOKS.items():
        path = os.path.join(HERE, filename)
        text = notebook(cells)
        if check:
            with open(path) as f:
                if f.read() != text:
                    stale.append(filename)
        else:
            with open(path, "w") as f:
                f.write(text)
    if stale:
        print("not as make_notebooks.py writes them:", ", ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
