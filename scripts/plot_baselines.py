#!/usr/bin/env python3
"""The figure of docs/baselines.md from a `trispace study studies/baselines.yaml` output directory.

    scripts/plot_baselines.py STUDY.yaml STUDY_DIR OUT.png

Rows are grouped by experiment; each row's controller is its `trajectory` after the first ", "
(studies/baselines.yaml names them so). A learned row gives two bars, theta0 and theta*. Top: the
RMS of the error norm ||e|| (log scale), bottom: the mean cable-force norm; a hatched bar is a run
that failed before its end (its numbers cover the part it ran), a missing bar one that wrote no
summary.
"""
import json
import math
import os
import sys

import yaml


def summary(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def measures(s):
    if s is None:
        return None
    return {"rms_mm": 1000 * math.sqrt(sum(v * v for v in s["rmse"].values())),
            "force": s["avg_cable_force_norm"], "success": s["success"]}


def main(study_path, directory, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    with open(study_path) as f:
        rows = yaml.safe_load(f)["rows"]
    groups, series, values = [], [], {}
    for row in rows:
        group = os.path.splitext(os.path.basename(row["experiment"]))[0]
        controller = row.get("trajectory", row["name"]).split(", ", 1)[-1]
        if group not in groups:
            groups.append(group)
        runs = [(controller, "before")]
        if row.get("learn", True):
            runs = [(controller + " (θ0)", "before"), (controller + " (θ*, learned)", "after")]
        for label, which in runs:
            if label not in series:
                series.append(label)
            values[(group, label)] = measures(summary(os.path.join(directory, row["name"], which, "summary.json")))
    fig, axes = plt.subplots(2, 1, figsize=(max(9.0, 1.3 * len(groups) + 2), 8.0), layout="constrained")
    width = 0.84 / len(series)
    for j, label in enumerate(series):
        x = np.arange(len(groups)) + (j - (len(series) - 1) / 2) * width
        for ax, key in zip(axes, ("rms_mm", "force")):
            ms = [values.get((g, label)) for g in groups]
            bars = ax.bar(x, [m[key] if m else np.nan for m in ms], width, label=label)
            for b, m in zip(bars, ms):
                if m and not m["success"]:
                    b.set_hatch("///")
                    b.set_alpha(0.55)
    axes[0].set_ylabel("RMS of ||e|| (mm, mrad)")
    axes[0].set_yscale("log")
    axes[1].set_ylabel("mean cable-force norm (N)")
    for ax in axes:
        ax.set_xticks(np.arange(len(groups)), groups, rotation=20, ha="right", fontsize=8)
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(fontsize=7, ncol=3)
    axes[0].set_title("Table II trajectories: tri-space against the computed-torque baselines "
                      "(hatched: failed before the end)")
    fig.savefig(out, dpi=100)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
