name: table2
description: >-
  Table II of Bhattacharya et al. (TCST 2023): RMSE per axis, average cable-force norm and
  average direct-actuation norm before and after iterative learning, with sensor noise.
rows:
  - name: bmarm_star
    robot: BMArm
    trajectory: Star
    experiment: ../../../experiments/table2/bmarm_star.yaml
    paper: {rmse_before: [9.87e-3, 4.58e-4, 1.16e-2], rmse_after: [9.64e-3, 4.49e-4, 1.16e-2],
            force_before: 45.6, force_after: 45.0, controller_time: 0.012, net_time: 1.38}
  - name: bmarm_toroidal
    robot: BMArm
    trajectory: Toroidal
    experiment: ../../../experiments/table2/bmarm_toroidal.yaml
    paper: {rmse_before: [1.16e-3, 1.85e-4, 1.20e-3], rmse_after: [7.77e-4, 1.68e-4, 1.20e-3],
            force_before: 45.6, force_after: 44.8, controller_time: 0.012, net_time: 3.53}
  - name: bmarm_spherical_helix
    robot: BMArm
    trajectory: Spherical helix
    experiment: ../../../experiments/table2/bmarm_spherical_helix.yaml
    paper: {rmse_before: [4.30e-3, 3.20e-4, 5.12e-3], rmse_after: [4.58e-3, 3.15e-4, 5.08e-3],
            force_before: 43.5, force_after: 43.4, controller_time: 0.012, net_time: 3.37}
  - name: spiderarm_rose
    robot: SpiderArm
    trajectory: Rose
    experiment: ../../../experiments/table2/spiderarm_rose.yaml
    paper: {rmse_before: [3.57e-3, 1.41e-2, 9.03e-3], rmse_after: [5.05e-4, 1.92e-3, 1.96e-3],
            force_before: 263, force_after: 208, direct_before: 18.4, direct_after: 18.8,
            controller_time: 0.014, net_time: 5.83}
  - name: spiderarm_rose_200hz      # Table I row 4 runs the rose at 100 and 200 Hz; Table II has one rose row
    robot: SpiderArm
    trajectory: Rose, 200 Hz
    experiment: ../../../experiments/table2/spiderarm_rose.yaml
    set: [control.frequency=fast]
  - name: spiderarm_cylindrical_sine
    robot: SpiderArm
    trajectory: Cylinder sine wave
    experiment: ../../../experiments/table2/spiderarm_cylindrical_sine.yaml
    paper: {rmse_before: [1.90e-3, 7.25e-3, 2.05e-3], rmse_after: [1.94e-3, 7.73e-3, 2.08e-3],
            force_before: 265, force_after: 192, direct_before: 18.6, direct_after: 15.4,
            controller_time: 0.006, net_time: 6.64}
  - name: spiderarm_spherical_helix
    robot: SpiderArm
    trajectory: Spherical helix
    experiment: ../../../experiments/table2/spiderarm_spherical_helix.yaml
    paper: {rmse_before: [5.26e-3, 5.41e-3, 5.96e-3], rmse_after: [0.80e-3, 5.32e-3, 0.93e-3],
            force_before: 183, force_after: 152, direct_before: 19.2, direct_after: 19.4,
            controller_time: 0.006, net_time: 2.29}
  - name: fastkit_star
    robot: FASTKIT
    trajectory: Star
    experiment: ../../../experiments/table2/fastkit_star.yaml
    paper: {rmse_before: [3.40e-2, 2.94e-2, 4.59e-2], rmse_after: [2.85e-2, 1.36e-2, 4.59e-2],
            force_before: 23.5, force_after: 21.6, direct_before: 126, direct_after: 91,
            controller_time: 0.006, net_time: 2.29}
  - name: fastkit_cylindrical_sine
    robot: FASTKIT
    trajectory: Cylinder sine wave
    experiment: ../../../experiments/table2/fastkit_cylindrical_sine.yaml
    paper: {failed_before: true, rmse_after: [6.75e-2, 4.44e-2, 5.17e-2], force_before: 265, force_after: 37.7,
            direct_after: 43.8, controller_time: 0.007, net_time: 6.64}
  - name: fastkit_rectangle
    robot: FASTKIT
    trajectory: Rectangular
    experiment: ../../../experiments/table2/fastkit_rectangle.yaml
    paper: {failed_before: true, rmse_after: [6.68e-3, 2.80e-3, 3.99e-2], force_after: 46.1, direct_after: 54.5,
            controller_time: 0.006, net_time: 2.29}
