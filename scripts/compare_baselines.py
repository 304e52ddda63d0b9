#!/usr/bin/env python3
"""The tri-space controller beside the computed-torque baselines on shipped experiments.

    scripts/compare_baselines.py CLI [EXPERIMENT ...] [--controllers SPEC ...] [--robot sim]
                                 [--out DIR] [--set K=V ...] [--figure PNG]

Each experiment is run once per controller spec: `tri_space` (theta0), `tri_space_learned` (theta*
of `trispace learn EXP`, its after/ run on the experiment's own noise seed), or `TYPE:DISTRIBUTION`
such as `computed_torque_joint:min_2_norm` (`--set control.type=TYPE` and the distribution). The
runs are `trispace simulate` (the ideal plant of the experiment), or with `--robot sim`
`trispace run EXP --robot sim`, the hardware-like simulated robot of the experiment's `robot:`
section (experiments/hardware/; `tri_space_learned` is then not offered: learning on that robot is a
trial session, docs/trials.md).

One markdown table row per run, from its summary.json and log.csv: success (or the failure
time), the RMS of the error norm ||e|| (from the per-row RMSEs; m and rad mixed as in x), the mean
cable-force norm, the largest step of any cable force between two control steps (the continuity
of the forces, the known weakness of the closed-form distributions), the smallest manipulability
and interference distance, the mean and p99 controller step time, and the steps whose controller
status was not ok. Without experiments: the Table I and Table II ones (experiments/*.yaml but the
neck, and experiments/table2/). `--figure`: bars of the RMS error and the force norm per
experiment and controller (matplotlib).
"""
import argparse
import csv
import json
import math
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_CONTROLLERS = [
    "tri_space",
    "tri_space_learned",
    "computed_torque_joint:min_2_norm",
    "computed_torque_joint:min_1_norm",
    "computed_torque_joint:min_inf_norm",
    "computed_torque_joint:closed_form",
    "computed_torque_joint:improved_closed_form",
    "computed_torque_joint:puncture",
    "computed_torque_operational:min_2_norm",
]


def default_experiments():
    first = sorted(p for p in (ROOT / "experiments").glob("*.yaml") if "neck" not in p.name)
    return first + sorted((ROOT / "experiments" / "table2").glob("*.yaml"))


def last_line(p):
    return (p.stderr.strip().splitlines()[-1:] or ["exit %d" % p.returncode])[0]


def run(cli, experiment, spec, out, extra, robot):
    """(summary, run directory, error)."""
    if spec == "tri_space_learned":
        args = [cli, "learn", str(experiment), "-o", str(out), "-q"]
        for s in extra:
            args += ["--set", s]
        p = subprocess.run(args, capture_output=True, text=True)
        summary = out / "after" / "summary.json"
        if p.returncode != 0 or not summary.exists():
            return None, None, last_line(p)
        return json.loads(summary.read_text()), out / "after", None
    kind, _, distribution = spec.partition(":")
    if robot:
        args = [cli, "run", str(experiment), "--robot", robot, "-o", str(out), "-q"]
    else:
        args = [cli, "simulate", str(experiment), "-o", str(out), "-q"]
    args += ["--set", f"control.type={kind}"]
    if distribution:
        args += ["--set", f"control.computed_torque={{distribution: {distribution}}}"]
    for s in extra:
        args += ["--set", s]
    p = subprocess.run(args, capture_output=True, text=True)
    # A run that stopped early (exit 4 online, 1 offline) still wrote its summary.
    if not (out / "summary.json").exists():
        return None, None, last_line(p)
    return json.loads((out / "summary.json").read_text()), out, None


def largest_force_step(log_path):
    """max over steps and cables of |f_i(k) - f_i(k - 1)|, N."""
    worst, previous = 0.0, None
    with open(log_path) as f:
        reader = csv.reader(f)
        header = next(reader)
        cols = [i for i, name in enumerate(header) if name.startswith("f_")]
        for line in reader:
            forces = [float(line[i]) for i in cols]
            if previous is not None:
                worst = max(worst, max(abs(a - b) for a, b in zip(forces, previous)))
            previous = forces
    return worst


def measures(s, run_dir):
    rms = math.sqrt(sum(v * v for v in s["rmse"].values()))
    dmin = s.get("min_interference_distance")
    return {
        "success": s["success"], "failure_time": s.get("failure_time"), "rms_mm": rms * 1000,
        "force": s["avg_cable_force_norm"], "force_step": largest_force_step(run_dir / "log.csv"),
        "min_K": s["min_manipulability"], "dmin": dmin if isinstance(dmin, (int, float)) else None,
        "step_mean": s["controller_time_us"]["mean"], "step_p99": s["controller_time_us"]["p99"],
        "not_ok": s["steps"] - s["step_status"]["ok"],
    }


def row(name, spec, m, error):
    if m is None:
        return f"| {name} | {spec} | error: {error or ''} | | | | | | | |"
    ok = "yes" if m["success"] else "no (t = %.2f s)" % m["failure_time"]
    dmin = "-" if m["dmin"] is None else f"{m['dmin'] * 1000:.1f}"
    return (f"| {name} | {spec} | {ok} | {m['rms_mm']:.3f} | {m['force']:.1f} | {m['force_step']:.1f} | "
            f"{m['min_K']:.4f} | {dmin} | {m['step_mean']:.0f} / {m['step_p99']:.0f} | {m['not_ok']} |")


def draw(results, controllers, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    names = list(dict.fromkeys(n for n, _ in results))
    fig, axes = plt.subplots(2, 1, figsize=(max(8.0, 1.2 * len(names) + 2), 7.5), layout="constrained")
    width = 0.8 / len(controllers)
    for j, spec in enumerate(controllers):
        x = np.arange(len(names)) + (j - (len(controllers) - 1) / 2) * width
        for ax, key in zip(axes, ("rms_mm", "force")):
            values, hatches = [], []
            for n in names:
                m = results.get((n, spec))
                values.append(m[key] if m else np.nan)
                hatches.append("" if m and m["success"] else "//")
            bars = ax.bar(x, values, width, label=spec.replace("computed_torque_", "CT ").replace(":", ", "))
            for b, h in zip(bars, hatches):
                b.set_hatch(h)
    axes[0].set_ylabel("RMS of ||e|| (mm, mrad)")
    axes[0].set_yscale("log")
    axes[1].set_ylabel("mean cable-force norm (N)")
    for ax in axes:
        ax.set_xticks(np.arange(len(names)), names, rotation=25, ha="right", fontsize=8)
    axes[0].legend(fontsize=7, ncol=3)
    axes[0].set_title("tri-space against the computed-torque baselines (hatched: the run failed before its end)")
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cli")
    ap.add_argument("experiments", nargs="*")
    ap.add_argument("--controllers", nargs="+")
    ap.add_argument("--robot", choices=["sim"], help="the hardware-like simulated robot (trispace run --robot sim)")
    ap.add_argument("--set", action="append", default=[], dest="extra")
    ap.add_argument("--out")
    ap.add_argument("--figure")
    a = ap.parse_args()
    controllers = a.controllers or [c for c in DEFAULT_CONTROLLERS if not (a.robot and c == "tri_space_learned")]
    experiments = [pathlib.Path(e).resolve() for e in a.experiments] or default_experiments()
    out = pathlib.Path(a.out or tempfile.mkdtemp(prefix="baselines-"))
    print("| experiment | controller | success | RMS of ||e|| (mm, mrad) | mean ||f|| (N) | largest force step (N) "
          "| min K | min interference distance (mm) | step us mean / p99 | steps not ok |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    results = {}
    for e in experiments:
        name = str(e.relative_to(ROOT / "experiments")) if (ROOT / "experiments") in e.parents else e.name
        for spec in controllers:
            d = out / e.parent.name / e.stem / spec.replace(":", "-")  # table2/x and x apart
            s, run_dir, error = run(a.cli, e, spec, d, a.extra, a.robot)
            m = measures(s, run_dir) if s is not None else None
            if m is not None:
                results[(name, spec)] = m
            print(row(name, spec, m, error), flush=True)
    if a.figure:
        draw(results, controllers, a.figure)
        print(f"\nwrote {a.figure}")
    (out / "results.json").write_text(json.dumps({f"{n} {s}": m for (n, s), m in results.items()}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
