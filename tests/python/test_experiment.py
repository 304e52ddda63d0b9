"""Experiment.simulate and learn against the CLI's simulate and learn: the same runs, the same
numbers (timings aside)."""
import concurrent.futures
import csv
import json

import numpy as np
import pytest
from conftest import SOURCE, run_cli

import trispace

ROW1 = SOURCE / "experiments" / "bmarm_star_row1.yaml"
ROW3 = SOURCE / "experiments" / "bmarm_star_row3.yaml"
TIMINGS = {"controller_time_us", "wall_time_s"}


def without_timings(summary):
    return {k: v for k, v in summary.items() if k not in TIMINGS}


def test_simulate_metrics_equal_the_cli_summary(tmp_path):
    overrides = {"control.beta": 0.01, "initial_state.q": [0.18, 0.1, 0, -0.45]}
    run_cli("simulate", ROW1, "-q", "-o", tmp_path, "--set", "control.beta=0.01", "--set",
            "initial_state.q=[0.18, 0.1, 0, -0.45]")
    summary = json.loads((tmp_path / "summary.json").read_text())
    result = trispace.Experiment.load(str(ROW1), overrides=overrides).simulate()
    assert result.success and result.failure_reason is None
    assert without_timings(result.metrics) == without_timings(summary)
    # The log is the CLI's log.csv (which has 10 significant digits).
    with open(tmp_path / "log.csv") as f:
        rows = list(csv.DictReader(f))
    log = result.log
    assert len(rows) == len(log["t"]) == summary["steps"]
    np.testing.assert_allclose([float(r["x_x"]) for r in rows], log["x"][:, 0], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose([float(r["f_cable3"]) for r in rows], log["f"][:, 2], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose([float(r["t"]) for r in rows], log["t"], rtol=1e-9, atol=1e-12)
    assert log["a"].shape == (len(rows), 6) and log["q"].shape == (len(rows), 4)
    assert list(log["status"]) == [r["status"] for r in rows]


def test_a_failing_run_says_why():
    ex = trispace.Experiment.load(str(ROW1), overrides=["failure.max_error=0.001", "control.kp=5", "control.kd=2"])
    result = ex.simulate()
    assert not result.success
    assert "error" in result.failure_reason and result.failure_time > 0
    assert result.metrics["success"] is False
    assert len(result.log["t"]) == result.metrics["steps"]


def test_theta_and_seed_change_the_run():
    ex = trispace.Experiment.load(str(ROW1))
    base = ex.simulate()
    assert ex.simulate(seed=ex.seed).metrics["rmse"] == base.metrics["rmse"]
    assert ex.simulate(seed=ex.seed + 1).metrics["rmse"] != base.metrics["rmse"]
    theta = ex.theta0.copy()
    theta[-2] = np.log(1e-4)  # theta0 has ln beta = -inf (beta = 0: no avoidance)
    other = ex.simulate(theta=theta)
    assert other.metrics["theta"][:-1] == pytest.approx(list(theta[:-1]))
    assert other.metrics["theta"][-1] is None  # JSON has no -inf
    assert other.metrics["avg_cable_force_norm"] != base.metrics["avg_cable_force_norm"]


def test_a_trajectory_built_in_python_runs_like_the_file_one():
    ex = trispace.Experiment.load(str(ROW1))
    star = trispace.bmarm_star()
    same = ex.with_trajectory(star).simulate()
    assert without_timings(same.metrics) == without_timings(ex.simulate().metrics)
    with pytest.raises(ValueError, match="dim 6"):
        ex.with_trajectory(trispace.PoseTrajectory(star, [0, 0, 0]))


def test_progress_callback_and_its_exception():
    ex = trispace.Experiment.load(str(ROW1))
    calls = []
    ex.simulate(progress=lambda done, total: calls.append((done, total)))
    assert calls[-1] == (500, 500) and len(calls) > 10
    assert all(a[0] <= b[0] for a, b in zip(calls, calls[1:]))

    def stop(done, total):
        if done > 100:
            raise KeyError("stop here")
    with pytest.raises(KeyError, match="stop here"):
        ex.simulate(progress=stop)
    # The experiment is still usable after an interrupted run.
    assert ex.simulate().success


def test_text_progress_bar(capsys):
    trispace.Experiment.load(str(ROW1), overrides={"duration": 0.5}).simulate(progress=True)
    assert "simulate bmarm_star_row1" in capsys.readouterr().err


def test_runs_in_python_threads_give_the_serial_results():
    ex = trispace.Experiment.load(str(ROW1))
    seeds = [1, 2, 3, 4]
    serial = [ex.simulate(seed=s).metrics["rmse"] for s in seeds]
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        parallel = list(pool.map(lambda s: ex.simulate(seed=s).metrics["rmse"], seeds))
    assert parallel == serial


def test_simulate_writes_the_cli_outputs(tmp_path):
    trispace.Experiment.load(str(ROW1), overrides={"duration": 0.5}).simulate(output=str(tmp_path / "run"))
    assert (tmp_path / "run" / "log.csv").exists()
    assert json.loads((tmp_path / "run" / "summary.json").read_text())["steps"] == 50


def test_learn_equals_the_cli_learn_json(tmp_path):
    sets = ["learning.iterations=2", "duration=2"]
    run_cli("learn", ROW3, "-q", "-j", "2", "-o", tmp_path, *[a for s in sets for a in ("--set", s)])
    expected = json.loads((tmp_path / "learn.json").read_text())
    calls = []
    ours = trispace.Experiment.load(str(ROW3), overrides=sets).learn(
        jobs=2, progress=lambda done, total, info: calls.append(info))
    assert ours.keys() == expected.keys()
    for key in ("theta0", "theta_star", "P0", "P_star", "P_history", "normalisers", "evaluations", "iterations",
                "stop_reason"):
        assert ours[key] == expected[key], key
    for run in ("before", "after"):
        assert without_timings(ours[run]) == without_timings(expected[run]), run
    assert calls and calls[-1]["iterations"] == 2


def test_controller_from_an_experiment_gives_the_run_first_step():
    ex = trispace.Experiment.load(str(ROW1), overrides={"sensing.perfect": True, "duration": 0.1})
    log = ex.simulate().log
    controller = ex.controller()
    model = ex.model
    q0 = np.array([0.18, 0, 0, -0.45])
    out = controller.step(q0, np.zeros(model.n), ex.trajectory.evaluate(0.0))
    np.testing.assert_array_equal(out.qdd, log["qdd"][0])
    np.testing.assert_array_equal(out.a, log["a"][0])


def test_an_exception_in_the_learning_progress_stops_learning():
    ex = trispace.Experiment.load(str(ROW3), overrides=["learning.iterations=3", "duration=0.5"])

    def stop(done, total, info):
        raise RuntimeError("enough at iteration {}".format(info["iteration"]))
    with pytest.raises(RuntimeError, match="enough at iteration"):
        ex.learn(jobs=1, progress=stop)
