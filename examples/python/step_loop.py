"""A controller driven step by step from a Python loop: the shape of code a lab writes to connect
its own robot. The robot here is a stand-in simulated in Python (forward dynamics, RK4); replace
`SimulatedRobot` by your driver (read the cable lengths and encoders, send the forces).

Each period: read the sensors, estimate q from the cable lengths (forward kinematics, warm
started) and qdot by a backward difference, evaluate the reference, take one controller step
and send its actuation a = [f; tau].

    PYTHONPATH=build/python /usr/bin/python3 examples/python/step_loop.py [--noise 1e-5]
"""
import argparse
import pathlib
import time

import numpy as np

import trispace

ROOT = pathlib.Path(__file__).resolve().parents[2]
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--noise", type=float, default=1e-5, help="cable-length noise (m, standard deviation)")
parser.add_argument("--duration", type=float, default=None, help="seconds (default: the trajectory's)")
args = parser.parse_args()


class SimulatedRobot:
    """A force-controlled cable robot: the actuation is held over each period (zero-order hold)."""

    def __init__(self, model, q0, noise, seed=1):
        self.model, self.q, self.qdot = model, np.array(q0, dtype=float), np.zeros(model.n)
        self.noise, self.rng = noise, np.random.default_rng(seed)

    def read_sensors(self):
        lengths = self.model.evaluate(self.q)["l"] + self.noise * self.rng.standard_normal(self.model.m)
        return lengths, self.q[self.model.active_dofs]

    def send(self, a, Ts, substeps=2):
        h = Ts / substeps
        fd = self.model.forward_dynamics
        for _ in range(substeps):
            q, v = self.q, self.qdot
            k1q, k1v = v, fd(q, v, a)
            k2q, k2v = v + h / 2 * k1v, fd(q + h / 2 * k1q, v + h / 2 * k1v, a)
            k3q, k3v = v + h / 2 * k2v, fd(q + h / 2 * k2q, v + h / 2 * k2v, a)
            k4q, k4v = v + h * k3v, fd(q + h * k3q, v + h * k3v, a)
            self.q = q + h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q)
            self.qdot = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)


experiment = trispace.Experiment.load(ROOT / "experiments" / "bmarm_star_row1.yaml")
model, trajectory = experiment.model, experiment.trajectory
controller = experiment.controller()  # the experiment's gains, theta0 and 100 Hz
Ts = controller.Ts
q0 = np.array([0.18, 0, 0, -0.45])
robot = SimulatedRobot(model, q0, args.noise)

q_est, q_prev = q0.copy(), q0.copy()
duration = args.duration or trajectory.duration
errors, forces, step_us, statuses = [], [], [], {}
start = time.perf_counter()
for k in range(int(round(duration / Ts)) + 1):
    t = k * Ts
    lengths, encoders = robot.read_sensors()
    q_est, fk = model.forward_kinematics(lengths, q_guess=q_est, active=encoders)
    qdot_est = (q_est - q_prev) / Ts if k > 0 else np.zeros(model.n)
    q_prev = q_est
    reference = trajectory.evaluate(t)
    out = controller.step(q_est, qdot_est, reference)
    robot.send(out.a, Ts)
    statuses[out.status] = statuses.get(out.status, 0) + 1
    errors.append(reference[0] - model.evaluate(robot.q)["x"])
    forces.append(np.linalg.norm(out.a[:model.m]))
    step_us.append(out.step_time_us)
wall = time.perf_counter() - start

errors = np.array(errors)
print("{} steps in {:.2f} s of wall time ({:.0f} us a period, of which the C++ step {:.0f} us)".format(
    len(errors), wall, 1e6 * wall / len(errors), np.median(step_us)))
print("steps by status:", statuses)
print("RMSE x {:.3f} mm, z {:.3f} mm; max ||e|| {:.3f} mm; average ||f|| {:.2f} N".format(
    *(1e3 * np.sqrt(np.mean(errors[:, [0, 2]] ** 2, axis=0))), 1e3 * np.linalg.norm(errors, axis=1).max(),
    np.mean(forces)))
