name: table2
description: >-
  Table II of Bhattacharya et al. (TCST 2023): RMSE per axis, average cable-force norm and
  average direct-actuation norm before and after iterative learning, with sensor noise.
rows:
  - name: bmarm_star
    robot: BMArm
    trajectory: Star
    experiment: ../../../experiments/table2/xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx.yaml  # longer than a file name may be
    paper: {rmse_before: [9.87e-3, 4.58e-4, 1.16e-2], rmse_after: [9.64e-3, 4.49e-4, 1.16e-2],
            force_before: 45.6, force_after: 45.0, controller_time: 0.012, net_time: 1.38}
