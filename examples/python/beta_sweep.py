"""A parameter sweep over beta (the weight of the avoidance terms) on the BMArm star.

The twisted start of the paper's Table I (rows 2 and 3): without avoidance (beta = 0) the arm
loses manipulability on the way round; with it, it keeps away. Each beta is one run of
experiments/bmarm_star_row3.yaml with `control.beta` overridden; the runs go in parallel from
Python threads (simulate releases the GIL). Writes a figure of RMSE, min K(q) and the average
cable force against beta.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/beta_sweep.py [-o results/python]
"""
import argparse
import concurrent.futures
import os
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import trispace  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("-o", "--output", default="results/python", help="directory for beta_sweep.png")
parser.add_argument("--betas", default="0,0.0003,0.001,0.003,0.01,0.03,0.1", help="comma-separated values")
args = parser.parse_args()

betas = [float(b) for b in args.betas.split(",")]
experiment = ROOT / "experiments" / "bmarm_star_row3.yaml"


def run(beta):
    ex = trispace.Experiment.load(experiment, overrides={"control.beta": beta})
    return ex.simulate()


with concurrent.futures.ThreadPoolExecutor(os.cpu_count()) as pool:
    results = list(pool.map(run, betas))

print("{:>8}  {:>8}  {:>10}  {:>8}  {:>9}".format("beta", "outcome", "RMSE (mm)", "min K", "avg |f|"))
rmse, min_k, force = [], [], []
for beta, r in zip(betas, results):
    m = r.metrics
    rmse.append(1e3 * np.linalg.norm(list(m["rmse"].values())))
    min_k.append(m["min_manipulability"])
    force.append(m["avg_cable_force_norm"])
    outcome = "success" if r.success else "failure"
    print("{:8.4g}  {:>8}  {:10.3f}  {:8.4f}  {:9.2f}".format(beta, outcome, rmse[-1], min_k[-1], force[-1]))

# beta = 0 has no place on a log axis: it is drawn at a tenth of the smallest positive beta.
positive = [b for b in betas if b > 0]
x = [b if b > 0 else min(positive) / 10 for b in betas]
fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
for ax, values, label in zip(axes, [rmse, min_k, force], ["RMSE of x (mm)", "min K(q)", "average ||f|| (N)"]):
    ax.semilogx(x, values, "o-")
    for xi, vi, r in zip(x, values, results):
        if not r.success:
            ax.plot(xi, vi, "rx", markersize=12)
    ax.set_xlabel("beta (beta = 0 at the left)")
    ax.set_ylabel(label)
    ax.grid(True, which="both", alpha=0.3)
axes[0].set_title("BMArm star, twisted start: a red x is a failed run")
fig.tight_layout()
out = pathlib.Path(args.output)
out.mkdir(parents=True, exist_ok=True)
fig.savefig(out / "beta_sweep.png", dpi=120)
print("wrote", out / "beta_sweep.png")
