# Table II: SpiderArm, spherical helix, with sensor noise, before and after learning (pattern search, 15
# iterations of 29 evaluations) from theta0 = [0, ..., 0, ln 1e-6, ln 1e-2] (Section VIII-B2);
# otherwise the controller of Table I row 4.
name: spiderarm_spherical_helix
description: SpiderArm spherical helix (Table II)
model: ../../models/spiderarm.yaml
seed: 1
initial_state:              # tool at [2, 1.1, 1.14], orientation [0, 0, -pi/2] (Table I row 4)
  q: [1.4450, 1.0005, 0.9025, 0, 0, 0, 0, 0, 0, 0, -1.5708, 0]
trajectory:
  type: spherical_helix     # from the tool (a pole) over a hemisphere of radius 0.3 m
  centre: [1.7, 1.1, 1.14]
  normal: [1, 0, 0]
  radius: 0.3
  turns: 4
  polar_end: 1.5707963
  duration: 20
  orientation_euler: [0, 0, -1.5708]
control:
  frequency: 100
  kp: [40, 40, 40, 5, 5, 5]
  kd: [12.6, 12.6, 12.6, 4.5, 4.5, 4.5]
  alpha: 1.0e-6
  beta: 0.01                # theta0 of the paper's SpiderArm learning: [0, ..., 0, ln 1e-6, ln 1e-2]
  manipulability: {k1: 3}   # the paper gives no k1; see docs/reproduction.md
  interference:
    links: [shoulder, upper_arm, forearm, wrist1, wrist2, wrist3]   # x 8 cables = 48 pairs
    buffer: 0.2
    hard_limit: 0.1
    lambda_w: 100
    k1: 0.01
    hard: true
plant: {mode: length, predict_from: estimate, substeps: 2}   # the paper's simulation mode (Fig. 2)
sensing: {length_noise_std: 1.0e-5}
failure: {max_error: 0.2}
learning:
  method: pattern_search
  iterations: 15
  step: 1.0
  rho_ilc: 1.0
  weights: {tracking: 1, cable: 1, direct: 1}
  normalisation: running_best
  noise: common
