"""The Python overhead of Controller.step: wall time of one call from Python against the C++
step's own time (StepOutput.step_time_us, measured inside ReactiveController::step, the number
bench_controller's BMArm_star_row3 reports).

The states and references are those of a whole run of the experiment (from its log), replayed in
order so the warm start behaves as in a run. Each pass replays all steps; the medians over
passes are printed.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python_step.py [experiment ...]
"""
import pathlib
import statistics
import sys
import time

import numpy as np

import trispace

ROOT = pathlib.Path(__file__).resolve().parents[1]
names = sys.argv[1:] or ["bmarm_star_row3", "spiderarm_rose", "fastkit_star"]
PASSES = 5

print("{:<18} {:>6} {:>12} {:>12} {:>12} {:>12}".format("experiment", "steps", "python us", "C++ us",
                                                        "overhead us", "lists us"))
for name in names:
    ex = trispace.Experiment.load(ROOT / "experiments" / (name + ".yaml"))
    log = ex.simulate().log
    # Rows as contiguous float64 arrays: what a lab's loop holds.
    q = [np.ascontiguousarray(r) for r in log["q_est"]]
    qdot = [np.ascontiguousarray(r) for r in log["qdot"]]
    refs = [ex.trajectory.evaluate(t) for t in log["t"]]
    controller = ex.controller()
    step = controller.step
    per_call, cpp, lists = [], [], []
    for _ in range(PASSES):
        controller.reset()
        calls, inside = [], []
        for k in range(len(q)):
            t0 = time.perf_counter_ns()
            out = step(q[k], qdot[k], refs[k])
            calls.append((time.perf_counter_ns() - t0) / 1e3)
            inside.append(out.step_time_us)
        per_call.append(statistics.median(calls))
        cpp.append(statistics.median(inside))
        # The same with Python lists (converted on every call).
        controller.reset()
        ql, qdl = [r.tolist() for r in q], [r.tolist() for r in qdot]
        refl = [tuple(v.tolist() for v in r) for r in refs]
        calls = []
        for k in range(len(q)):
            t0 = time.perf_counter_ns()
            step(ql[k], qdl[k], refl[k])
            calls.append((time.perf_counter_ns() - t0) / 1e3)
        lists.append(statistics.median(calls))
    p, c, l_ = statistics.median(per_call), statistics.median(cpp), statistics.median(lists)
    print("{:<18} {:>6} {:>12.2f} {:>12.2f} {:>12.2f} {:>12.2f}".format(name, len(q), p, c, p - c, l_))
