"""trispace.identify and the inertial regressor: the same numbers as `trispace identify`, Y pi against
M qdd + C + G, and a located error for a log without load cells."""
import json

import numpy as np
import pytest
from conftest import SOURCE, run_cli

import trispace


def test_regressor_times_parameters_is_the_dynamics():
    model = trispace.Model.load(str(SOURCE / "models" / "bmarm.yaml"))
    rng = np.random.default_rng(5)
    pi = trispace.inertial_parameters(model)
    assert pi.shape == (10 * 2,)
    for _ in range(5):
        q = rng.uniform(model.q_min, model.q_max)
        qdot, qdd = rng.uniform(-2, 2, model.n), rng.uniform(-5, 5, model.n)
        Y = trispace.inertial_regressor(model, q, qdot, qdd)
        terms = model.evaluate(q, qdot)
        expected = terms["M"] @ qdd + terms["C"] + terms["G"]
        assert np.allclose(Y @ pi, expected, rtol=0, atol=1e-11 * (1 + np.linalg.norm(expected)))


def test_identify_matches_the_cli(tmp_path):
    run_cli("run", SOURCE / "experiments" / "calibration" / "bmarm_identification.yaml", "--robot", "sim",
            "-o", tmp_path / "run")
    log = str(tmp_path / "run" / "log.csv")
    run_cli("identify", log, "--model", SOURCE / "models" / "bmarm.yaml", "-o", tmp_path / "cli.yaml",
            "--report", tmp_path / "cli.json")
    cli = json.loads((tmp_path / "cli.json").read_text())
    model = trispace.Model.load(str(SOURCE / "models" / "bmarm.yaml"))
    report = trispace.identify([log], model, output=str(tmp_path / "py.yaml"))
    assert len(report["base_parameters"]) == len(cli["base_parameters"]) >= 2
    for ours, theirs in zip(report["base_parameters"], cli["base_parameters"]):
        assert ours["estimate"] == pytest.approx(theirs["estimate"], rel=1e-9, abs=1e-12)
        assert ours["sigma"] == pytest.approx(theirs["sigma"], rel=1e-9)
    corrected = report["model"]
    assert corrected.n == model.n
    assert trispace.Model.load(str(tmp_path / "py.yaml")).n == model.n
    # The corrected parameters differ from the prior's (the robot's links are 20-30 % off).
    assert not np.allclose(trispace.inertial_parameters(corrected), trispace.inertial_parameters(model))


def test_a_log_without_load_cells_is_a_located_error(tmp_path):
    log = tmp_path / "log.csv"
    run_cli("run", SOURCE / "experiments" / "calibration" / "bmarm_identification.yaml", "--robot", "sim",
            "--set", "duration=0.5", "-o", tmp_path / "run")
    text = (tmp_path / "run" / "log.csv").read_text().replace("tm_cable", "xx_cable")
    log.write_text(text)
    model = trispace.Model.load(str(SOURCE / "models" / "bmarm.yaml"))
    with pytest.raises(trispace.ConfigError, match=r"log\.csv.*no column tm_cable1: identification needs the measured"):
        trispace.identify([str(log)], model)
