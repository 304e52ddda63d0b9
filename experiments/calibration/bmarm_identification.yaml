# Dynamic identification (docs/calibration.md, "Dynamic identification"): the BMArm on the
# hardware-like robot whose links are heavier or lighter than the controller's model (masses
# x1.25 and x0.8, inertias x0.8 and x1.3), with load cells on every cable, quantised noisy
# encoders, and elastic cables. No routing friction: the load cells then read the force the arm
# feels (with friction at the arm, the arm sees T + F(ldot), which the regressor cannot tell
# from inertia). The toroidal helix of Table II, faster and wider than for the kinematic
# calibration, is the excitation run.
name: bmarm_identification
description: BMArm toroidal helix on a robot built with mass and inertia errors, for dynamic identification
model: ../../models/bmarm.yaml
seed: 1
initial_state:
  q: [0.18, 0, 0, -0.45]
trajectory:
  type: toroidal
  centre: [-0.06, 0.5853, 0]
  normal: [0, 1, 0]
  major_radius: 0.05
  minor_radius: 0.01
  turns: 6
  duration: 10
control:
  frequency: 100
  kp: 20000
  kd: 282
  alpha: 1.0e-6
  beta: 1
  manipulability: {k1: 10}
  joint_limits: {k1: 10, buffer_fraction: 0.1}
plant: {mode: length, predict_from: estimate, substeps: 2}
failure: {max_error: 0.1}
robot:
  mismatch:
    mass_scale: [1.25, 0.8]
    inertia_scale: [0.8, 1.3]
  # Stiff, damped cables: the arm's vibration on them is damped (else aliased at the 100 Hz log)
  # and the estimate's stretch error small (with 2e4 N/m the twist q2 is off by 0.017 rad).
  cables: {stiffness: 100000, damping: 300}
  encoder:
    resolution: 1.0e-5         # m
    noise_std: 2.0e-6          # m
    stretch_compensation: true
  # N; the load cells' converter averages over the control period (two cascaded 10 ms moving
  # averages): an instantaneous sample catches the arm's ripple at the command rate, which the
  # accelerations differentiated from q at 100 Hz do not show (docs/calibration.md, "Where the
  # bias came from"). Identify with --tension-delay 0.01.
  load_cells: {noise_std: 0.2, average: 0.01}
