"""Trajectories built in Python: waypoints, derivatives by finite differences, and the same shape
as an experiment file builds."""
import numpy as np
import pytest
from conftest import SOURCE

import trispace


def figure_of_eight():
    t = np.array([0.0, 1.0, 2.5, 3.0, 4.2])
    points = np.array([[0, 0.6, 0], [0.05, 0.6, 0.03], [0, 0.62, 0], [-0.05, 0.6, -0.03], [0, 0.6, 0]])
    velocities = np.array([[0, 0, 0], [0, 0.01, 0.02], [-0.04, 0, 0], [0, -0.01, 0.02], [0, 0, 0]])
    return trispace.QuinticSpline(t, points, velocities), t, points, velocities


def test_spline_passes_its_waypoints_with_their_velocities():
    spline, t, points, velocities = figure_of_eight()
    x, xd, xdd = spline.evaluate(t)
    assert x.shape == (len(t), 3)
    np.testing.assert_allclose(x, points, atol=1e-14)
    np.testing.assert_allclose(xd, velocities, atol=1e-13)
    np.testing.assert_allclose(xdd, 0, atol=1e-12)
    assert spline.duration == t[-1] and spline.dim == 3


@pytest.mark.parametrize("make", [
    lambda: figure_of_eight()[0],
    lambda: trispace.Star(centre=[0, 0.6, 0], normal=[0, 1, 0], radius=0.07, duration=5),
    lambda: trispace.Rose(centre=[0.1, 0.2, 0.3], amplitude=0.2, k=3, duration=10),
    lambda: trispace.Toroidal(duration=20),
    lambda: trispace.SphericalHelix(radius=0.2, turns=3, duration=12),
    lambda: trispace.CylindricalSine(orientation=[0.1, 0.2, 0.3], duration=8),
    lambda: trispace.Rectangle(u=[1, 0, 0], v=[0, 0, 1], width=0.3, duration=6),
    lambda: trispace.PoseTrajectory(figure_of_eight()[0], [0.1, 0.2, 0.3]),
])
def test_derivatives_match_finite_differences(make):
    traj = make()
    h = 1e-5
    t = np.linspace(0.1, traj.duration - 0.1, 37)
    x, xd, xdd = traj.evaluate(t)
    xp, xdp, _ = traj.evaluate(t + h)
    xm, xdm, _ = traj.evaluate(t - h)
    scale = max(1.0, np.abs(xdd).max())
    np.testing.assert_allclose(xd, (xp - xm) / (2 * h), atol=1e-6 * scale)
    # Looser: a sample next to a polygon's vertex sees the jump in jerk there.
    np.testing.assert_allclose(xdd, (xdp - xdm) / (2 * h), atol=1e-4 * scale)


def test_scalar_time_gives_vectors_equal_to_the_vectorised_rows():
    traj = trispace.bmarm_star()
    x, xd, xdd = traj.evaluate(1.7)
    rows = traj.evaluate(np.array([0.3, 1.7]))
    assert x.shape == (3,)
    np.testing.assert_array_equal(x, rows[0][1])
    np.testing.assert_array_equal(xdd, rows[2][1])


def test_star_is_the_one_an_experiment_file_builds():
    ex = trispace.Experiment.load(str(SOURCE / "experiments" / "bmarm_star_row1.yaml"), overrides={
        "trajectory": {"type": "star", "centre": [0, 0.5953, 0], "normal": [0, 1, 0], "radius": 0.08,
                       "duration": 5, "laps": 2}})
    ours = trispace.Star(centre=[0, 0.5953, 0], normal=[0, 1, 0], radius=0.08, duration=5, laps=2)
    t = np.linspace(0, 5, 101)
    for a, b in zip(ex.trajectory.evaluate(t), ours.evaluate(t)):
        np.testing.assert_array_equal(a, b)


def test_repeated_and_constant():
    star = trispace.bmarm_star()
    twice = trispace.RepeatedTrajectory(star, 2)
    assert twice.duration == 2 * star.duration
    np.testing.assert_allclose(twice.evaluate(star.duration + 1.2)[0], star.evaluate(1.2)[0], atol=1e-14)
    hold = trispace.ConstantTrajectory([1, 2, 3], 2.0)
    np.testing.assert_array_equal(hold.evaluate(0.5)[0], [1, 2, 3])


def test_bad_trajectories_raise_located_errors():
    with pytest.raises(trispace.ConfigError, match="times"):
        trispace.QuinticSpline([0, 2, 1], np.zeros((3, 3)))
    with pytest.raises(ValueError, match=r"points: expected a 2-D array"):
        trispace.QuinticSpline([0, 1], [1, 2])
    with pytest.raises(ValueError, match="velocities"):
        trispace.QuinticSpline([0, 1], np.zeros((2, 3)), np.zeros((3, 3)))
    with pytest.raises(TypeError, match="unexpected keyword argument 'radus'"):
        trispace.Star(radus=0.1)
    with pytest.raises(trispace.ConfigError):
        trispace.Star(radius=-1)
    with pytest.raises(ValueError, match="one way"):
        trispace.Rose(u=[1, 0, 0], normal=[0, 0, 1])
    with pytest.raises(TypeError):
        trispace.bmarm_star().evaluate("soon")
