"""Controller: settings by the experiment file's names, and a step from Python equal to the one
the C++ runner takes."""
import numpy as np
import pytest
from conftest import SOURCE

import trispace

ROW3 = SOURCE / "experiments" / "bmarm_star_row3.yaml"


@pytest.fixture
def model():
    return trispace.Model.load(str(SOURCE / "models" / "bmarm.yaml"))


def test_settings_by_dict_and_keywords_equal_the_experiment_file(model):
    ex = trispace.Experiment.load(str(ROW3), overrides={"sensing.perfect": True, "duration": 0.2})
    settings = {"frequency": 100, "kp": 200, "kd": 28, "alpha": 1e-6, "beta": 0.01,
                "manipulability": {"k1": 10}}
    ours = trispace.Controller(model, settings, joint_limits={"k1": 10, "buffer_fraction": 0.1})
    theirs = ex.controller()
    np.testing.assert_array_equal(ours.theta0, theirs.theta0)
    assert ours.frequency == theirs.frequency == 100
    # Drive both along the start of the star from the same states: identical steps.
    q = np.array([0.18, 0.2, 0, -0.45])
    qdot = np.zeros(4)
    for t in np.arange(0, 0.2, 0.01):
        ref = ex.trajectory.evaluate(t)
        a, b = ours.step(q, qdot, ref), theirs.step(q, qdot, ref)
        assert a.ok and b.ok
        np.testing.assert_array_equal(a.a, b.a)
        np.testing.assert_array_equal(a.qdd, b.qdd)
        qdot = qdot + 0.01 * a.qdd
        q = q + 0.01 * qdot
    assert ours.pd_law.shape == (3,) and ours.tracking_acceleration.shape == (4,)


def test_the_step_satisfies_the_equations_of_motion_and_bounds(model):
    controller = trispace.Controller(model, beta=0.01, manipulability={"k1": 10})
    q = np.array([0.18, 0.2, 0, -0.45])
    qdot = np.array([0.1, -0.2, 0.05, 0.0])
    x0 = model.evaluate(q)["x"]
    out = controller.step(q, qdot, (x0 + [0.01, 0, 0], np.zeros(3), np.zeros(3)))
    assert out.status == "ok"
    t = model.evaluate(q, qdot)
    np.testing.assert_allclose(t["M"] @ out.qdd + t["C"] + t["G"], t["B"] @ out.a, atol=1e-7)
    assert np.all(out.a >= model.a_min - 1e-9) and np.all(out.a <= model.a_max + 1e-9)
    np.testing.assert_allclose(out.x, t["x"], atol=1e-15)
    np.testing.assert_allclose(out.e, x0 + [0.01, 0, 0] - t["x"], atol=1e-15)


def test_reference_alone_is_at_rest(model):
    controller = trispace.Controller(model)
    q = model.q_initial
    x = model.evaluate(q)["x"] + 0.01
    first = controller.step(q, np.zeros(model.n), x)
    controller.reset()
    second = controller.step(q, np.zeros(model.n), (x, np.zeros(3), np.zeros(3)))
    np.testing.assert_array_equal(first.a, second.a)


def test_nan_state_returns_invalid_input_not_an_exception(model):
    controller = trispace.Controller(model)
    q = model.q_initial
    x = model.evaluate(q)["x"]
    good = controller.step(q, np.zeros(4), x)
    bad = controller.step([np.nan, 0, 0, 0], np.zeros(4), x)
    assert bad.status == "invalid_input" and not bad.ok
    assert np.all(np.isfinite(bad.a))
    np.testing.assert_array_equal(bad.a, good.a)  # the last feasible actuation
    inf_theta = controller.step(q, np.zeros(4), x, theta=[0, 0, 0, 0, np.inf, 0])
    assert inf_theta.status == "invalid_input"


def test_bad_arguments_raise(model):
    controller = trispace.Controller(model)
    x = np.zeros(3)
    with pytest.raises(ValueError, match=r"q: expected 4 numbers, got shape \(3,\)"):
        controller.step([0, 0, 0], np.zeros(4), x)
    with pytest.raises(ValueError, match="reference"):
        controller.step(np.zeros(4), np.zeros(4), np.zeros(6))
    with pytest.raises(ValueError, match="theta"):
        controller.step(np.zeros(4), np.zeros(4), x, theta=np.zeros(3))
    with pytest.raises(TypeError, match="qdot"):
        controller.step(np.zeros(4), "fast", x)
    with pytest.raises(TypeError):
        controller.step(np.zeros(4), np.zeros(4), x, Ts="0.01")
    with pytest.raises(ValueError):
        controller.step(np.zeros((2, 2)), np.zeros(4), x)


def test_bad_settings_name_the_key(model):
    with pytest.raises(trispace.ConfigError, match=r"controller settings:\d+:\d+: alfa: unknown key 'alfa'"):
        trispace.Controller(model, alfa=1e-6)
    with pytest.raises(trispace.ConfigError, match="kp"):
        trispace.Controller(model, kp=[1, 2])
    with pytest.raises(trispace.ConfigError, match="alpha"):
        trispace.Controller(model, alpha=-1)
    with pytest.raises(TypeError, match="settings"):
        trispace.Controller(model, "kp: 3")
    with pytest.raises(TypeError, match="kd"):
        trispace.Controller(model, kd=object())
