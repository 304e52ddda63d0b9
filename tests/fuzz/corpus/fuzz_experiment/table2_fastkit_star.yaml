# Table II: FASTKIT-Planar, star, with sensor noise, before and after learning (pattern search).
# Controller as in Table I row 5 (Section VIII-C), 200 Hz.
name: fastkit_star
description: FASTKIT-Planar star (Table II)
model: ../../models/fastkit_planar.yaml
seed: 1
initial_state:              # platform at Table I's x0 = [1.5, 0, 1.35]
  q: [0, 0, 0, 3, 1.5, 1.35, 0]
trajectory:
  type: spline              # the reference model's star vertices (radius 1.5 m) at z = 1.35, 5 s per edge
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
plant: {mode: length, predict_from: estimate, substeps: 2}   # the paper's simulation mode (Fig. 2)
sensing: {length_noise_std: 1.0e-5, encoder_noise_std: 1.0e-5}
failure: {max_error: 0.3}
learning:
  method: pattern_search
  iterations: 15
  step: 1.0
  rho_ilc: 1.0
  weights: {tracking: 1, cable: 1, direct: 1}
  normalisation: running_best
  noise: common
