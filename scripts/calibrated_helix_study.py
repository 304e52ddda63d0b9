#!/usr/bin/env python3
"""The Section IX helix on the calibrated model (issue 29; docs/reproduction.md, "The helix on the
calibrated model (issue 29)").

The robot is the hardware-like BMArm with winch drives (experiments/hardware/bmarm_helix_drives.yaml,
`--robot sim`): attachment points off by up to 1 mm per coordinate (mismatch seed 7), links 10 %
heavier / lighter, centres of mass 5 mm off, elastic cables, encoders on the drums. The study:

1. Calibration log: one run of the helix itself at theta0 with a motion capture of the tip
   (0.1 mm, every sample; not fused, so the controller is the one of the trials). Its encoders
   read the drums (w, not the stretched cable): calibrated as logged ("raw": the stretch T/k,
   0.5-2 mm here, goes into the fit), and with each reading corrected offline by its load cell,
   lm + tm / k ("compensated": the cable's length, as `calibrate` models it; k the cables' 20 kN/m,
   the load cells' 0.2 N adding 10 um of noise). The robot's own stretch compensation
   (`robot.encoder.stretch_compensation`) cannot be used in the run: with it the controller fights
   the readings and the helix fails at 1.5 s.
   The taut calibration run ("taut_raw", "taut_compensated"): the same helix and motion capture with
   `robot.winch.force_feedforward=true` during the calibration run only (each drive pre-stretches
   its cable by the commanded force over the stiffness, so no cable goes slack); its encoders read
   the drums, short of the cable by the pre-stretch and the stretch, so the compensated log
   (lm + tm / k) is the cable's length. `--taut-duration S` makes that run's helix slower
   (`--set duration=S`). The trials on its calibrated models are run as shipped (plain length
   commands): the pre-stretch is a setting of the calibration run only.
2. `trispace calibrate` on each log, with the motion capture and without it (self-calibration
   from the redundant cables), the sensors' noise and the build tolerance given (docs/calibration.md):
   the recovered attachment coordinates against the robot's truth (trispace.robot_truth_model).
3. Trial sessions at theta0 (the truth_attachments one: models/bmarm.yaml with the robot's true
   attachment points as the controller's model on the same robot), REPEATS trials each (`trispace run FILE --robot sim --trials N`, the
   robot returned to its start between them, each trial its own sensor noise): the controller's
   model as shipped (the noise floor), each calibrated model as the controller's model on the same
   robot (`--set model=CAL --set robot.model=models/bmarm.yaml`), and the controller given the
   robot's attachment points exactly (`robot.mismatch.attachment_offset=0`: what a perfect
   calibration of the attachments reaches, the links' mismatch left).
4. Unless --no-learn: theta learning (PSO 6 x 15, 90 trials, the file's) on the shipped model and
   on the one calibrated from the taut run with mocap, then REPEATS trials at each theta*.

P_E is the session's (the robot's true operational error, ||E||_F over the 1000 steps, m).

  scripts/calibrated_helix_study.py build/apps/trispace/trispace [--out DIR] [--repeats 8] \\
      [--figure docs/calibrated_helix.png] [--no-learn] [--taut-duration S]
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

from helix_trials import EXPERIMENT, ROOT, learned_theta_sets, run_trials

MODEL = os.path.join(ROOT, "models", "bmarm.yaml")
MOCAP = "robot.mocap={noise_std: 0.0001}"
# The sensors' noise and the build tolerance, as calibrate is told them (docs/calibration.md):
# encoders of 10 um with 2 um noise give sqrt(10^2/12 + 2^2) = 3.5 um; U(-1, 1) mm has sd 0.58 mm.
# The compensated readings add the load cells' 0.2 N / 20 kN/m = 10 um: sqrt(3.5^2 + 10^2) = 10.6 um.
CALIBRATE = ["--mocap-std", "1e-4", "--build-tolerance", "5.8e-4"]
LENGTH_STD = {"raw": 3.5e-6, "compensated": 1.06e-5, "taut_raw": 3.5e-6, "taut_compensated": 1.06e-5}
# The calibration run with the cables kept taut: the drive pre-stretches each cable by the commanded
# force over the stiffness (docs/experiment-format.md, `winch.force_feedforward`).
TAUT = "robot.winch.force_feedforward=true"
STIFFNESS = 20000.0  # N/m: the file's robot.cables.stiffness


def compensated_log(raw, out):
    """The log with every length reading corrected by its load cell: lm + tm / k (where both exist)."""
    with open(raw) as f:
        rows = list(csv.reader(f))
    header = rows[0]
    pairs = [(header.index(h), header.index("tm_" + h[3:])) for h in header if h.startswith("lm_")]
    for row in rows[1:]:
        for i, j in pairs:
            lm, tm = float(row[i]), float(row[j])
            if math.isfinite(lm) and math.isfinite(tm):
                row[i] = repr(lm + tm / STIFFNESS)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(rows)
    return out


def tension_range(log):
    """The load cells' readings over a log (N): min, max, and how many read <= 0.5 N (slack, within
    2.5 sigma of the cells' 0.2 N noise)."""
    with open(log) as f:
        rows = list(csv.DictReader(f))
    t = [float(r[k]) for r in rows for k in r if k.startswith("tm_") and r[k] and math.isfinite(float(r[k]))]
    return {"min_N": min(t), "max_N": max(t), "at_most_0.5_N": sum(x <= 0.5 for x in t), "readings": len(t)}


def trispace_module(cli):
    """The Python module beside the CLI's build (BUILD/python)."""
    build = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(cli))))
    sys.path.insert(0, os.path.join(build, "python"))
    import trispace
    return trispace


def check_run(cmd, who):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{who}: {' '.join(cmd)} exited {p.returncode}:\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
    return p.stdout


def calibration_log(cli, out, sets):
    cmd = [cli, "run", EXPERIMENT, "--robot", "sim", "-o", out, "-q"]
    for s in sets:
        cmd += ["--set", s]
    check_run(cmd, "calibrated_helix_study")
    return os.path.join(out, "log.csv"), " ".join(["trispace"] + cmd[1:])


def calibrate(cli, log, out, mocap, length_std):
    model, report = os.path.join(out, "calibrated.yaml"), os.path.join(out, "report.json")
    cmd = [cli, "calibrate", log, "--model", MODEL, "-o", model, "--report", report, "--length-std",
           repr(length_std)] + CALIBRATE
    if not mocap:
        cmd.append("--no-mocap")
    os.makedirs(out, exist_ok=True)
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode == 2:  # refused, naming why (too few redundant readings, say): an outcome to report
        return None, None, p.stderr.strip(), " ".join(["trispace"] + cmd[1:])
    text = check_run(cmd, "calibrated_helix_study")
    with open(report) as f:
        return model, json.load(f), text, " ".join(["trispace"] + cmd[1:])


def recovery(trispace, report, truth):
    """Each attachment coordinate's error against the robot's truth, before (the prior) and after."""
    names = truth.cable_names
    rows = []
    for p in report["parameters"]:
        cable, what = p["name"].split(".", 1)
        if not what.startswith("attachment"):
            continue
        j, axis = what[len("attachment"):].split(".")
        t = float(truth.attachments[names.index(cable)][int(j)]["xyz".index(axis)])
        rows.append({"name": p["name"], "truth": t, "prior_error": p["prior"] - t, "error": p["estimate"] - t,
                     "sigma": p["sigma"], "identifiable": p["identifiable"]})
    offsets = [p["estimate"] for p in report["parameters"] if p["name"].endswith(".length_offset")]
    rms = lambda v: math.sqrt(sum(x * x for x in v) / len(v))
    return {"coordinates": rows,
            "rms_before_mm": 1e3 * rms([r["prior_error"] for r in rows]),
            "rms_after_mm": 1e3 * rms([r["error"] for r in rows]),
            "max_before_mm": 1e3 * max(abs(r["prior_error"]) for r in rows),
            "max_after_mm": 1e3 * max(abs(r["error"]) for r in rows),
            "within_2_sigma": sum(abs(r["error"]) <= 2 * r["sigma"] for r in rows),
            "within_0.1_mm": sum(abs(r["error"]) <= 1e-4 for r in rows),
            "improved": sum(abs(r["error"]) < abs(r["prior_error"]) for r in rows),
            "count": len(rows),
            # The robot's encoders have no homing offset: every estimated offset is an error.
            "length_offsets_mm": [1e3 * o for o in offsets]}


def stats(values):
    n = len(values)
    if n == 0:
        return (float("nan"),) * 4
    mean = sum(values) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else float("nan")
    return mean, sd, min(values), max(values)


def session(cli, out, sets, trials, learn=False):
    rows, cmd = run_trials(cli, out, sets, trials, learn, "calibrated_helix_study")
    ok = [r for r in rows if r["success"] == "1"]
    return {"command": " ".join(["trispace"] + cmd[1:]),
            "P_E": [float(r["P_E"]) for r in ok],
            "P_C": [float(r["P_C"]) for r in ok],
            "max_error": [float(r["max_error_norm"]) for r in ok],
            "max_force": [float(r["max_cable_force"]) for r in ok],
            "failed": len(rows) - len(ok),
            "failed_at_steps": [int(r["steps"]) for r in rows if r["success"] != "1"]}


def truth_model_file(truth, out):
    """models/bmarm.yaml with every attachment point the robot's true one (truth: trispace.robot_truth_model):
    a perfect calibration of the attachments, as the controller's model on the same robot."""
    lines, ci, ai = [], None, 0
    with open(MODEL) as f:
        for line in f.read().split("\n"):
            if line.strip().startswith("- name: cable"):
                ci, ai = truth.cable_names.index(line.split(":", 1)[1].strip()), 0
            if ci is not None and "{link:" in line and "location: [" in line:
                head, rest = line.split("location: [", 1)
                xyz = ", ".join(repr(float(v)) for v in truth.attachments[ci][ai])
                line, ai = f"{head}location: [{xyz}]{rest.split(']', 1)[1]}", ai + 1
            lines.append(line)
    with open(out, "w") as f:
        f.write("\n".join(lines))
    return out


def controller_model(path):
    return [f"model={path}", f"robot.model={MODEL}"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cli")
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "calibrated_helix"))
    ap.add_argument("--repeats", type=int, default=8)
    ap.add_argument("--trials", type=int, default=90, help="trials of each theta learning session")
    ap.add_argument("--no-learn", action="store_true")
    ap.add_argument("--figure")
    ap.add_argument("--taut-duration", type=float,
                    help="duration (s) of the taut calibration run's helix (default: the file's)")
    a = ap.parse_args()
    cli = os.path.abspath(a.cli)
    os.makedirs(a.out, exist_ok=True)
    results = {"calibrations": {}, "sessions": {}}

    models = {}
    raw, cmd = calibration_log(cli, os.path.join(a.out, "log"), [MOCAP])
    logs = {"compensated": compensated_log(raw, os.path.join(a.out, "log_compensated", "log.csv")), "raw": raw}
    log_commands = {"compensated": cmd, "raw": cmd}
    taut_sets = [MOCAP, TAUT] + ([f"duration={a.taut_duration!r}"] if a.taut_duration else [])
    taut_raw, taut_cmd = calibration_log(cli, os.path.join(a.out, "log_taut"), taut_sets)
    logs["taut_compensated"] = compensated_log(taut_raw, os.path.join(a.out, "log_taut_compensated", "log.csv"))
    logs["taut_raw"] = taut_raw
    log_commands.update(taut_compensated=taut_cmd, taut_raw=taut_cmd)
    results["tensions"] = {"helix": tension_range(raw), "taut": tension_range(taut_raw)}
    print(f"load cells: helix {results['tensions']['helix']}, taut {results['tensions']['taut']}", flush=True)
    for name, log in logs.items():
        for mocap in (True, False):
            tag = f"{name}_{'mocap' if mocap else 'self'}"
            model, report, text, ccmd = calibrate(cli, log, os.path.join(a.out, "cal_" + tag), mocap, LENGTH_STD[name])
            if model is None:
                results["calibrations"][tag] = {"command": ccmd, "refused": text}
                print(f"{tag}: refused: {text}", flush=True)
                continue
            models[tag] = model
            results["calibrations"][tag] = {
                "log_command": log_commands[name], "command": ccmd, "output": text,
                "iterations": report["iterations"], "converged": report["converged"],
                "identified": report["identified_dimension"], "held": len(report["held_directions"]),
                "variance_factor": report["variance_factor"], "samples": report["samples"],
                "slack_left_out": report["slack_lengths_left_out"], "report": report}
            print(f"{tag}: {report['iterations']} iterations, converged {report['converged']}, "
                  f"slack left out {report['slack_lengths_left_out']}, "
                  f"identified {report['identified_dimension']}, held {len(report['held_directions'])}, "
                  f"variance factor {report['variance_factor']:.3g}", flush=True)

    # The recovery against the robot's truth, by the Python module (BUILD/python).
    trispace = trispace_module(cli)
    truth = trispace.robot_truth_model(trispace.Experiment.load(EXPERIMENT))
    for tag, c in results["calibrations"].items():
        if "refused" in c:
            continue
        r = c["recovery"] = recovery(trispace, c.pop("report"), truth)
        print(f"{tag}: attachment error rms {r['rms_before_mm']:.3f} -> {r['rms_after_mm']:.3f} mm, max "
              f"{r['max_before_mm']:.3f} -> {r['max_after_mm']:.3f} mm, {r['improved']} of {r['count']} improved, "
              f"{r['within_0.1_mm']} within 0.1 mm, {r['within_2_sigma']} within 2 sigma; offsets (mm) "
              + " ".join(f"{o:.3f}" for o in r["length_offsets_mm"]), flush=True)
    variants = [("floor", []), ("exact_attachments", ["robot.mismatch.attachment_offset=0"]),
                ("truth_attachments", controller_model(truth_model_file(truth, os.path.join(a.out, "truth.yaml"))))]
    variants += [("calibrated_" + tag, controller_model(path)) for tag, path in models.items()]
    for name, sets in variants:
        s = session(cli, os.path.join(a.out, name), sets, a.repeats)
        results["sessions"][name] = s
        m, sd, lo, hi = stats(s["P_E"])
        print(f"{name}: P_E {m:.4f} +- {sd:.4f} ({lo:.4f}-{hi:.4f}), max ||e|| "
              f"{1e3 * min(s['max_error'], default=math.nan):.2f}-{1e3 * max(s['max_error'], default=math.nan):.2f} mm, "
              f"failed {s['failed']} (at steps {s['failed_at_steps']})", flush=True)

    if not a.no_learn:
        # On the model calibrated from the taut run: the one calibrated from the helix itself fails at theta0.
        for name, sets in (("floor", []), ("calibrated_taut_compensated_mocap",
                                           controller_model(models["taut_compensated_mocap"]))):
            learn_dir = os.path.join(a.out, name + "_learn")
            run_trials(cli, learn_dir, sets, a.trials, True, "calibrated_helix_study")
            theta_sets, theta = learned_theta_sets(learn_dir)
            s = session(cli, os.path.join(a.out, name + "_thetastar"), sets + theta_sets, a.repeats)
            s["theta"] = theta
            results["sessions"][name + "_thetastar"] = s
            m, sd, lo, hi = stats(s["P_E"])
            print(f"{name} theta*: P_E {m:.4f} +- {sd:.4f} ({lo:.4f}-{hi:.4f}), max ||e|| "
                  f"{1e3 * min(s['max_error']):.2f}-{1e3 * max(s['max_error']):.2f} mm, failed {s['failed']}",
                  flush=True)

    with open(os.path.join(a.out, "study.json"), "w") as f:
        json.dump(results, f, indent=1)
    if a.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        names = list(results["sessions"])
        fig, ax = plt.subplots(figsize=(9, 4))
        for i, name in enumerate(names):
            pe = results["sessions"][name]["P_E"]
            ax.plot([i] * len(pe), pe, "o", alpha=0.6)
            failed = results["sessions"][name]["failed"]
            if pe:
                ax.plot([i - 0.25, i + 0.25], [stats(pe)[0]] * 2, "k-")
            if failed:
                ax.annotate("all failed" if not pe else f"{failed} failed", (i, 0.05), ha="center", fontsize=8,
                            rotation=90)
        ax.axhline(0.0454, color="gray", ls="--", label="reference learning from mocap, trials 10-14 (0.045)")
        ax.set_xticks(range(len(names)))
        ax.set_xticklabels([n.replace("calibrated_", "cal. ").replace("_", " ") for n in names], rotation=25,
                           ha="right", fontsize=8)
        ax.set_yscale("log")
        ax.set_ylabel("P_E (m), each trial (log scale)")
        ax.set_title(f"Section IX helix on the drives robot, {a.repeats} trials per variant")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(a.figure, dpi=110)


if __name__ == "__main__":
    main()
