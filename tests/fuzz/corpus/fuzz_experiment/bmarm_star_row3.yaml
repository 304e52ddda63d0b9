# Table I, row 3 (paper Fig. 5): the twisted start of row 2, now with the avoidance of loss of
# manipulability and of the joint limits (beta = 0.01). Expected: success, K(q) well above 0.
name: bmarm_star_row3
description: BMArm star, Table I row 3 (manipulability and joint-limit avoidance, twisted start)
model: ../models/bmarm.yaml
seed: 1
initial_state:
  q: [0.18, 0.2, 0, -0.45]
trajectory:
  type: bmarm_star
control:
  frequency: 100
  kp: 200
  kd: 28
  alpha: 1.0e-6
  beta: 0.01
  manipulability:
    k1: 10                  # the paper gives no k1; see docs/reproduction.md
  joint_limits:
    k1: 10
    buffer_fraction: 0.1
plant:
  mode: length
  predict_from: estimate    # the FD prediction starts at the estimated state (Fig. 2)
  substeps: 2               # RK4 steps per period (1, 2, 5 and 10 agree to 4 digits)
sensing:
  length_noise_std: 1.0e-5
failure:
  max_error: 0.1
learning:
  method: pattern_search
  iterations: 10
  step: 1.0
  rho_ilc: 1.0
  weights: {tracking: 1, cable: 1, direct: 1}
  normalisation: running_best
