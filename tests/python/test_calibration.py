"""trispace.calibrate: the same numbers as `trispace calibrate` on the same log, and a located error
for a log of another robot."""
import json

import pytest
from conftest import SOURCE, run_cli

import trispace

EXPERIMENT = SOURCE / "experiments" / "calibration" / "bmarm_calibration.yaml"
MODEL = SOURCE / "models" / "bmarm.yaml"


def test_calibrate_matches_the_cli(tmp_path):
    # 2 s of the docs' worked example (the robot's attachments 1 mm off), both ways with the
    # same options; a small sample count keeps it quick.
    run_cli("run", EXPERIMENT, "--robot", "sim", "--set", "duration=2", "--set",
            "robot.mismatch.attachment_offset=0.001", "-o", tmp_path / "run")
    log = str(tmp_path / "run" / "log.csv")
    run_cli("calibrate", log, "--model", MODEL, "-o", tmp_path / "cli.yaml", "--report", tmp_path / "cli.json",
            "--max-samples", "100", "--length-std", "3.5e-6", "--mocap-std", "1e-4")
    cli = json.loads((tmp_path / "cli.json").read_text())
    model = trispace.Model.load(str(MODEL))
    report = trispace.calibrate([log], model, output=str(tmp_path / "py.yaml"), max_samples=100, length_std=3.5e-6,
                                mocap_std=1e-4)
    assert report["model"].m == model.m
    assert trispace.Model.load(str(tmp_path / "py.yaml")).m == model.m
    assert (tmp_path / "py.yaml").read_text() == (tmp_path / "cli.yaml").read_text()
    ours = {p["name"]: p for p in report["parameters"]}
    theirs = {p["name"]: p for p in cli["parameters"]}
    assert ours.keys() == theirs.keys() and len(ours) > 20
    moved = 0
    for name, p in theirs.items():
        assert ours[name]["estimate"] == pytest.approx(p["estimate"], rel=1e-12, abs=1e-15), name
        assert ours[name]["sigma"] == pytest.approx(p["sigma"], rel=1e-9), name
        moved += abs(p["estimate"] - p["prior"]) > 1e-5
    # The attachments are 1 mm off: the calibration moves parameters, not none.
    assert moved >= 6


def test_a_log_of_another_robot_is_a_located_error(tmp_path):
    run_cli("simulate", SOURCE / "experiments" / "bmarm_star_row1.yaml", "--set", "duration=0.2", "-o", tmp_path / "run")
    spider = trispace.Model.load(str(SOURCE / "models" / "spiderarm.yaml"))
    with pytest.raises(trispace.ConfigError, match=r"log\.csv"):
        trispace.calibrate([str(tmp_path / "run" / "log.csv")], spider)
