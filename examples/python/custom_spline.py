"""A custom trajectory built in Python and run: a figure of eight through waypoints for the BMArm
tip, as a quintic spline, tracked with the settings of the paper's Table I row 1.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/custom_spline.py [-o results/python]
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import trispace  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("-o", "--output", default="results/python", help="directory for custom_spline.png")
args = parser.parse_args()

experiment = trispace.Experiment.load(ROOT / "experiments" / "bmarm_star_row1.yaml")
model = experiment.model

# Start where the arm's tip is at the experiment's initial state, so the run starts on the path.
start = model.evaluate([0.18, 0, 0, -0.45])["x"]
phase = np.linspace(0, 2 * np.pi, 13)
points = start + 0.05 * np.column_stack([np.sin(phase), np.zeros_like(phase), np.sin(phase) * np.cos(phase)])
# Velocities from the path's derivative (rest at both ends), 6 s in all.
times = np.linspace(0, 6, len(phase))
rate = 2 * np.pi / times[-1]
velocities = 0.05 * rate * np.column_stack([np.cos(phase), np.zeros_like(phase), np.cos(2 * phase)])
velocities[0] = velocities[-1] = 0
spline = trispace.QuinticSpline(times, points, velocities)

result = experiment.with_trajectory(spline).simulate()
m = result.metrics
print("figure of eight: {}, RMSE x {:.3g} mm, z {:.3g} mm, average ||f|| {:.2f} N, min K {:.4f}".format(
    "success" if result.success else "FAILURE: " + result.failure_reason, 1e3 * m["rmse"]["x"],
    1e3 * m["rmse"]["z"], m["avg_cable_force_norm"], m["min_manipulability"]))

log = result.log
fig, (path, err) = plt.subplots(1, 2, figsize=(10, 4))
path.plot(log["x_d"][:, 0], log["x_d"][:, 2], "k--", label="reference")
path.plot(log["x"][:, 0], log["x"][:, 2], label="tip")
path.plot(points[:, 0], points[:, 2], "o", label="waypoints")
path.set_xlabel("x (m)")
path.set_ylabel("z (m)")
path.axis("equal")
path.legend()
err.plot(log["t"], 1e3 * np.linalg.norm(log["e"], axis=1))
err.set_xlabel("t (s)")
err.set_ylabel("||e|| (mm)")
fig.tight_layout()
out = pathlib.Path(args.output)
out.mkdir(parents=True, exist_ok=True)
fig.savefig(out / "custom_spline.png", dpi=120)
print("wrote", out / "custom_spline.png")
