"""One trial session of the Section IX helix on the drives robot (`trispace run ... --robot sim
--trials N [--learn]`), for the study scripts (mismatch_study.py, reference_learning_study.py)."""
import csv
import json
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXPERIMENT = os.path.join(ROOT, "experiments", "hardware", "bmarm_helix_drives.yaml")


def run_trials(cli, out, sets, trials, learn, who):
    """Runs the session into `out` with the `--set` overrides `sets`; returns (trials.csv's rows,
    the command line). Exit code 3 (a trial failed: an outcome the studies report) is accepted;
    any other failure stops the study (`who` names it) with the run's output."""
    cmd = [cli, "run", EXPERIMENT, "--robot", "sim", "--trials", str(trials), "-o", out, "-q"]
    if learn:
        cmd.append("--learn")
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode not in (0, 3):
        sys.exit(f"{who}: {' '.join(cmd)} exited {p.returncode}:\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
    with open(os.path.join(out, "trials.csv")) as f:
        return list(csv.DictReader(f)), cmd


def learned_theta_sets(session_dir):
    """The `--set` overrides that run theta* of a learning session (its learn.json's "after"
    theta = [d_1..d_n, ln alpha, ln beta]), and theta* itself."""
    with open(os.path.join(session_dir, "learn.json")) as f:
        theta = json.load(f)["after"]["theta"]
    n = len(theta) - 2
    return [f"control.d=[{','.join(repr(x) for x in theta[:n])}]",
            f"control.alpha={math.exp(theta[n])!r}", f"control.beta={math.exp(theta[n + 1])!r}"], theta
