# Section IX: the BMArm hardware experiment, on a virtual robot that behaves like hardware.
# The helix: "rotated about the y-axis with a radius of 0.06 m, a thickness of 0.012 m, and center
# at [0, 0.595, 0]", started at q = [0.08, 0, 0, -0.2] (tip at [0, 0.6071, 0.0003]). We read it
# as the spherical helix of Section VIII-C about y on a sphere of radius 0.06 m, wound from its
# pole (the start, at the tip) down to 0.012 m below it, where its last turn is the circle about
# [0, 0.595, 0] (radius 0.036 m): sphere centre 0.6071 - 0.06 = 0.5471, polar_end = acos(0.8).
# Controller: K_p = 20000 I, K_d = 282 I, alpha = 1e-6, beta = 1 (the paper's), with the
# avoidance of loss of manipulability and of the joint limits of Table I row 3.
# The robot (docs/reproduction.md, "Section IX", says why each number): see `robot:` below.
name: bmarm_helix
description: BMArm spherical helix on hardware-like cables, winches and sensors (Section IX)
model: ../../models/bmarm.yaml
seed: 1
initial_state:
  q: [0.08, 0, 0, -0.2]
trajectory:
  type: spherical_helix
  centre: [0, 0.5471, 0]
  normal: [0, 1, 0]
  radius: 0.06
  turns: 5
  polar_end: 0.6435        # acos(0.8): 0.012 m deep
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
  rate: 1000                # the low-level motor loop (CASPR-ROS ran the motors at 1 kHz)
  mismatch:                 # the built arm against its CAD model
    mass_scale: [1.1, 0.9]  # +-10 %: wiring, fasteners and the load cells are not in the model
    inertia_scale: [1.1, 0.9]
    com_offset: [0, 0.005, 0]   # 5 mm along each link
    attachment_offset: 0.001    # each coordinate of each attachment point within +-1 mm
    seed: 7
  cables:
    stiffness: 20000        # N/m: a 1 mm braided line of 0.3-0.6 m with its load cell and pulleys
    damping: 20             # N s/m
  friction:                 # the routing through pulleys and eyelets
    coulomb: 1.0            # N: 1-10 % of the 10-80 N tensions over a few pulleys
    viscous: 2.0            # N s/m
    velocity_epsilon: 0.002 # m/s
  winch:
    bandwidth_hz: 30        # a servo drive's position loop on a small drum
    rate_limit: 0.5         # m/s: a 30 mm drum at 320 rpm
    tension_max: 120        # N: the drive's current limit, above f_max = 80 N
    force_feedforward: false # plain length commands, as CASPR-ROS took them
  encoder:
    resolution: 1.0e-5      # m: a 4096-count encoder behind a 10:1 gearbox on a 30 mm drum (2.3 um) ~ 10 um with backlash
    noise_std: 2.0e-6       # m
  load_cells: {noise_std: 0.2}   # N
  latency: {feedback: 0.002, command: 0.002}   # s: bus and ROS transport each way
learning:
  method: pso
  particles: 6
  iterations: 15
  inertia: 0.73
  phi_p: 1.5
  phi_g: 1.5
  theta_min: [-2, -2, -2, -2, -16.118095651, -2.302585093]   # ln 1e-7, ln 0.1
  theta_max: [2, 2, 2, 2, -11.512925465, 2.302585093]        # ln 1e-5, ln 10
  weights: {tracking: 1, cable: 1, direct: 1}
  normalisation: running_best
