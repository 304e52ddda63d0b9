# Table II's FASTKIT-Planar star (experiments/table2/fastkit_star.yaml, the same trajectory and
# controller) on a hardware-like virtual robot, for the baselines comparison (docs/baselines.md).
# FASTKIT is an HCDR (4 cables, 4 mobile-base motors): trispace models elastic cables, routing
# friction and winch loops only for MCDRs (src/io/experiment_robot.cpp refuses them with active
# joints), so this robot is driven in force mode (plant.mode: force) and carries what acts
# without elastic cables: the built robot's mismatch against its model, attachment offsets,
# quantised and noisy encoders, load cells and transport latency. Each number's provenance beside
# it; where scaled from the BMArm's (experiments/hardware/bmarm_helix.yaml), by what.
name: fastkit_star_hardware
description: FASTKIT-Planar star (Table II) on a hardware-like robot (force mode, mismatch, sensors)
model: ../../models/fastkit_planar.yaml
seed: 1
initial_state:
  q: [0, 0, 0, 3, 1.5, 1.35, 0]
trajectory:
  type: spline
  durations: [5, 5, 5, 5, 5]
  points:
    - [1.5, 0, 1.35]
    - [-0.92, -1.77, 1.35]
    - [0, 1.08, 1.35]
    - [0.92, -1.77, 1.35]
    - [-1.5, 0, 1.35]
    - [1.5, 0, 1.35]
control:
  frequency: 200
  kp: 200
  kd: 20
  alpha: 1.0e-6
  beta: 0.1
  manipulability: {k1: 0.01}
  interference:
    link_pairs: [[platform, mobile_base_1], [platform, mobile_base_2]]
    buffer: 0.5
    hard_limit: 0.2
    lambda_w: 20
    k1: 0.01
plant: {mode: force, substeps: 2}
# Forward kinematics: 100 iterations rather than 30. With the +-2 mm offsets below the lengths are
# inconsistent, and from a warm start a few mm off (after a trial, or during the move back to the
# start between trials) Levenberg-Marquardt can need more than 30 iterations near the start (why
# it converges slowly there we did not look into); a run stops at the first sample whose forward
# kinematics does not converge. A 4-trial session at theta0: with 30, trial 1 stopped so at its
# start; with 100 or 300 all 4 finished alike.
sensing: {fk: {max_iterations: 100}}
failure: {max_error: 0.3}
robot:
  rate: 1000
  mismatch:
    # +-10 % (mobile base 1, mobile base 2, platform): batteries and wheels of the bases are
    # lumped in the model's 10 kg; the 1 kg platform carries its cable terminations.
    mass_scale: [1.1, 0.9, 1.1]
    inertia_scale: [1.1, 0.9, 1.1]
    com_offset: [0, 0, 0.01]     # 10 mm up each link: twice the BMArm's, for 2 m masts
    attachment_offset: 0.002     # +-2 mm: the masts' eyelets on 2 m of mobile base, twice the BMArm's
    seed: 7
  encoder:
    resolution: 2.0e-5      # m: as SpiderArm's (a 60 mm drum), twice the BMArm's
    noise_std: 4.0e-6       # m
  load_cells: {noise_std: 0.25}  # N: 0.25 % of f_max = 100 N, the BMArm's ratio
  latency: {feedback: 0.002, command: 0.002}   # s: the BMArm's bus and transport
learning:                   # Table II's (pattern search from theta0); on this robot a trial session, docs/trials.md
  method: pattern_search
  iterations: 15
  step: 1.0
  rho_ilc: 1.0
  weights: {tracking: 1, cable: 1, direct: 1}
  normalisation: running_best
  noise: common
