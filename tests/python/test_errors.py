"""Errors: the CLI's located messages as Python exceptions, and no crash from any argument."""
import numpy as np
import pytest
from conftest import SOURCE, cli_error, run_cli

import trispace

BMARM = SOURCE / "models" / "bmarm.yaml"
ROW1 = SOURCE / "experiments" / "bmarm_star_row1.yaml"


def test_exception_classes_are_value_errors():
    assert issubclass(trispace.ModelError, trispace.Error)
    assert issubclass(trispace.ConfigError, trispace.Error)
    assert issubclass(trispace.Error, ValueError)


def test_missing_files_raise_file_not_found_with_the_cli_message(tmp_path):
    missing = tmp_path / "nothing.yaml"
    with pytest.raises(FileNotFoundError) as e:
        trispace.Model.load(str(missing))
    assert str(e.value) == cli_error("inspect", missing)
    with pytest.raises(FileNotFoundError) as e:
        trispace.Experiment.load(str(missing))
    assert str(e.value) == cli_error("simulate", missing)


def test_a_bad_model_file_gives_the_cli_message(tmp_path):
    text = BMARM.read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("mass:", "mas:", 1))
    with pytest.raises(trispace.ModelError) as e:
        trispace.Model.load(str(bad))
    assert str(e.value) == cli_error("inspect", bad)
    assert str(bad) in str(e.value) and "mas" in str(e.value)


def test_a_bad_experiment_and_a_bad_override_give_the_cli_messages(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(ROW1.read_text().replace("../models/bmarm.yaml", str(BMARM)).replace("kd: 28", "kd: -28"))
    with pytest.raises(trispace.ConfigError) as e:
        trispace.Experiment.load(str(bad))
    assert str(e.value) == cli_error("simulate", bad)
    assert ":" in str(e.value) and "kd" in str(e.value)
    with pytest.raises(trispace.ConfigError) as e:
        trispace.Experiment.load(str(ROW1), overrides={"control.betta": 0.1})
    assert str(e.value) == cli_error("simulate", ROW1, "--set", "control.betta=0.1")
    with pytest.raises(trispace.ConfigError) as e:
        trispace.Experiment.load(str(ROW1), overrides=["control.beta=[1, 2"])
    assert str(e.value) == cli_error("simulate", ROW1, "--set", "control.beta=[1, 2")


def test_a_bad_caspr_option_gives_the_cli_message():
    from conftest import caspr_model
    path = caspr_model("BMArm")
    with pytest.raises(trispace.ModelError) as e:
        trispace.Model.load(str(path), cable_set="no_such_set")
    assert str(e.value) == cli_error("inspect", path, "--cable-set", "no_such_set")


@pytest.mark.parametrize("call", [
    lambda m: m.evaluate([0.1, 0.2]),
    lambda m: m.evaluate(np.zeros((4, 1))),
    lambda m: m.evaluate(np.zeros(4), np.zeros(5)),
    lambda m: m.evaluate([np.nan, 0, 0, 0]),
    lambda m: m.evaluate([0, np.inf, 0, 0]),
    lambda m: m.evaluate([None, 0, 0, 0]),  # numpy reads None as NaN
    lambda m: m.forward_dynamics(np.zeros(4), np.zeros(4), np.zeros(3)),
    lambda m: m.inverse_dynamics(np.zeros(4), np.zeros(4), [np.nan] * 4),
    lambda m: m.forward_kinematics(np.zeros(2)),
    lambda m: m.forward_kinematics(np.ones(8), max_iterations=0),
])
def test_wrong_shapes_and_non_finite_numbers_raise_value_error(call):
    with pytest.raises(ValueError):
        call(trispace.Model.load(str(BMARM)))


@pytest.mark.parametrize("call", [
    lambda m: m.evaluate("0.1,0.2,0,0"),
    lambda m: m.evaluate({"q": 1}),
    lambda m: m.evaluate(np.array(["a", "b", "c", "d"])),
    lambda m: m.evaluate(np.zeros(4, dtype=complex)),
    lambda m: m.forward_dynamics(np.zeros(4), np.zeros(4), object()),
    lambda m: trispace.Controller(None),
    lambda m: trispace.Model.load(42),
    lambda m: trispace.Experiment.load(str(ROW1), overrides="control.beta=1"),
    lambda m: trispace.Experiment.load(str(ROW1), overrides={"control.beta": object()}),
    lambda m: trispace.Experiment.load(str(ROW1)).simulate(progress="yes"),
    lambda m: trispace.Experiment.load(str(ROW1)).simulate(seed="one"),
])
def test_wrong_types_raise_type_error(call):
    with pytest.raises(TypeError):
        call(trispace.Model.load(str(BMARM)))


def test_other_bad_run_arguments():
    ex = trispace.Experiment.load(str(ROW1))
    with pytest.raises(ValueError, match="theta"):
        ex.simulate(theta=[1, 2])
    with pytest.raises(ValueError, match="seed"):
        ex.simulate(seed=-1)
    with pytest.raises(ValueError, match="jobs"):
        ex.learn(jobs=0)


def exported_bmarm_urdf(tmp_path):
    urdf = tmp_path / "bmarm.urdf"
    run_cli("export-urdf", BMARM, "-o", urdf)
    return urdf, tmp_path / "bmarm.cables.yaml"


@pytest.mark.skipif(not trispace.urdf_reader_available(), reason="this trispace was built without liburdfdom")
def test_a_bad_urdf_or_sidecar_gives_the_cli_message(tmp_path):
    urdf, sidecar = exported_bmarm_urdf(tmp_path)
    good_urdf, good_sidecar = urdf.read_text(), sidecar.read_text()

    sidecar.write_text(good_sidecar.replace("link: upper_arm", "link: upperarm", 1))
    with pytest.raises(trispace.ModelError) as e:
        trispace.Model.load(str(urdf))
    assert str(e.value) == cli_error("convert", "urdf", urdf, "--cables", sidecar)
    assert str(e.value).startswith(str(sidecar) + ":") and "attachment on link 'upperarm'" in str(e.value)

    sidecar.write_text(good_sidecar)
    urdf.write_text(good_urdf.replace('<child link="lower_arm"/>', '<child link="forearm"/>'))
    with pytest.raises(trispace.ModelError) as e:
        trispace.Model.load(str(urdf), cables=str(sidecar))
    assert str(e.value) == cli_error("convert", "urdf", urdf, "--cables", sidecar)
    line = next(k for k, text in enumerate(good_urdf.splitlines(), 1) if '<child link="lower_arm"/>' in text)
    assert str(e.value).startswith("{}:{}: joint '".format(urdf, line)) and "'forearm'" in str(e.value)


@pytest.mark.skipif(not trispace.urdf_reader_available(), reason="this trispace was built without liburdfdom")
def test_a_missing_urdf_or_sidecar_raises_file_not_found(tmp_path):
    urdf, sidecar = exported_bmarm_urdf(tmp_path)
    sidecar.unlink()
    with pytest.raises(FileNotFoundError) as e:
        trispace.Model.load(str(urdf))  # the default sidecar, named in the message
    assert str(e.value) == cli_error("convert", "urdf", urdf, "--cables", sidecar)
    assert str(sidecar) in str(e.value) and "sidecar" in str(e.value)
    with pytest.raises(FileNotFoundError) as e:
        trispace.Model.load(str(tmp_path / "nothing.urdf"), cables=str(sidecar))
    assert "nothing.urdf: no such file or directory" in str(e.value)


def test_cables_belong_to_a_urdf():
    with pytest.raises(ValueError, match="cables: a cable sidecar goes with a URDF"):
        trispace.Model.load(str(BMARM), cables="bmarm.cables.yaml")


@pytest.mark.skipif(trispace.urdf_reader_available(), reason="this trispace reads URDF")
def test_without_liburdfdom_a_urdf_load_says_so(tmp_path):
    urdf, sidecar = exported_bmarm_urdf(tmp_path)
    with pytest.raises(trispace.ModelError, match="built without liburdfdom"):
        trispace.Model.load(str(urdf))
    sidecar.unlink()  # still that error, not FileNotFoundError: the file is not what is wrong
    with pytest.raises(trispace.ModelError, match="built without liburdfdom"):
        trispace.Model.load(str(urdf))
