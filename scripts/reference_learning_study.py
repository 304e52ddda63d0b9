#!/usr/bin/env python3
"""Reference learning on the Section IX helix (issue 26; docs/reproduction.md, "Reference learning
(issue 26)").

On the hardware-like BMArm with winch drives (experiments/hardware/bmarm_helix_drives.yaml,
`--robot sim`), each variant is one trial session (`trispace run FILE --robot sim --trials N`):
  floor           REPEATS trials at theta0 without reference learning: the noise floor of P_E
  ilc_estimate    TRIALS trials learning the reference from the estimate's pose (winch encoders)
  floor_mocap     as floor, with a motion capture on the robot (not fused: the controller is the same)
  ilc_mocap       TRIALS trials learning from the motion capture
  ilc_theta       TRIALS trials, reference learning (estimate) with theta learning (--learn, PSO)
  ilc_mocap_theta the same learning from the motion capture
P_E is the session's (the true operational error on the simulated robot, eq 40), never what was
learned from; learn.json also has the learned error's ||E||_F per trial.

  scripts/reference_learning_study.py build/apps/trispace/trispace [--out DIR] [--figure docs/reference_learning.png]
"""
import argparse
import json
import math
import os

from helix_trials import run_trials

GAIN = 0.5
LEAD = 4
CUTOFF = 2.0
MOCAP = "robot.mocap={noise_std: 0.0002, rate: 100, latency: 0.005}"


def reference(error):
    return f"learning.reference={{gain: {GAIN}, lead: {LEAD}, q_cutoff_hz: {CUTOFF}, error: {error}}}"


def variants(repeats, trials):
    yield "floor", repeats, False, []
    yield "ilc_estimate", trials, False, [reference("estimate")]
    yield "floor_mocap", repeats, False, [MOCAP]
    yield "ilc_mocap", trials, False, [MOCAP, reference("mocap")]
    yield "ilc_theta", trials, True, ["learning.particles=3", reference("estimate")]
    yield "ilc_mocap_theta", trials, True, ["learning.particles=3", MOCAP, reference("mocap")]


def run(cli, out, sets, trials, learn):
    rows, cmd = run_trials(cli, out, sets, trials, learn, "reference_learning_study")
    with open(os.path.join(out, "learn.json")) as f:
        session = json.load(f)
    return rows, session, " ".join(cmd[1:])


def stats(values):
    n = len(values)
    mean = sum(values) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else float("nan")
    return mean, sd, min(values), max(values)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cli")
    ap.add_argument("--out", default="results/reference_learning")
    ap.add_argument("--repeats", type=int, default=8)
    ap.add_argument("--trials", type=int, default=15)
    ap.add_argument("--only", nargs="*", help="variants to run (default: all)")
    ap.add_argument("--figure")
    a = ap.parse_args()
    results = {}
    for name, n, learn, sets in variants(a.repeats, a.trials):
        if a.only and name not in a.only:
            continue
        out = os.path.join(a.out, name)
        os.makedirs(out, exist_ok=True)
        rows, session, cmd = run(a.cli, out, sets, n, learn)
        pe = [float(r["P_E"]) if r["success"] == "1" else float("nan") for r in rows]
        ref = session.get("reference_learning", {})
        results[name] = {"command": "trispace " + cmd, "P_E": pe,
                         "max_error": [float(r["max_error_norm"]) for r in rows],
                         "max_force": [float(r["max_cable_force"]) for r in rows],
                         "min_force": [float(r["min_cable_force"]) for r in rows],
                         "failed": sum(1 for r in rows if r["success"] != "1"),
                         "learned_P_E": ref.get("learned_P_E"), "contraction": ref.get("contraction"),
                         "monotonic": ref.get("monotonic")}
        print(f"{name}: P_E " + " ".join(f"{v:.4f}" for v in pe), flush=True)
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump(results, f, indent=1)
    floor = results.get("floor")
    for name, r in results.items():
        ok = [v for v in r["P_E"] if v == v]
        if not ok:
            continue
        line = f"{name:16s} P_E first {ok[0]:.4f} last {ok[-1]:.4f} min {min(ok):.4f}"
        base = results.get("floor_mocap" if "mocap" in name else "floor")
        if base and name != "floor" and name != "floor_mocap":
            m, sd, lo, hi = stats([v for v in base["P_E"] if v == v])
            line += f"; floor mean {m:.4f} sd {sd:.5f}; last vs floor mean {100 * (1 - ok[-1] / m):.1f} % ({(m - ok[-1]) / sd:.0f} sd)"
        line += f"; max |e| last {1e3 * r['max_error'][-1]:.2f} mm; forces [{min(r['min_force']):.1f}, {max(r['max_force']):.1f}] N"
        if r["contraction"]:
            c = [v for v in r["contraction"] if v is not None]
            if c:
                line += f"; contraction {min(c):.2f}-{max(c):.2f}"
        print(line)
    if a.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7.5, 4.5))
        styles = {"ilc_estimate": ("C0", "learning from the estimate (winch encoders)"),
                  "ilc_mocap": ("C1", "learning from the motion capture"),
                  "ilc_theta": ("C2", "from the estimate, with theta learning (PSO 3 particles)"),
                  "ilc_mocap_theta": ("C3", "from the motion capture, with theta learning")}
        for base, colour in (("floor", "0.5"), ("floor_mocap", "0.75")):
            if base in results:
                m, sd, lo, hi = stats([v for v in results[base]["P_E"] if v == v])
                ax.axhspan(lo, hi, color=colour, alpha=0.35, lw=0)
        if "floor" in results:
            m = stats([v for v in results["floor"]["P_E"] if v == v])[0]
            ax.axhline(m * 0.36, color="k", ls="--", lw=1, label="64 % below the theta0 mean (the paper's reduction)")
        for name, (colour, label) in styles.items():
            if name in results:
                ax.plot(range(len(results[name]["P_E"])), results[name]["P_E"], "o-", color=colour, label=label, ms=4)
        ax.set_xlabel("trial")
        ax.set_ylabel("P_E (true error, ||E||_F, m)")
        ax.set_title("Reference learning on the Section IX helix (drives robot); grey: theta0 repeats' range")
        ax.title.set_fontsize(9)
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(a.figure, dpi=120)
        print("wrote", a.figure)


if __name__ == "__main__":
    main()
