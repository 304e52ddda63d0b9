"""trispace: model, simulate and control redundantly actuated cable-driven robots.

The C++ library as it is, with numpy arrays:

    import trispace
    model = trispace.Model.load("models/bmarm.yaml")
    terms = model.evaluate(q, qdot)            # l, L, x, J, Jdot_qdot, M, C, G, B
    ex = trispace.Experiment.load("experiments/bmarm_star_row1.yaml", overrides={"control.beta": 0.01})
    result = ex.simulate(progress=True)        # result.metrics, result.log["x"], ...

Tutorial: docs/python.md. Every class has a docstring: help(trispace.Controller).
"""
from ._trispace import (  # noqa: F401
    ConfigError,
    ConstantTrajectory,
    Controller,
    CylindricalSine,
    Error,
    Experiment,
    ForwardKinematicsResult,
    Model,
    ModelError,
    PoseTrajectory,
    QuinticSpline,
    Rectangle,
    RepeatedTrajectory,
    Rose,
    SimulationResult,
    SphericalHelix,
    Star,
    StepOutput,
    Toroidal,
    Trajectory,
    bmarm_star,
    calibrate,
    excite,
    identify,
    inertial_parameters,
    inertial_regressor,
    robot_truth_model,
    urdf_reader_available,
)

__all__ = [name for name in dir() if not name.startswith("_")]
