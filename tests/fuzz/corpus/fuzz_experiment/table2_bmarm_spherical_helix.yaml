# Table II: BMArm, spherical helix, with sensor noise, before and after learning (pattern search).
# Controller as in Table I row 3 (Section VIII-A): alpha = 1e-6, beta = 0.01, K_p = 200 I,
# K_d = 28 I, avoidance of loss of manipulability and of the joint limits, 100 Hz.
name: bmarm_spherical_helix
description: BMArm spherical helix (Table II)
model: ../../models/bmarm.yaml
seed: 1
initial_state:
  q: [0.18, 0, 0, -0.45]
trajectory:
  type: spherical_helix     # from the tip (a pole) down a sphere of radius 0.06 m
  centre: [0, 0.5353, 0]
  normal: [0, 1, 0]
  radius: 0.06
  turns: 5
  polar_end: 1.0           # rad from the pole: about a third of the sphere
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
