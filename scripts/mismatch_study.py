#!/usr/bin/env python3
"""What learning theta can and cannot recover, over model mismatch (issue 26; docs/reproduction.md,
"What learning recovers over model mismatch").

On the hardware-like BMArm with winch drives (experiments/hardware/bmarm_helix_drives.yaml), the
robot's mismatch is set to none, then swept one effect at a time: mass and inertia (links scaled
1 + s and 1 - s), attachment errors (each coordinate within +-a), routing friction (Coulomb c at
the drums). Per cell:
  - a learning session on the robot: `trispace run FILE --robot sim --trials 90 --learn` (PSO 6 x 15,
    as the paper), giving theta*;
  - the noise floor: REPEATS trials at theta0 and REPEATS at theta*, the robot returned to its start
    between them (`--trials REPEATS`, no learning), each drawing its own sensor noise.
P is the paper's normalised performance (eq 43, weights 1) against the cell's own theta0 mean:
P = P_E / mean P_E(theta0) + P_C / mean P_C(theta0) + P_D / mean P_D(theta0), so mean P(theta0) = 3
(a term that is 0 at theta0, P_D when no avoidance acts, is left out: then 2).
The gain 1 - mean P(theta*) / mean P(theta0) is set beside the spread of P over the theta0 repeats.

  scripts/mismatch_study.py build/apps/trispace/trispace [--out results/mismatch_study] [--figure docs/mismatch.png]
"""
import argparse
import csv
import math
import os

from helix_trials import ROOT, learned_theta_sets, run_trials

NONE = ["robot.mismatch.mass_scale=[1,1]", "robot.mismatch.inertia_scale=[1,1]",
        "robot.mismatch.com_offset=[0,0,0]", "robot.mismatch.attachment_offset=0",
        "robot.friction.coulomb=0", "robot.friction.viscous=0"]


def cells():
    yield "none", "none", 0.0, []
    for s in (0.1, 0.2, 0.3):
        yield "mass and inertia", f"+-{s * 100:.0f} %", s, [
            f"robot.mismatch.mass_scale=[{1 + s},{1 - s}]", f"robot.mismatch.inertia_scale=[{1 + s},{1 - s}]"]
    for a in (0.001, 0.002, 0.003):
        yield "attachments", f"+-{a * 1e3:.0f} mm", a, [f"robot.mismatch.attachment_offset={a}"]
    for c in (1.0, 2.0, 3.0):
        yield "friction", f"{c:.0f} N", c, [f"robot.friction.coulomb={c}"]


def run(cli, out, sets, trials, learn):
    return run_trials(cli, out, sets, trials, learn, "mismatch_study")[0]


def mean_sd(v):
    m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else 0.0
    return m, sd


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("cli")
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "mismatch_study"))
    ap.add_argument("--repeats", type=int, default=10)
    ap.add_argument("--trials", type=int, default=90)
    ap.add_argument("--figure")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for effect, label, level, sets in cells():
        tag = f"{effect.split()[0]}_{level:g}"
        base = NONE + sets
        session = run(a.cli, os.path.join(a.out, tag + "_learn"), base, a.trials, True)
        theta_sets, theta = learned_theta_sets(os.path.join(a.out, tag + "_learn"))
        r0 = run(a.cli, os.path.join(a.out, tag + "_theta0"), base, a.repeats, False)
        r1 = run(a.cli, os.path.join(a.out, tag + "_thetastar"), base + theta_sets, a.repeats, False)
        ref = {k: mean_sd([float(t[k]) for t in r0])[0] for k in ("P_E", "P_C", "P_D")}
        # A term that is 0 at theta0 (P_D without avoidance activity) is left out, as it cannot be normalised.
        P = lambda t: sum(float(t[k]) / ref[k] for k in ref if ref[k] > 0)
        p0, sd0 = mean_sd([P(t) for t in r0])
        p1, sd1 = mean_sd([P(t) for t in r1])
        e0, esd0 = mean_sd([float(t["P_E"]) for t in r0])
        e1, esd1 = mean_sd([float(t["P_E"]) for t in r1])
        row = dict(effect=effect, level=label, value=level,
                   session_trials=len(session), session_failed=sum(t["success"] != "1" for t in session),
                   P0=p0, P0_sd=sd0, Pstar=p1, Pstar_sd=sd1, gain=1 - p1 / p0,
                   PE0=e0, PE0_sd=esd0, PEstar=e1, PEstar_sd=esd1,
                   failed0=sum(t["success"] != "1" for t in r0), failedstar=sum(t["success"] != "1" for t in r1),
                   theta=" ".join(f"{x:.4g}" for x in theta))
        rows.append(row)
        print(f"{effect:16s} {label:8s} P0 {p0:.4f} +- {sd0:.4f}  P* {p1:.4f} +- {sd1:.4f}  gain {100 * row['gain']:.2f} %  "
              f"P_E {e0:.4f} -> {e1:.4f}  failed {row['failed0']}/{row['failedstar']} (session {row['session_failed']})",
              flush=True)
    with open(os.path.join(a.out, "mismatch_study.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    if a.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 3, figsize=(11, 3.4), sharey=True)
        none = rows[0]
        for ax, (effect, unit, scale) in zip(axes, [("mass and inertia", "mismatch (%)", 100),
                                                    ("attachments", "attachment error (mm)", 1e3),
                                                    ("friction", "Coulomb friction (N)", 1)]):
            rs = [none] + [r for r in rows if r["effect"] == effect]
            x = [r["value"] * scale for r in rs]
            ax.errorbar(x, [r["P0"] for r in rs], yerr=[2 * r["P0_sd"] for r in rs], marker="o", capsize=3, label="theta0")
            ax.errorbar(x, [r["Pstar"] for r in rs], yerr=[2 * r["Pstar_sd"] for r in rs], marker="s", capsize=3,
                        label="theta* (learned on the robot)")
            ax.set_xlabel(unit)
            ax.set_title(effect)
            ax.grid(alpha=0.3)
        axes[0].set_ylabel("P (per cell, normalised at theta0), +-2 sd")
        axes[0].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(a.figure, dpi=110)
        print("wrote", a.figure)


if __name__ == "__main__":
    main()
