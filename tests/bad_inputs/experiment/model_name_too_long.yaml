name: bmarm_star
description: BMArm star (Table II)
model: ../../../models/xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx.yaml  # one name longer than the 255 bytes a file system allows
seed: 1
initial_state:
  q: [0.18, 0, 0, -0.45]
trajectory:
  type: bmarm_star          # the reference model's star_m (x-z plane at y = 0.5953, 5 s)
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
