# Table II: BMArm, toroidal helix, with sensor noise, before and after learning (pattern search).
# Controller as in Table I row 3 (Section VIII-A): alpha = 1e-6, beta = 0.01, K_p = 200 I,
# K_d = 28 I, avoidance of loss of manipulability and of the joint limits, 100 Hz.
name: bmarm_toroidal
description: BMArm toroidal helix (Table II)
model: ../../models/bmarm.yaml
seed: 1
initial_state:
  q: [0.18, 0, 0, -0.45]
trajectory:
  type: toroidal            # a helix wound on a torus about y
  centre: [-0.06, 0.5853, 0]  # starts at centre + (R + r) u, 1 cm nearer the base than the tip:
  normal: [0, 1, 0]           # the tube's y excursion (+-r) must stay inside the arm's reach (0.61 m)
  major_radius: 0.05
  minor_radius: 0.01
  turns: 6
  duration: 10
control:
  frequency: 100
  kp: 200
  kd: 28
  alpha: 1.0e-6
  beta: 0.01
  manipulability: {k1: 10}
  joint_limits: {k1: 10, buffer_fraction: 0.1}
plant: {mode: length, predict_from: estimate, substeps: 2}   # the paper's simulation mode (Fig. 2)
sensing: {length_noise_std: 1.0e-5}
failure: {max_error: 0.1}
learning:
  method: pattern_search
  iterations: 15
  step: 1.0
  rho_ilc: 1.0
  weights: {tracking: 1, cable: 1, direct: 1}
  normalisation: running_best
  noise: common
