#!/usr/bin/env python3
"""The tri-space controller beside the computed-torque baselines on shipped experiments.

    scripts/compare_baselines.py CLI [EXPERIMENT ...] [--controllers SPEC ...] [--out DIR] [--set K=V ...]

Each experiment is run with `trispace simulate EXP --set control.type=...` once per controller
spec (`tri_space`, or `TYPE:DISTRIBUTION` such as `computed_torque_joint:min_2_norm`), and one
markdown table row per run is printed from its summary.json: success (or the failure time),
the RMS of the error norm ||e|| (from the per-row RMSEs; m and rad mixed as in x), the mean cable-force norm, the
smallest manipulability, the mean and p99 controller step time, and the steps whose controller
status was not ok. Without experiments: the Table I and Table II ones (experiments/*.yaml but
the neck, and experiments/table2/).
"""
import argparse
import json
import math
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_CONTROLLERS = [
    "tri_space",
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


def run(cli, experiment, spec, out, extra):
    kind, _, distribution = spec.partition(":")
    args = [cli, "simulate", str(experiment), "-o", str(out), "-q", "--set", f"control.type={kind}"]
    if distribution:
        args += ["--set", f"control.computed_torque={{distribution: {distribution}}}"]
    for s in extra:
        args += ["--set", s]
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0 or not (out / "summary.json").exists():
        return None, p.stderr.strip().splitlines()[-1:] or ["exit %d" % p.returncode]
    return json.loads((out / "summary.json").read_text()), None


def row(name, spec, s, error):
    if s is None:
        return f"| {name} | {spec} | error: {error[0] if error else ''} | | | | | |"
    rms = math.sqrt(sum(v * v for v in s["rmse"].values()))
    ok = "yes" if s["success"] else "no (t = %.2f s)" % s["failure_time"]
    bad = s["steps"] - s["step_status"]["ok"]
    t = s["controller_time_us"]
    return (f"| {name} | {spec} | {ok} | {rms * 1000:.3f} | {s['avg_cable_force_norm']:.1f} | "
            f"{s['min_manipulability']:.4f} | {t['mean']:.0f} / {t['p99']:.0f} | {bad} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cli")
    ap.add_argument("experiments", nargs="*")
    ap.add_argument("--controllers", nargs="+", default=DEFAULT_CONTROLLERS)
    ap.add_argument("--set", action="append", default=[], dest="extra")
    ap.add_argument("--out")
    a = ap.parse_args()
    experiments = [pathlib.Path(e) for e in a.experiments] or default_experiments()
    out = pathlib.Path(a.out or tempfile.mkdtemp(prefix="baselines-"))
    print("| experiment | controller | success | RMS of ||e|| (mm, mrad) | mean ||f|| (N) | min K | step us mean / p99 | steps not ok |")
    print("|---|---|---|---|---|---|---|---|")
    for e in experiments:
        for spec in a.controllers:
            d = out / e.parent.name / e.stem / spec.replace(":", "-")  # table2/x and x apart
            s, error = run(a.cli, e, spec, d, a.extra)
            print(row(e.relative_to(ROOT) if e.is_absolute() and ROOT in e.parents else e, spec, s, error), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
