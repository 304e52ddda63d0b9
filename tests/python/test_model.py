"""Model.load, evaluate, dynamics and forward kinematics against the CLI and independent checks."""
import numpy as np
import pytest
from conftest import SOURCE, caspr_model, cli_json, run_cli

import trispace

MODELS = ["bmarm.yaml", "spiderarm.yaml", "fastkit_planar.yaml"]
INSPECT_KEYS = {"l": "cable_lengths", "L": "L", "x": "x", "J": "J", "Jdot_qdot": "Jdot_qdot", "M": "M", "C": "C",
                "G": "G", "B": "B", "q": "q", "qdot": "qdot"}


def state(model, seed):
    rng = np.random.default_rng(seed)
    lo = np.where(np.isfinite(model.q_min), model.q_min, -1.0)
    hi = np.where(np.isfinite(model.q_max), model.q_max, 1.0)
    q = model.q_initial + 0.3 * rng.uniform(-1, 1, model.n) * (hi - lo) / 2
    return np.clip(q, lo, hi), rng.uniform(-0.5, 0.5, model.n)


def csv(v):
    return ",".join(repr(float(x)) for x in v)


def assert_same_as_inspect(terms, inspected):
    for ours, theirs in INSPECT_KEYS.items():
        expected = np.array(inspected[theirs], dtype=float)
        if expected.ndim == 2 or terms[ours].ndim == 2:
            expected = expected.reshape(terms[ours].shape)
        # The same numbers to the last digit: inspect prints 17 significant digits.
        assert np.array_equal(terms[ours], expected), ours


@pytest.mark.parametrize("name", MODELS)
def test_evaluate_equals_inspect_json(name):
    path = SOURCE / "models" / name
    model = trispace.Model.load(str(path))
    q, qdot = state(model, 3)
    inspected = cli_json("inspect", path, "--q", csv(q), "--qdot", csv(qdot), "--json")
    assert (model.n, model.m, model.p, model.r) == tuple(inspected[k] for k in "nmpr")
    assert_same_as_inspect(model.evaluate(q, qdot), inspected)


def test_evaluate_defaults_are_those_of_inspect():
    path = SOURCE / "models" / "bmarm.yaml"
    assert_same_as_inspect(trispace.Model.load(str(path)).evaluate(), cli_json("inspect", path, "--json"))


@pytest.mark.parametrize("name, options, flags", [
    ("BMArm", {"cable_set": "WORKING", "opspace_set": "tip_vertical"},
     ["--cable-set", "WORKING", "--opspace-set", "tip_vertical"]),
    ("FASTKIT_Planar", {"effort_bound": 20.0}, ["--effort-bound", "20"]),
])
def test_caspr_directory_with_the_cli_options(name, options, flags):
    path = caspr_model(name)
    model = trispace.Model.load(path, **options)
    q, qdot = state(model, 5)
    inspected = cli_json("inspect", path, *flags, "--q", csv(q), "--qdot", csv(qdot), "--json")
    assert_same_as_inspect(model.evaluate(q, qdot), inspected)
    if "effort_bound" in options:
        np.testing.assert_array_equal(model.a_max[model.m:], 20.0)
    else:
        assert model.r == 1


needs_urdf_reader = pytest.mark.skipif(not trispace.urdf_reader_available(),
                                       reason="this trispace was built without liburdfdom")


@needs_urdf_reader
@pytest.mark.parametrize("name", sorted(p.name for p in (SOURCE / "models").glob("*.yaml")))
def test_urdf_exported_from_a_shipped_model_loads_as_that_model(tmp_path, name):
    ours = trispace.Model.load(str(SOURCE / "models" / name))
    urdf = tmp_path / "robot.urdf"
    run_cli("export-urdf", SOURCE / "models" / name, "-o", urdf)
    beside = trispace.Model.load(urdf)  # the sidecar export-urdf wrote beside it: robot.cables.yaml
    elsewhere = tmp_path / "cables" / "sidecar.yaml"
    elsewhere.parent.mkdir()
    (tmp_path / "robot.cables.yaml").rename(elsewhere)  # so that only the named one can be read
    named = trispace.Model.load(str(urdf), cables=str(elsewhere))
    for model in (beside, named):
        assert model.path == str(urdf)
        assert (model.n, model.m, model.p, model.r) == (ours.n, ours.m, ours.p, ours.r)
        assert model.link_names == ours.link_names and model.cable_names == ours.cable_names
        assert model.active_dofs == ours.active_dofs
        np.testing.assert_array_equal(model.q_initial, ours.q_initial)
        for seed in range(3):
            q, qdot = state(ours, seed)
            expected, got = ours.evaluate(q, qdot), model.evaluate(q, qdot)
            for key in ("l", "L", "M", "C", "G"):
                scale = max(1.0, np.abs(expected[key]).max())
                np.testing.assert_allclose(got[key], expected[key], rtol=0, atol=1e-12 * scale, err_msg=key)


def test_sizes_and_names():
    model = trispace.Model.load(str(SOURCE / "models" / "spiderarm.yaml"))
    assert len(model.link_names) == len(model.joint_types)
    assert len(model.cable_names) == model.m
    assert len(model.actuator_names) == model.m + model.p == len(model.a_min) == len(model.a_max)
    assert model.actuator_names[:model.m] == ["f_" + c for c in model.cable_names]
    assert len(model.operational_names) == model.r
    assert len(model.active_dofs) == model.p and model.p > 0
    assert "Model" in repr(model)


@pytest.mark.parametrize("name", MODELS)
def test_forward_dynamics_solves_the_equations_of_motion(name):
    model = trispace.Model.load(str(SOURCE / "models" / name))
    q, qdot = state(model, 7)
    a = 0.5 * (model.a_min + model.a_max)
    t = model.evaluate(q, qdot)
    # Independent of the library's Cholesky solve: numpy's on the printed terms.
    expected = np.linalg.solve(t["M"], t["B"] @ a - t["C"] - t["G"])
    np.testing.assert_allclose(model.forward_dynamics(q, qdot, a), expected, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("name", MODELS)
def test_inverse_dynamics_is_m_qdd_plus_c_plus_g(name):
    model = trispace.Model.load(str(SOURCE / "models" / name))
    q, qdot = state(model, 11)
    qdd = np.random.default_rng(2).uniform(-1, 1, model.n)
    t = model.evaluate(q, qdot)
    np.testing.assert_allclose(model.inverse_dynamics(q, qdot, qdd), t["M"] @ qdd + t["C"] + t["G"], rtol=1e-9,
                               atol=1e-9)


def test_forward_kinematics_recovers_the_pose_from_lengths():
    model = trispace.Model.load(str(SOURCE / "models" / "bmarm.yaml"))
    q_true, _ = state(model, 13)
    lengths = model.evaluate(q_true)["l"]
    q, info = model.forward_kinematics(lengths, q_guess=q_true + 0.05)
    assert info.converged and info.residual < 1e-10
    np.testing.assert_allclose(q, q_true, atol=1e-8)


def test_forward_kinematics_holds_the_active_joints():
    model = trispace.Model.load(str(SOURCE / "models" / "spiderarm.yaml"))
    q_true, _ = state(model, 17)
    lengths = model.evaluate(q_true)["l"]
    active = q_true[model.active_dofs]
    q, info = model.forward_kinematics(lengths, q_guess=q_true + 0.02, active=active)
    assert info.converged
    np.testing.assert_array_equal(q[model.active_dofs], active)
    np.testing.assert_allclose(model.evaluate(q)["l"], lengths, atol=1e-9)
