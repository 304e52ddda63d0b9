# Excitation trajectory for BMArm, written by trispace excite experiments/calibration/bmarm_identification.yaml
# (--seed 1 --harmonics 6 --period 5 --periods 2 --max-speed 1.5 --joint-margin 0.15 --tension-margin 0.1 --min-jacobian-sigma 0.05 --samples 100 --method pattern_search --iterations 150; docs/calibration.md, "Excitation trajectory"):
# excitation for BMArm: 16 identifiable combinations; condition number 2148 (seeded start) -> 740 on the design grid (100 samples per period), 740 on a 1 ms grid over 2 period(s); 5752 evaluations (cost 3.869), 71 iterations (step below min_step)
# limits on the 1 ms grid: joint excess 0, speed excess 0, samples without feasible tensions 0 of 10001, smallest singular value of J 0.05986
name: bmarm_identification_excitation
description: the experiment bmarm_identification with an excitation trajectory for dynamic identification (trispace excite)
model: ../../models/bmarm.yaml
seed: 1
initial_state:
  q: [0.17999999999999997, 2.6020852139652106e-18, -5.2041704279304213e-18, -0.45000000000000001]
trajectory:
  type: joint_fourier
  period: 5
  periods: 2
  q0: [0.13037723249251901, 0.09686197610287739, -0.28086634811773636, -0.54835144227623489]
  a:
    - [-0.39676555024776805, -0.019341588081051998, 0.034341181958966273, 0.060242687814525395, 0.084397310223569125, 0.23712595833175926]
    - [-0.030284187607669821, -0.20741438707384807, -0.12776572901563574, 0.0019383292358726521, -0.087231028083431195, 0.45075700254471218]
    - [0.13059892481890334, -0.11431511871330829, 0.16362949558955567, 0.50113124802518838, -0.0037425056322706696, -0.67730204408806849]
    - [0.027718391142823939, 0.019655462773887893, -0.014130871335805692, -0.018084833080741356, -0.01970953064180812, 0.0045513811416433335]
  b:
    - [-0.098195433507152485, 0.07459250216229224, -0.010884892316757254, -0.002732342616068582, 0.050047621550795146, -0.042940605192810261]
    - [0.084091042469405797, 0.058728544651851559, 0.075231119619555864, -0.031359554315548752, -0.0096331551474705072, -0.042272916272038163]
    - [-0.31457405759491874, -0.070310274746344756, -0.11675873062690104, 0.067378818021332762, 0.064953023873805846, 0.035198401252325186]
    - [-0.11321555061182446, -0.062750048774293382, 0.042418459440376061, 0.02672316182928345, 0.00084030951501590451, 6.1012491178286728e-05]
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
  mismatch:
    mass_scale: [1.25, 0.8]
    inertia_scale: [0.8, 1.3]
  cables: {stiffness: 100000, damping: 300}
  encoder:
    resolution: 1.0e-5
    noise_std: 2.0e-6
    stretch_compensation: true
  load_cells: {noise_std: 0.2, average: 0.01}
