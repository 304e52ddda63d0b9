# Table I, row 5 (paper Fig. 7): the FASTKIT-Planar platform tracks a star while its two mobile
# bases carry it (200 Hz), avoiding loss of manipulability and keeping the platform away from
# the mobile bases (the distance between the platform and the nearer base, eq. 37).
name: fastkit_star
description: FASTKIT-Planar star, Table I row 5 (manipulability and platform-base distance avoidance)
model: ../models/fastkit_planar.yaml
seed: 1
initial_state:              # platform at Table I's x0 = [1.5, 0, 1.35]
  q: [0, 0, 0, 3, 1.5, 1.35, 0]
trajectory:                 # the reference model's FASTKIT star vertices (radius 1.5 m), at z = 1.35
  type: spline
  durations: [5, 5, 5, 5, 5]   # the reference star is 2.5 s per edge; see docs/reproduction.md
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
  manipulability:
    k1: 0.01
  interference:             # platform (a point: its end location is its origin) to each base mast
    link_pairs: [[platform, mobile_base_1], [platform, mobile_base_2]]
    buffer: 0.5
    hard_limit: 0.2
    lambda_w: 20
    k1: 0.01
plant:
  mode: length
  predict_from: estimate    # the FD prediction starts at the estimated state (Fig. 2)
  substeps: 2               # RK4 steps per period (1, 2, 5 and 10 agree to 4 digits)
sensing:
  length_noise_std: 1.0e-5
  encoder_noise_std: 1.0e-5
failure:
  max_error: 0.3

#--set
trajectory.points[2]=[0, 0.6, 0]
plant.mode=force
seed=7
