#!/usr/bin/python3
"""Figures of trispace results: plot.py DIR [-o OUTDIR].

DIR is one of
  a run directory    (log.csv, summary.json)          written by `trispace simulate`,
  a learn directory  (learn.json, iterations.csv, before/, after/)  by `trispace learn`,
  a study directory  (table.md or table.csv, one learn directory per row)  by `trispace study`,
  a workspace directory (workspace.csv, summary.json)  by `trispace workspace`.
PNGs go into OUTDIR (default: DIR); the paths written are printed one per line. What each
figure shows: docs/plots.md.

Exit codes: 0 figures written, 2 a directory or file it cannot use, 3 matplotlib or numpy missing.
"""

import argparse
import csv
import json
import math
import os
import re
import sys
import warnings

PROG = "plot.py"


def fail(message, code=2):
    print(f"{PROG}: {message}", file=sys.stderr)
    sys.exit(code)


class PlotError(Exception):
    """A file that cannot be used; a study reports it and goes on with its other rows."""


def warn(message):
    print(f"{PROG}: warning: {message}", file=sys.stderr)


np = plt = ticker = None  # imported by import_plotting(), once the directory is known to be usable


def import_plotting():
    """numpy and matplotlib (Agg): a second or so, so only after the directory has been checked."""
    global np, plt, ticker
    try:
        import numpy
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot
        import matplotlib.ticker
    except ImportError as error:
        name = getattr(error, "name", None) or "matplotlib"
        package = "python3-numpy" if name == "numpy" else "python3-matplotlib"
        fail(f"{sys.executable} cannot import {name} ({error}); "
             f"install the Debian package {package}: sudo apt-get install {package}", 3)
    np, plt, ticker = numpy, matplotlib.pyplot, matplotlib.ticker
    plt.rcParams.update({
        "axes.grid": True,
        "grid.alpha": 0.3,
        "axes.titlesize": 10,
        "axes.labelsize": 9,
        "xtick.labelsize": 8,
        "ytick.labelsize": 8,
        "legend.fontsize": 8,
        "figure.titlesize": 11,
    })


DPI = 110
WIDTH = 9.0  # inches
BEFORE_COLOUR, AFTER_COLOUR = "#d62728", "#1f77b4"


# ---------------------------------------------------------------------------------------------
# Reading


class Log:
    """log.csv as numeric columns (NaN where a value is missing or not a number) plus status."""

    def __init__(self, path):
        self.path = path
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        if not rows or not rows[0]:
            raise ValueError(f"{path}: empty file (expected a header line)")
        self.names = [name.strip() for name in rows[0]]
        data = [r for r in rows[1:] if r]
        self.rows = len(data)
        self.status = []
        self.columns = {}
        for j, name in enumerate(self.names):
            cells = [r[j] if j < len(r) else "" for r in data]
            if name == "status":
                self.status = cells
            else:
                self.columns[name] = np.array([to_float(c) for c in cells], dtype=float)
        if "t" not in self.columns:
            raise ValueError(f"{path}: no column 't' (is this a trispace log?)")
        self.t = self.columns["t"]

    def group(self, prefix):
        """Column names starting with prefix, in file order."""
        return [n for n in self.names if n.startswith(prefix) and n in self.columns]

    def matrix(self, names):
        if not names:
            return np.zeros((self.rows, 0))
        return np.column_stack([self.columns[n] for n in names])

    def has_finite(self, name):
        return name in self.columns and np.isfinite(self.columns[name]).any()


def to_float(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def read_json(path, required=True):
    if not os.path.isfile(path):
        if required:
            raise ValueError(f"{path}: missing")
        return None
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, json.JSONDecodeError) as error:
        raise ValueError(f"{path}: not valid JSON ({error})")


def number(value):
    """A JSON value as a float (null, strings and missing -> NaN)."""
    try:
        return float(value)
    except (TypeError, ValueError):
        return math.nan


# ---------------------------------------------------------------------------------------------
# Helpers


ORIENTATION_AXES = ("a", "b", "g")
AXIS_NAMES = {"a": "α", "b": "β", "g": "γ"}  # XYZ Euler angles


def axis_kind(label):
    """'x' -> position, 'a' -> orientation ('ee.a' for several operational spaces)."""
    return "orientation" if label.split(".")[-1] in ORIENTATION_AXES else "position"


def unit_of(label):
    return "rad" if axis_kind(label) == "orientation" else "m"


def pretty_axis(label):
    *space, axis = label.split(".")
    name = AXIS_NAMES.get(axis, axis)
    return f"{space[0]} {name}" if space else name


class Writer:
    """Saves figures into a directory and remembers what it wrote."""

    def __init__(self, directory):
        self.directory = directory
        self.written = []

    def sub(self, name):
        child = Writer(os.path.join(self.directory, name))
        child.written = self.written
        return child

    def save(self, fig, name):
        os.makedirs(self.directory, exist_ok=True)
        path = os.path.join(self.directory, name + ".png")
        fig.savefig(path, dpi=DPI)
        plt.close(fig)
        self.written.append(path)


def figure(rows, height_per_row=1.9, sharex=True):
    fig, axes = plt.subplots(rows, 1, figsize=(WIDTH, 1.0 + height_per_row * rows), sharex=sharex,
                             squeeze=False, layout="constrained")
    return fig, list(axes[:, 0])


def style_line(n):
    """A marker for logs too short to show as a line (a run that failed at once)."""
    return {"marker": "."} if n < 3 else {}


def entries(ax):
    return len(ax.get_legend_handles_labels()[0])


def legend(ax, loc="best"):
    if entries(ax):
        ax.legend(loc=loc, ncol=1 if entries(ax) <= 4 else min(6, math.ceil(entries(ax) / 2)), framealpha=0.8)


def legend_above(ax, handles=None, labels=None):
    """A one-row legend between the title and the top panel, where it hides no data."""
    if handles is None:
        handles, labels = ax.get_legend_handles_labels()
    if handles:
        ax.legend(handles, labels, loc="lower left", bbox_to_anchor=(0.0, 1.02), ncol=min(len(labels), 5),
                  borderaxespad=0, frameon=False)


def legend_outside(ax):
    if entries(ax):
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), ncol=1 if entries(ax) <= 14 else 2,
                  framealpha=0.8, borderaxespad=0)


def finish_time_axis(axes, log, summary):
    axes[-1].set_xlabel("time t (s)")
    t_end = np.nanmax(log.t) if log.rows > 0 and np.isfinite(log.t).any() else 0.0
    failed = bool(summary) and not summary.get("success", True)
    t_fail = number(summary.get("failure_time")) if failed else math.nan
    if math.isfinite(t_fail):
        t_end = max(t_end, t_fail)
    if t_end <= 0:  # a run that stopped at its first step: show its first ten steps' worth
        frequency = number((summary or {}).get("frequency_hz"))
        t_end = 10.0 / frequency if math.isfinite(frequency) and frequency > 0 else 1.0
    for ax in axes:
        ax.set_xlim(0, t_end * (1.02 if failed else 1.0))


def mark_failure(axes, summary, label=True, colour="#b00000"):
    """A vertical line at the failure time of a failed run."""
    if not summary or summary.get("success", True):
        return
    t_fail = number(summary.get("failure_time"))
    if not math.isfinite(t_fail):
        return
    for i, ax in enumerate(axes):
        ax.axvline(t_fail, color=colour, linestyle=":", linewidth=1.4,
                   label="failure" if (label and i == 0) else None)


def run_title(summary, directory, what):
    name = (summary or {}).get("experiment") or os.path.basename(os.path.normpath(directory))
    text = f"{name}: {what}"
    if summary and not summary.get("success", True):
        text += f"\nFAILED at t = {number(summary.get('failure_time')):.3g} s: {summary.get('failure_reason')}"
    return text


def note_if_empty(ax, log):
    if log.rows == 0:
        ax.text(0.5, 0.5, "no samples logged", transform=ax.transAxes, ha="center", va="center",
                color="grey")


def row_norm(matrix):
    if matrix.shape[1] == 0:
        return np.full(matrix.shape[0], math.nan)
    return np.sqrt(np.sum(matrix * matrix, axis=1))


def error_norms(log):
    """[(label, unit, ||e|| over time)] for the position and the orientation error."""
    out = []
    labels = [n[2:] for n in log.group("e_")]
    for kind, unit, symbol in (("position", "m", "‖e_p‖"), ("orientation", "rad", "‖e_o‖")):
        names = ["e_" + l for l in labels if axis_kind(l) == kind]
        if names:
            out.append((f"{kind} error {symbol}", unit, row_norm(log.matrix(names))))
    return out


def cable_columns(log):
    return log.group("f_")


def direct_columns(log):
    return [n for n in log.names if re.fullmatch(r"tau\d+", n) and n in log.columns]


def pair_columns(log):
    return log.group("d_")


def interference_limits(summary):
    inter = (summary or {}).get("interference") or {}
    return number(inter.get("buffer")), number(inter.get("hard_limit"))


def draw_interference_limits(ax, summary):
    buffer, hard = interference_limits(summary)
    if math.isfinite(buffer):
        ax.axhline(buffer, color="0.35", linestyle="--", linewidth=1.2, label=f"buffer ε = {buffer:g} m")
    if math.isfinite(hard):
        ax.axhline(hard, color="black", linestyle="-", linewidth=1.4, label=f"hard limit = {hard:g} m")
    if math.isfinite(buffer) and math.isfinite(hard) and buffer > hard:
        ax.axhspan(hard, buffer, color="#d62728", alpha=0.08, linewidth=0, label="avoidance transition")


def has_interference(log):
    return bool(pair_columns(log)) or log.has_finite("dmin")


def min_distance(log):
    if log.has_finite("dmin"):
        return log.columns["dmin"]
    pairs = pair_columns(log)
    if pairs:
        with warnings.catch_warnings():  # rows where every distance is NaN stay NaN, quietly
            warnings.simplefilter("ignore", RuntimeWarning)
            return np.nanmin(log.matrix(pairs), axis=1)
    return np.full(log.rows, math.nan)


# ---------------------------------------------------------------------------------------------
# Run directory


def plot_run(directory, out):
    log_path = os.path.join(directory, "log.csv")
    try:
        log = Log(log_path)
        summary = read_json(os.path.join(directory, "summary.json"), required=False)
    except (OSError, ValueError) as error:
        raise PlotError(str(error)) from None
    if summary is None:
        warn(f"{directory}: no summary.json; plotting without bounds, failure time or names")
    plot_tracking(log, summary, directory, out)
    plot_error(log, summary, directory, out)
    plot_actuation(log, summary, directory, out)
    plot_manipulability(log, summary, directory, out)
    if has_interference(log):
        plot_interference(log, summary, directory, out)
    plot_joints(log, summary, directory, out)
    plot_path3d({"run": (log, summary)}, run_title(summary, directory, "operational point path in 3D"), out,
                "path3d")


def position_spaces(log):
    """{space prefix: (xd names, x names)} of every operational space that tracks x, y and z."""
    spaces = {}
    for name in log.group("xd_"):
        *space, axis = name[3:].split(".")
        spaces.setdefault(".".join(space), {})[axis] = name
    return {space: ([axes[a] for a in "xyz"], ["x_" + axes[a][3:] for a in "xyz"])
            for space, axes in spaces.items() if all(a in axes for a in "xyz")}


def plot_path3d(runs, title, out, name):
    """The reference against the actual path of each position space in 3D (the paper's Figs. 4(a), 5(a))."""
    first = next(iter(runs.values()))[0]
    spaces = position_spaces(first)
    if not spaces:
        return  # no space tracks all of x, y and z: the tracking figure shows what there is
    from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the 3d projection)
    fig = plt.figure(figsize=(6.4 * min(len(spaces), 2), 5.6), layout="constrained")
    colours = {"run": AFTER_COLOUR, "before": BEFORE_COLOUR, "after": AFTER_COLOUR}
    for i, (space, (desired, actual)) in enumerate(spaces.items()):
        ax = fig.add_subplot(1, len(spaces), i + 1, projection="3d")
        ref = first.matrix(desired)
        ax.plot(ref[:, 0], ref[:, 1], ref[:, 2], color="black", linestyle="--", linewidth=1.2, label="reference $x_d$")
        points = [ref]
        for which, (log, summary) in runs.items():
            if not all(n in log.columns for n in actual):
                continue
            x = log.matrix(actual)
            points.append(x)
            label = {"run": "actual $x$", "before": "before learning (θ0)", "after": "after learning (θ*)"}[which]
            ax.plot(x[:, 0], x[:, 1], x[:, 2], color=colours[which], linewidth=1.3, label=label, **style_line(log.rows))
            if log.rows and summary and not summary.get("success", True):
                ax.scatter([x[-1, 0]], [x[-1, 1]], [x[-1, 2]], color="#b00000", marker="x", s=60,
                           label="failure" if which == "run" else f"failure ({which})")
        if first.rows:
            ax.scatter([ref[0, 0]], [ref[0, 1]], [ref[0, 2]], color="black", marker="o", s=16, label="start")
        # Equal scale on the three axes, so the star is not stretched.
        stacked = np.vstack([p for p in points if p.size])
        lo, hi = np.nanmin(stacked, axis=0), np.nanmax(stacked, axis=0)
        span = max(float(np.nanmax(hi - lo)), 1e-6)
        centre = (lo + hi) / 2
        for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
            setter(c - span / 2, c + span / 2)
        ax.set_box_aspect((1, 1, 1))
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_zlabel("z (m)")
        ax.tick_params(labelsize=7)
        if space:
            ax.set_title(space)
        ax.legend(loc="upper left", fontsize=7)
    fig.suptitle(title)
    out.save(fig, name)


def plot_tracking(log, summary, directory, out):
    labels = [n[3:] for n in log.group("xd_")]
    if not labels:
        warn(f"{log.path}: no xd_ columns; skipping the tracking figure")
        return
    fig, axes = figure(len(labels), 1.6)
    for ax, label in zip(axes, labels):
        ax.plot(log.t, log.columns["xd_" + label], color="black", linestyle="--", linewidth=1.2,
                label="desired $x_d$", **style_line(log.rows))
        if "x_" + label in log.columns:
            ax.plot(log.t, log.columns["x_" + label], color=AFTER_COLOUR, linewidth=1.2, label="actual $x$",
                    **style_line(log.rows))
        ax.set_ylabel(f"{pretty_axis(label)} ({unit_of(label)})")
        note_if_empty(ax, log)
    mark_failure(axes, summary)
    legend_above(axes[0])
    finish_time_axis(axes, log, summary)
    what = "operational space tracking"
    if any(axis_kind(l) == "orientation" for l in labels):
        what += " (orientation: XYZ Euler angles α, β, γ)"
    fig.suptitle(run_title(summary, directory, what))
    out.save(fig, "tracking")


def plot_error(log, summary, directory, out):
    norms = error_norms(log)
    if not norms:
        warn(f"{log.path}: no e_ columns; skipping the tracking error figure")
        return
    fig, axes = figure(len(norms), 2.3)
    rmse = (summary or {}).get("rmse") or {}
    for ax, (label, unit, values) in zip(axes, norms):
        ax.plot(log.t, values, color=AFTER_COLOUR, linewidth=1.2, **style_line(log.rows))
        ax.set_ylabel(f"{label} ({unit})")
        ax.set_ylim(bottom=0)
        note_if_empty(ax, log)
        kind = label.split()[0]
        per_axis = [f"{pretty_axis(k)} {number(v):.3g}" for k, v in rmse.items() if axis_kind(k) == kind]
        if per_axis:
            ax.text(0.01, 0.97, "RMSE " + ", ".join(per_axis) + f" {unit}", transform=ax.transAxes, va="top",
                    fontsize=8, bbox=dict(facecolor="white", alpha=0.8, edgecolor="none"))
    # Steps whose QP was not solved (the controller fell back): ticks along the bottom.
    bad = [i for i, s in enumerate(log.status) if s and s != "ok"]
    if bad:
        for ax in axes:
            ax.plot(log.t[bad], np.zeros(len(bad)), linestyle="none", marker="|", color="#ff7f0e", markersize=8,
                    clip_on=False, label="QP not solved" if ax is axes[0] else None)
    mark_failure(axes, summary)
    legend_above(axes[0])
    finish_time_axis(axes, log, summary)
    fig.suptitle(run_title(summary, directory, "tracking error norm"))
    out.save(fig, "error_norm")


def actuator_bounds(summary):
    return {a.get("name"): (number(a.get("min")), number(a.get("max")))
            for a in (summary or {}).get("actuators") or [] if isinstance(a, dict)}


def actuator_label(name):
    return name[2:] if name.startswith("f_") else "τ" + name[3:]


def draw_actuators(ax, log, names, bounds, unit, what):
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, name in enumerate(names):
        ax.plot(log.t, log.columns[name], color=colours[i % len(colours)], linewidth=1.0,
                label=actuator_label(name), **style_line(log.rows))
    # Each distinct bound value once, dashed; named by its actuators unless all share it.
    owners = {}
    for name in names:
        for value in bounds.get(name, ()):
            if math.isfinite(value):
                owners.setdefault(value, []).append(actuator_label(name))
    for k, (value, who) in enumerate(sorted(owners.items())):
        ax.axhline(value, color="0.3", linestyle="--", linewidth=0.9, label="bounds" if k == 0 else None)
        if len(who) < len(names):
            ax.annotate(", ".join(who), xy=(1.0, value), xycoords=("axes fraction", "data"), xytext=(-3, 2),
                        textcoords="offset points", ha="right", va="bottom", fontsize=7, color="0.3")
    ax.set_ylabel(f"{what} ({unit})")
    note_if_empty(ax, log)
    legend_outside(ax)


def plot_actuation(log, summary, directory, out):
    cables, direct = cable_columns(log), direct_columns(log)
    panels = [p for p in ((cables, "N", "cable force f"), (direct, "N m", "joint effort τ")) if p[0]]
    if not panels:
        warn(f"{log.path}: no actuation columns; skipping the actuation figure")
        return
    fig, axes = figure(len(panels), 2.8)
    bounds = actuator_bounds(summary)
    for ax, (names, unit, what) in zip(axes, panels):
        draw_actuators(ax, log, names, bounds, unit, what)
    mark_failure(axes, summary, label=False)
    finish_time_axis(axes, log, summary)
    fig.suptitle(run_title(summary, directory, "actuation commands a = [f; τ] and their bounds"))
    out.save(fig, "actuation")


def plot_manipulability(log, summary, directory, out):
    if "K" not in log.columns:
        warn(f"{log.path}: no K column; skipping the manipulability figure")
        return
    fig, axes = figure(1, 2.6)
    ax = axes[0]
    ax.plot(log.t, log.columns["K"], color="black", linewidth=1.2, **style_line(log.rows))
    ax.set_ylabel("manipulability K(q)")
    ax.axhline(0.0, color="0.4", linewidth=0.8)
    note_if_empty(ax, log)
    mark_failure(axes, summary)
    legend_above(ax)
    finish_time_axis(axes, log, summary)
    fig.suptitle(run_title(summary, directory, "manipulability K(q)"))
    out.save(fig, "manipulability")


def plot_interference(log, summary, directory, out):
    """Every pair thin, the minimum thick, buffer dashed, hard limit solid (the paper's Fig. 6c)."""
    fig, axes = figure(1, 3.4)
    ax = axes[0]
    pairs = pair_columns(log)
    buffer, _ = interference_limits(summary)
    lowest = {n: np.nanmin(log.columns[n]) if np.isfinite(log.columns[n]).any() else math.inf for n in pairs}
    # Name (and colour) the pairs that matter: those entering the buffer, else the closest few.
    threshold = buffer if math.isfinite(buffer) else math.inf
    named = sorted((n for n in pairs if lowest[n] < threshold), key=lambda n: lowest[n])[:8]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for name in pairs:
        if name not in named:
            ax.plot(log.t, log.columns[name], linewidth=0.7, color="0.65", zorder=3)
    others = len(pairs) - len(named)
    if others:
        ax.plot([], [], linewidth=0.7, color="0.65", label=f"{others} {'other ' if named else ''}cable-link pairs")
    ax.plot(log.t, min_distance(log), color="black", linewidth=2.4, label="minimum $δ_{min}$", zorder=2,
            **style_line(log.rows))
    for i, name in enumerate(named):
        ax.plot(log.t, log.columns[name], linewidth=1.0, color=colours[(i + 1) % len(colours)], zorder=4,
                label=name[2:].replace("|", " – "))
    draw_interference_limits(ax, summary)
    ax.set_ylabel("cable-link distance (m)")
    ax.set_ylim(bottom=0)
    note_if_empty(ax, log)
    mark_failure(axes, summary)
    legend_outside(ax)
    finish_time_axis(axes, log, summary)
    fig.suptitle(run_title(summary, directory, "cable-link distances"))
    out.save(fig, "interference")


def plot_joints(log, summary, directory, out):
    names = [n for n in log.names if re.fullmatch(r"q\d+", n) and n in log.columns]
    if not names:
        warn(f"{log.path}: no q columns; skipping the joint figure")
        return
    fig, axes = figure(1, 3.2)
    ax = axes[0]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    styles = ["-", "--", "-."]
    for i, name in enumerate(names):
        ax.plot(log.t, log.columns[name], color=colours[i % len(colours)], linestyle=styles[(i // 10) % 3],
                linewidth=1.2, label=f"$q_{{{name[1:]}}}$", **style_line(log.rows))
    ax.set_ylabel("joint position q (rad or m)")
    note_if_empty(ax, log)
    mark_failure(axes, summary, label=False)
    legend_outside(ax)
    finish_time_axis(axes, log, summary)
    fig.suptitle(run_title(summary, directory, "joint space position q"))
    out.save(fig, "joints")


# ---------------------------------------------------------------------------------------------
# Learn directory


class Iterations:
    """iterations.csv: one row per iteration, or per evaluation (a column 'evaluation')."""

    def __init__(self, path):
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        if not rows:
            raise ValueError(f"{path}: no rows")
        self.names = list(rows[0].keys())
        if "iteration" not in self.names:
            raise ValueError(f"{path}: no column 'iteration'")
        self.per_evaluation = "evaluation" in self.names
        self.theta_names = sorted((n for n in self.names if re.fullmatch(r"theta_\d+", n)),
                                  key=lambda n: int(n.split("_")[1]))
        self.rows = [{k: to_float(v) for k, v in r.items() if k is not None and v is not None} for r in rows]

    def column(self, rows, name):
        return np.array([r.get(name, math.nan) for r in rows], dtype=float)

    def is_new_best(self, row, best):
        """Whether an evaluation became the best so far: its P is the row's best_P when the file
        has that column (P may be renormalised as learning goes), else a lower P."""
        p = row.get("P", math.nan)
        if not math.isfinite(p):
            return False
        if "best_P" in self.names and math.isfinite(row.get("best_P", math.nan)):
            return abs(p - row["best_P"]) <= 1e-9 * max(1.0, abs(p))
        return best is None or p < best["P"]

    def per_iteration(self):
        """Rows reduced to one per iteration: for evaluations, the best so far after each."""
        if not self.per_evaluation:
            return self.rows
        best, out = None, []
        iterations = sorted({r["iteration"] for r in self.rows if math.isfinite(r.get("iteration", math.nan))})
        for it in iterations:
            for r in self.rows:
                if r.get("iteration") == it and self.is_new_best(r, best):
                    best = r
            if best is not None:
                out.append(dict(best, iteration=it))
        return out


def theta_labels(count):
    """theta = [d_1..d_n; ln alpha; ln beta] (eq 24)."""
    n = count - 2
    return [f"$d_{{{i + 1}}}$" for i in range(n)] + ["ln α", "ln β"]


def log_scale_if_wide(ax, values):
    """Log scale when the positive values span more than 10x, with plain-number ticks at 1, 2, 5."""
    if positive_span(values) <= 10:
        return
    ax.set_yscale("log")
    plain = ticker.FuncFormatter(lambda v, _: f"{v:g}")
    ax.yaxis.set_major_formatter(plain)
    ax.yaxis.set_minor_locator(ticker.LogLocator(subs=(2.0, 5.0)))
    ax.yaxis.set_minor_formatter(plain)


def positive_span(values):
    v = np.asarray([x for x in values if math.isfinite(x) and x > 0])
    return (v.max() / v.min()) if v.size else 1.0


def plot_learn(directory, out):
    try:
        learn = read_json(os.path.join(directory, "learn.json"), required=False)
        it_path = os.path.join(directory, "iterations.csv")
        searched = (learn or {}).get("learned", True)
        iterations = Iterations(it_path) if searched and os.path.isfile(it_path) else None
    except (OSError, ValueError) as error:
        raise PlotError(str(error)) from None
    if learn is None:
        warn(f"{directory}: no learn.json; plotting from what is there")
        learn = {}
    name = learn.get("experiment") or os.path.basename(os.path.normpath(directory))
    if learn.get("learned", True):  # a study row with `learn: false` ran theta0 only: no search to draw
        plot_performance(learn, iterations, name, out)
        plot_theta(learn, iterations, name, out)
    runs = {}
    for which in ("before", "after"):
        sub = os.path.join(directory, which)
        if os.path.isfile(os.path.join(sub, "log.csv")):
            try:
                runs[which] = (Log(os.path.join(sub, "log.csv")),
                               read_json(os.path.join(sub, "summary.json"), required=False))
            except (OSError, ValueError) as error:
                raise PlotError(str(error)) from None
        elif which == "before" or learn.get("learned", True):  # a row with `learn: false` has no after/
            warn(f"{directory}: no {which}/log.csv")
    if runs:
        plot_comparison(learn, runs, name, out)
        plot_path3d(runs, f"{name}: operational point path before and after learning", out, "learn_path3d")
    for which in runs:
        plot_run(os.path.join(directory, which), out.sub(which))


def plot_performance(learn, iterations, name, out):
    history = [number(p) for p in learn.get("P_history") or []]
    p0 = number(learn.get("P0"))
    best_its, best = [], []
    if history:
        best_its = list(range(0 if math.isfinite(p0) else 1, len(history) + 1))
        best = ([p0] if math.isfinite(p0) else []) + history
    elif iterations:
        rows = iterations.per_iteration()
        best_its = list(iterations.column(rows, "iteration"))
        key = "best_P" if "best_P" in iterations.names else "P"
        best = list(iterations.column(rows, key))
    if not best:
        warn("no P_history in learn.json and no iterations.csv; skipping the performance figure")
        return
    components = iterations and all(c in iterations.names for c in ("P_E", "P_C", "P_D"))
    fig, axes = figure(2 if components else 1, 2.6)
    ax = axes[0]
    if iterations and iterations.per_evaluation:
        its, ps = iterations.column(iterations.rows, "iteration"), iterations.column(iterations.rows, "P")
        ok = iterations.column(iterations.rows, "success") != 0 if "success" in iterations.names \
            else np.ones(len(ps), dtype=bool)
        ax.plot(its[ok], ps[ok], linestyle="none", marker=".", color="0.6", markersize=4, label="evaluated θ")
        if (~ok).any():
            ax.plot(its[~ok], ps[~ok], linestyle="none", marker="x", color="#b00000", markersize=4,
                    label="evaluated θ, run failed")
    ax.plot(best_its, best, color=AFTER_COLOUR, marker="o", markersize=4, linewidth=1.6, label="best P(θ)")
    log_scale_if_wide(ax, best + (list(iterations.column(iterations.rows, "P")) if iterations else []))
    ax.set_ylabel("performance P(θ)")
    p_star = number(learn.get("P_star"))
    if math.isfinite(p0) and math.isfinite(p_star):
        ax.set_title(f"P: {p0:.4g} → {p_star:.4g} ({learn.get('evaluations', '?')} evaluations"
                     + (f", {number(learn.get('wall_time_s')):.3g} s)" if math.isfinite(number(learn.get("wall_time_s")))
                        else ")"))
    legend(ax, loc="upper right")
    if components:
        # Each index relative to its first value: they differ by orders of magnitude in size.
        rows = iterations.per_iteration()
        its = iterations.column(rows, "iteration")
        names = {"P_E": "$P_E$ = ‖E‖ (tracking)", "P_C": "$P_C$ = ‖A_C‖ (cables)", "P_D": "$P_D$ = ‖A_D‖ (direct)"}
        for key, colour in (("P_E", "#2ca02c"), ("P_C", "#9467bd"), ("P_D", "#8c564b")):
            values = iterations.column(rows, key)
            if len(values) and math.isfinite(values[0]) and values[0] != 0:
                axes[1].plot(its, values / values[0], marker="o", markersize=3, linewidth=1.2, color=colour,
                             label=f"{names[key]}, first {values[0]:.4g}")
        axes[1].axhline(1.0, color="0.4", linewidth=0.8)
        axes[1].set_ylabel("index of the best θ\n/ its first value")
        legend_outside(axes[1])
    axes[-1].set_xlabel("iteration")
    axes[-1].xaxis.get_major_locator().set_params(integer=True)
    fig.suptitle(f"{name}: iterative learning, performance function")
    out.save(fig, "performance")


def plot_theta(learn, iterations, name, out):
    theta0 = [number(v) for v in learn.get("theta0") or []]
    theta_star = [number(v) for v in learn.get("theta_star") or []]
    if iterations and iterations.theta_names:
        rows = iterations.per_iteration()
        its = list(iterations.column(rows, "iteration"))
        thetas = [list(iterations.column(rows, n)) for n in iterations.theta_names]
        if theta0 and len(theta0) == len(thetas) and (not its or its[0] > 0):
            its = [0] + its
            thetas = [[v0] + t for v0, t in zip(theta0, thetas)]
        count = len(thetas)
    elif theta0 and theta_star and len(theta0) == len(theta_star):
        its, thetas, count = [0, 1], None, len(theta0)
    else:
        warn("no theta history and no theta0/theta_star; skipping the theta figure")
        return
    labels = theta_labels(count) if count >= 3 else [f"θ{i + 1}" for i in range(count)]
    fig, axes = figure(2, 2.6, sharex=thetas is not None)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    groups = ((axes[0], range(count - 2), "null-space exploration d"), (axes[1], range(count - 2, count), "ln α, ln β"))
    if thetas is not None:
        for ax, indices, what in groups:
            for i in indices:
                finite = np.isfinite(thetas[i]).any()
                # ln beta = -inf is beta = 0 (no avoidance): say so rather than draw nothing silently.
                ax.plot(its, thetas[i], marker="o", markersize=3, linewidth=1.3, color=colours[i % len(colours)],
                        label=labels[i] if finite else f"{labels[i]} = −∞ (not drawn)")
            ax.set_ylabel(what)
            legend_outside(ax)
        axes[-1].set_xlabel("iteration")
        axes[-1].xaxis.get_major_locator().set_params(integer=True)
        title = "parameters θ of the best run after each iteration"
    else:
        for ax, indices, what in groups:
            idx = list(indices)
            x = np.arange(len(idx))
            ax.bar(x - 0.2, [theta0[i] for i in idx], 0.4, color=BEFORE_COLOUR, label="θ0")
            ax.bar(x + 0.2, [theta_star[i] for i in idx], 0.4, color=AFTER_COLOUR, label="θ*")
            ax.set_xticks(x, [labels[i] for i in idx])
            ax.set_ylabel(what)
            legend_outside(ax)
        title = "parameters θ before (θ0) and after (θ*) learning"
    fig.suptitle(f"{name}: {title}")
    out.save(fig, "theta")


def plot_comparison(learn, runs, name, out):
    """Before/after overlays of the quantities the performance function weighs, and K and δ."""
    first = next(iter(runs.values()))
    panels = [("error", None)]
    cable = any(cable_columns(log) for log, _ in runs.values())
    direct = any(direct_columns(log) for log, _ in runs.values())
    if cable:
        panels.append(("cable", "cable force norm ‖f‖ (N)"))
    if direct:
        panels.append(("direct", "joint effort norm ‖τ‖ (N m)"))
    panels.append(("K", "manipulability K(q)"))
    if any(has_interference(log) for log, _ in runs.values()):
        panels.append(("dmin", "min distance δ_min (m)"))
    # The error panel splits into position and orientation when both exist.
    error_kinds = [(label, unit) for label, unit, _ in error_norms(first[0])]
    rows = len(panels) - 1 + max(1, len(error_kinds))
    fig, axes = figure(rows, 1.8)
    styles = {"before": dict(color=BEFORE_COLOUR, linewidth=1.2), "after": dict(color=AFTER_COLOUR, linewidth=1.2)}
    p_value = {"before": number(learn.get("P0")), "after": number(learn.get("P_star"))}
    for which, (log, summary) in runs.items():
        label = ("before (θ0)" if which == "before" else "after (θ*)")
        if math.isfinite(p_value[which]):
            label += f", P = {p_value[which]:.4g}"
        if summary and not summary.get("success", True):
            label += ", failed"
        kw = dict(styles[which], label=label, **style_line(log.rows))
        row = 0
        norms = error_norms(log)
        for k in range(max(1, len(error_kinds))):
            if k < len(norms):
                axes[row].plot(log.t, norms[k][2], **kw)
            row += 1
        for key, _ in panels[1:]:
            ax = axes[row]
            row += 1
            if key == "cable":
                values = row_norm(log.matrix(cable_columns(log)))
            elif key == "direct":
                values = row_norm(log.matrix(direct_columns(log)))
            elif key == "K":
                values = log.columns.get("K", np.full(log.rows, math.nan))
            else:
                values = min_distance(log)
            ax.plot(log.t, values, **kw)
        mark_failure(axes, summary, label=False, colour=styles[which]["color"])
    row = 0
    for label, unit in error_kinds or [("error", "")]:
        axes[row].set_ylabel(f"{label.split()[0]} error norm ({unit})" if unit else "error")
        axes[row].set_ylim(bottom=0)
        row += 1
    for key, what in panels[1:]:
        axes[row].set_ylabel(what)
        if key == "dmin":
            draw_interference_limits(axes[row], next((s for _, s in runs.values() if s), None))
        if key == "K":
            axes[row].axhline(0.0, color="0.4", linewidth=0.8)
        else:
            axes[row].set_ylim(bottom=0)
        row += 1
    for ax in axes:
        ax.yaxis.label.set_size(8)
    # One legend for all panels: the two runs and, from the distance panel, its limits.
    handles, labels = axes[0].get_legend_handles_labels()
    if "dmin" in dict(panels):
        for h, l in zip(*axes[-1].get_legend_handles_labels()):
            if not l.startswith(("before", "after")):
                handles.append(h)
                labels.append(l)
    legend_above(axes[0], handles, labels)
    axes[-1].set_xlabel("time t (s)")
    t_end = max((np.nanmax(log.t) for log, _ in runs.values() if log.rows), default=0)
    if t_end > 0:
        for ax in axes:
            ax.set_xlim(0, t_end)
    fig.suptitle(f"{name}: before and after learning")
    out.save(fig, "learn_comparison")


# ---------------------------------------------------------------------------------------------
# Study directory


def is_learn_dir(directory):
    return any(os.path.exists(os.path.join(directory, f)) for f in ("learn.json", "iterations.csv")) or \
        all(os.path.isfile(os.path.join(directory, w, "log.csv")) for w in ("before", "after"))


def study_rows(directory):
    return sorted(e.name for e in os.scandir(directory) if e.is_dir() and is_learn_dir(e.path))


def plot_study(directory, out):
    rows = study_rows(directory)
    if not rows:
        raise PlotError(f"{directory}: a study directory (table.md/table.csv) but no row has a learn directory "
             f"(learn.json, iterations.csv or before/ and after/)")
    failed = []
    for row in rows:
        try:
            plot_learn(os.path.join(directory, row), out.sub(row))
        except PlotError as error:
            print(f"{PROG}: row {row}: {error}", file=sys.stderr)
            failed.append(row)
    plot_study_overview(directory, rows, out)
    if failed:
        raise PlotError(f"{directory}: could not plot row(s) {', '.join(failed)} (see above)")


def plot_study_overview(directory, rows, out):
    values, learned = [], []
    for row in rows:
        try:
            learn = read_json(os.path.join(directory, row, "learn.json"), required=False) or {}
        except ValueError:
            learn = {}  # already reported with the row's own figures
        if learn.get("learned", True):  # rows with `learn: false` have no P to show
            learned.append(row)
            values.append((number(learn.get("P0")), number(learn.get("P_star"))))
    rows = learned
    if not rows:
        return
    if not any(math.isfinite(a) or math.isfinite(b) for a, b in values):
        return
    fig, axes = plt.subplots(1, 1, figsize=(max(5.0, 1.0 + 0.9 * len(rows)), 3.6), layout="constrained")
    x = np.arange(len(rows))
    for shift, index, colour, label in ((-0.2, 0, BEFORE_COLOUR, "P(θ0) before"), (0.2, 1, AFTER_COLOUR, "P(θ*) after")):
        bars = axes.bar(x + shift, [v[index] for v in values], 0.4, color=colour, label=label)
        axes.bar_label(bars, fmt="%.3g", fontsize=7, padding=2)
    axes.set_xticks(x, rows, rotation=30 if len(rows) > 4 else 0, ha="right" if len(rows) > 4 else "center")
    log_scale_if_wide(axes, [v for pair in values for v in pair])
    axes.set_xlim(-0.6, len(rows) - 0.4)
    for i, (a, b) in enumerate(values):
        if not (math.isfinite(a) or math.isfinite(b)):
            axes.text(i, 0.02, "no P in learn.json", transform=axes.get_xaxis_transform(), ha="center", color="grey",
                      fontsize=8)
    axes.set_ylabel("performance P(θ)")
    axes.legend()
    axes.set_title(f"{os.path.basename(os.path.normpath(directory))}: performance before and after learning, per row")
    out.save(fig, "study_performance")


# ---------------------------------------------------------------------------------------------


WORKSPACE_CONDITIONS = [("static", "statically feasible"), ("wrench_closure", "wrench closure"),
                        ("interference_free", "interference-free")]
WORKSPACE_METRICS = [("capacity_margin", "capacity margin"), ("tension_factor", "tension factor"),
                     ("min_distance", "smallest distance (m)"), ("manipulability", "manipulability K"),
                     ("condition_number", "condition number of L_M")]
MAX_SCATTER_POINTS = 40000


def read_workspace(directory):
    """Columns of workspace.csv by name (rows in grid-index order) and summary.json."""
    path = os.path.join(directory, "workspace.csv")
    summary = read_json(os.path.join(directory, "summary.json"))
    with open(path) as f:
        names = f.readline().strip().split(",")
    if not {"index", "px", "py", "pz"} <= set(names):
        raise PlotError(f"{path}: no index, px, py, pz columns (is this a trispace workspace?)")
    values = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if values.shape[0] == 0:
        raise PlotError(f"{path}: no points")
    return {n: values[:, i] for i, n in enumerate(names)}, summary


def plot_workspace(directory, out):
    try:
        columns, summary = read_workspace(directory)
    except (OSError, ValueError) as error:
        raise PlotError(str(error))
    title = f"{summary.get('model', '')} workspace ({summary.get('points', len(columns['index']))} points)"
    # 3D scatter of the operational positions, one figure per condition and metric; long grids
    # are thinned with a fixed stride so the figure stays readable and the same on every run.
    stride = max(1, len(columns["index"]) // MAX_SCATTER_POINTS)
    pos = [columns[k][::stride] for k in ("px", "py", "pz")]
    for name, label in WORKSPACE_CONDITIONS + WORKSPACE_METRICS:
        if name not in columns:
            continue
        value = columns[name][::stride]
        fig = plt.figure(figsize=(6.4, 5.2))
        ax = fig.add_subplot(projection="3d")
        if name in dict(WORKSPACE_CONDITIONS):
            ok = value > 0.5
            ax.scatter(pos[0][~ok], pos[1][~ok], pos[2][~ok], s=3, c="#bbbbbb", alpha=0.35, label="no")
            ax.scatter(pos[0][ok], pos[1][ok], pos[2][ok], s=4, c="#1a7f37", label="yes")
            ax.legend(loc="upper left", title=label, fontsize=8)
        else:
            finite = np.isfinite(value)
            sc = ax.scatter(pos[0][finite], pos[1][finite], pos[2][finite], s=4, c=value[finite], cmap="viridis")
            fig.colorbar(sc, ax=ax, shrink=0.7, label=label)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_zlabel("z (m)")
        ax.set_title(f"{title}: {label}", fontsize=9)
        out.save(fig, f"workspace_3d_{name}")
    # 2D slices over the first two moving axes, the others at their middle sample.
    axes = [a for a in summary.get("grid", {}).get("axes", []) if a["count"] > 1]
    if len(axes) < 2:
        return
    counts = [a["count"] for a in summary["grid"]["axes"]]
    moving = [i for i, a in enumerate(summary["grid"]["axes"]) if a["count"] > 1]
    first, second = moving[0], moving[1]
    index = tuple(slice(None) if i in (first, second) else counts[i] // 2 for i in range(len(counts)))
    fixed = ", ".join(f"{a['name']} = {np.linspace(a['min'], a['max'], a['count'])[a['count'] // 2]:.3g}"
                      for i, a in enumerate(summary["grid"]["axes"]) if i in moving[2:])
    ax1, ax2 = summary["grid"]["axes"][first], summary["grid"]["axes"][second]
    u = np.linspace(ax1["min"], ax1["max"], ax1["count"])
    v = np.linspace(ax2["min"], ax2["max"], ax2["count"])
    for name, label in WORKSPACE_METRICS:
        if name not in columns:
            continue
        grid = columns[name].reshape(counts)[index]
        fig, ax = plt.subplots(figsize=(6.4, 4.8))
        ax.grid(False)
        shown = np.where(np.isfinite(grid), grid, np.nan)
        mesh = ax.pcolormesh(v, u, shown, shading="nearest", cmap="viridis")
        fig.colorbar(mesh, ax=ax, label=label)
        for cond, cond_label in WORKSPACE_CONDITIONS:
            if cond in columns:
                mask = columns[cond].reshape(counts)[index]
                if 0 < mask.sum() < mask.size:
                    ax.contour(v, u, mask, levels=[0.5], colors="white", linewidths=1.0)
        ax.set_xlabel(ax2["name"])
        ax.set_ylabel(ax1["name"])
        ax.set_title(f"{title}: {label}" + (f"\n({fixed}; white: condition boundaries)" if fixed
                                              else "\n(white: condition boundaries)"), fontsize=9)
        out.save(fig, f"workspace_slice_{name}")


def kind_of(directory):
    if os.path.isfile(os.path.join(directory, "workspace.csv")):
        return "workspace"
    if is_learn_dir(directory) and not os.path.isfile(os.path.join(directory, "log.csv")):
        return "learn"
    if os.path.isfile(os.path.join(directory, "log.csv")):
        return "run"
    # Only a table makes a study: any folder holding learn directories (like /tmp) is not one.
    if any(os.path.isfile(os.path.join(directory, f)) for f in ("table.md", "table.csv")):
        return "study"
    return None


def main():
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("directory", help="a run, learn or study directory")
    parser.add_argument("-o", "--output", help="where to write the PNGs (default: DIRECTORY)")
    args = parser.parse_args()
    directory = args.directory
    if not os.path.isdir(directory):
        fail(f"{directory}: no such directory")
    kind = kind_of(directory)
    if kind is None:
        fail(f"{directory}: not a run directory (log.csv), a learn directory (learn.json, iterations.csv, "
             f"before/, after/), a study directory (table.md, table.csv) or a workspace directory (workspace.csv)")
    import_plotting()
    out = Writer(args.output or directory)
    error = None
    try:
        {"run": plot_run, "learn": plot_learn, "study": plot_study, "workspace": plot_workspace}[kind](directory, out)
    except PlotError as e:
        error = str(e)
    except OSError as e:
        error = f"cannot write the figures: {e}"
    for path in out.written:  # what was written before any error, too
        print(path)
    if error:
        fail(error)
    if not out.written:
        fail(f"{directory}: nothing to plot")


if __name__ == "__main__":
    main()
