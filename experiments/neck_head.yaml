# CASPR's 8S neck (n = 24, m = 76): the centre of the skull draws a small star in the horizontal
# plane through its start, with 1e-5 m noise on every measured cable length.
name: neck_head
description: 8S neck, head star (position space on the skull, noisy lengths)
model: ../models/neck_8s.yaml
seed: 1
trajectory:
  type: star
  centre: [0.014807, -0.01, 0.22354]   # the skull centre at q = 0 is vertex 0, centre + radius v
  u: [1, 0, 0]
  v: [0, 1, 0]
  radius: 0.01                         # m
  duration: 10                         # s
control:
  frequency: 100
  kp: 200
  kd: 28
  alpha: 1.0e-6
  beta: 0
plant:
  mode: length
  predict_from: estimate
  substeps: 2
sensing:
  length_noise_std: 1.0e-5
failure:
  max_error: 0.005                     # m: half the star's radius
