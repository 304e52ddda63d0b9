# The tri-space controller beside the computed-torque baselines (docs/baselines.md) on the paper's
# Table II trajectories: tri-space before and after learning theta (pattern search, as Table II),
# each baseline once (it has no theta: `learn: false`). Run: trispace study studies/baselines.yaml
# (also under mpirun: row i on rank i mod size, docs/cluster.md). The experiments are Table II's,
# with their sensor noise, plant and seed; only control.type and the distribution change.
name: baselines
description: >-
  Tri-space operational control (before and after learning) against computed-torque control in
  joint and operational space with the standard tension distributions, on Table II's trajectories.
rows:
  - name: bmarm_star_tri
    robot: BMArm
    trajectory: Star, tri-space
    experiment: ../experiments/table2/bmarm_star.yaml
  - name: bmarm_star_ctj2
    robot: BMArm
    trajectory: Star, CT joint, min 2-norm
    experiment: ../experiments/table2/bmarm_star.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: bmarm_star_ctj1
    robot: BMArm
    trajectory: Star, CT joint, min 1-norm
    experiment: ../experiments/table2/bmarm_star.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_1_norm}']
    learn: false
  - name: bmarm_star_ctjicf
    robot: BMArm
    trajectory: Star, CT joint, improved closed form
    experiment: ../experiments/table2/bmarm_star.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: improved_closed_form}']
    learn: false
  - name: bmarm_star_cto2
    robot: BMArm
    trajectory: Star, CT operational, min 2-norm
    experiment: ../experiments/table2/bmarm_star.yaml
    set: [control.type=computed_torque_operational, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: bmarm_toroidal_tri
    robot: BMArm
    trajectory: Toroidal, tri-space
    experiment: ../experiments/table2/bmarm_toroidal.yaml
  - name: bmarm_toroidal_ctj2
    robot: BMArm
    trajectory: Toroidal, CT joint, min 2-norm
    experiment: ../experiments/table2/bmarm_toroidal.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: bmarm_toroidal_ctj1
    robot: BMArm
    trajectory: Toroidal, CT joint, min 1-norm
    experiment: ../experiments/table2/bmarm_toroidal.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_1_norm}']
    learn: false
  - name: bmarm_toroidal_ctjicf
    robot: BMArm
    trajectory: Toroidal, CT joint, improved closed form
    experiment: ../experiments/table2/bmarm_toroidal.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: improved_closed_form}']
    learn: false
  - name: bmarm_toroidal_cto2
    robot: BMArm
    trajectory: Toroidal, CT operational, min 2-norm
    experiment: ../experiments/table2/bmarm_toroidal.yaml
    set: [control.type=computed_torque_operational, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: bmarm_spherical_helix_tri
    robot: BMArm
    trajectory: Spherical helix, tri-space
    experiment: ../experiments/table2/bmarm_spherical_helix.yaml
  - name: bmarm_spherical_helix_ctj2
    robot: BMArm
    trajectory: Spherical helix, CT joint, min 2-norm
    experiment: ../experiments/table2/bmarm_spherical_helix.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: bmarm_spherical_helix_ctj1
    robot: BMArm
    trajectory: Spherical helix, CT joint, min 1-norm
    experiment: ../experiments/table2/bmarm_spherical_helix.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_1_norm}']
    learn: false
  - name: bmarm_spherical_helix_ctjicf
    robot: BMArm
    trajectory: Spherical helix, CT joint, improved closed form
    experiment: ../experiments/table2/bmarm_spherical_helix.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: improved_closed_form}']
    learn: false
  - name: bmarm_spherical_helix_cto2
    robot: BMArm
    trajectory: Spherical helix, CT operational, min 2-norm
    experiment: ../experiments/table2/bmarm_spherical_helix.yaml
    set: [control.type=computed_torque_operational, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: spiderarm_rose_tri
    robot: SpiderArm
    trajectory: Rose, tri-space
    experiment: ../experiments/table2/spiderarm_rose.yaml
  - name: spiderarm_rose_ctj2
    robot: SpiderArm
    trajectory: Rose, CT joint, min 2-norm
    experiment: ../experiments/table2/spiderarm_rose.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: spiderarm_rose_ctj1
    robot: SpiderArm
    trajectory: Rose, CT joint, min 1-norm
    experiment: ../experiments/table2/spiderarm_rose.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_1_norm}']
    learn: false
  - name: spiderarm_rose_ctjicf
    robot: SpiderArm
    trajectory: Rose, CT joint, improved closed form
    experiment: ../experiments/table2/spiderarm_rose.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: improved_closed_form}']
    learn: false
  - name: spiderarm_rose_cto2
    robot: SpiderArm
    trajectory: Rose, CT operational, min 2-norm
    experiment: ../experiments/table2/spiderarm_rose.yaml
    set: [control.type=computed_torque_operational, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: spiderarm_cylindrical_sine_tri
    robot: SpiderArm
    trajectory: Cylinder sine wave, tri-space
    experiment: ../experiments/table2/spiderarm_cylindrical_sine.yaml
  - name: spiderarm_cylindrical_sine_ctj2
    robot: SpiderArm
    trajectory: Cylinder sine wave, CT joint, min 2-norm
    experiment: ../experiments/table2/spiderarm_cylindrical_sine.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: spiderarm_cylindrical_sine_ctj1
    robot: SpiderArm
    trajectory: Cylinder sine wave, CT joint, min 1-norm
    experiment: ../experiments/table2/spiderarm_cylindrical_sine.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_1_norm}']
    learn: false
  - name: spiderarm_cylindrical_sine_ctjicf
    robot: SpiderArm
    trajectory: Cylinder sine wave, CT joint, improved closed form
    experiment: ../experiments/table2/spiderarm_cylindrical_sine.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: improved_closed_form}']
    learn: false
  - name: spiderarm_cylindrical_sine_cto2
    robot: SpiderArm
    trajectory: Cylinder sine wave, CT operational, min 2-norm
    experiment: ../experiments/table2/spiderarm_cylindrical_sine.yaml
    set: [control.type=computed_torque_operational, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: spiderarm_spherical_helix_tri
    robot: SpiderArm
    trajectory: Spherical helix, tri-space
    experiment: ../experiments/table2/spiderarm_spherical_helix.yaml
  - name: spiderarm_spherical_helix_ctj2
    robot: SpiderArm
    trajectory: Spherical helix, CT joint, min 2-norm
    experiment: ../experiments/table2/spiderarm_spherical_helix.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: spiderarm_spherical_helix_ctj1
    robot: SpiderArm
    trajectory: Spherical helix, CT joint, min 1-norm
    experiment: ../experiments/table2/spiderarm_spherical_helix.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_1_norm}']
    learn: false
  - name: spiderarm_spherical_helix_ctjicf
    robot: SpiderArm
    trajectory: Spherical helix, CT joint, improved closed form
    experiment: ../experiments/table2/spiderarm_spherical_helix.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: improved_closed_form}']
    learn: false
  - name: spiderarm_spherical_helix_cto2
    robot: SpiderArm
    trajectory: Spherical helix, CT operational, min 2-norm
    experiment: ../experiments/table2/spiderarm_spherical_helix.yaml
    set: [control.type=computed_torque_operational, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: fastkit_star_tri
    robot: FASTKIT
    trajectory: Star, tri-space
    experiment: ../experiments/table2/fastkit_star.yaml
  - name: fastkit_star_ctj2
    robot: FASTKIT
    trajectory: Star, CT joint, min 2-norm
    experiment: ../experiments/table2/fastkit_star.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: fastkit_star_ctj1
    robot: FASTKIT
    trajectory: Star, CT joint, min 1-norm
    experiment: ../experiments/table2/fastkit_star.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_1_norm}']
    learn: false
  - name: fastkit_star_ctjicf
    robot: FASTKIT
    trajectory: Star, CT joint, improved closed form
    experiment: ../experiments/table2/fastkit_star.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: improved_closed_form}']
    learn: false
  - name: fastkit_star_cto2
    robot: FASTKIT
    trajectory: Star, CT operational, min 2-norm
    experiment: ../experiments/table2/fastkit_star.yaml
    set: [control.type=computed_torque_operational, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: fastkit_cylindrical_sine_tri
    robot: FASTKIT
    trajectory: Cylinder sine wave, tri-space
    experiment: ../experiments/table2/fastkit_cylindrical_sine.yaml
  - name: fastkit_cylindrical_sine_ctj2
    robot: FASTKIT
    trajectory: Cylinder sine wave, CT joint, min 2-norm
    experiment: ../experiments/table2/fastkit_cylindrical_sine.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: fastkit_cylindrical_sine_ctj1
    robot: FASTKIT
    trajectory: Cylinder sine wave, CT joint, min 1-norm
    experiment: ../experiments/table2/fastkit_cylindrical_sine.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_1_norm}']
    learn: false
  - name: fastkit_cylindrical_sine_ctjicf
    robot: FASTKIT
    trajectory: Cylinder sine wave, CT joint, improved closed form
    experiment: ../experiments/table2/fastkit_cylindrical_sine.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: improved_closed_form}']
    learn: false
  - name: fastkit_cylindrical_sine_cto2
    robot: FASTKIT
    trajectory: Cylinder sine wave, CT operational, min 2-norm
    experiment: ../experiments/table2/fastkit_cylindrical_sine.yaml
    set: [control.type=computed_torque_operational, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: fastkit_rectangle_tri
    robot: FASTKIT
    trajectory: Rectangular, tri-space
    experiment: ../experiments/table2/fastkit_rectangle.yaml
  - name: fastkit_rectangle_ctj2
    robot: FASTKIT
    trajectory: Rectangular, CT joint, min 2-norm
    experiment: ../experiments/table2/fastkit_rectangle.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
  - name: fastkit_rectangle_ctj1
    robot: FASTKIT
    trajectory: Rectangular, CT joint, min 1-norm
    experiment: ../experiments/table2/fastkit_rectangle.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: min_1_norm}']
    learn: false
  - name: fastkit_rectangle_ctjicf
    robot: FASTKIT
    trajectory: Rectangular, CT joint, improved closed form
    experiment: ../experiments/table2/fastkit_rectangle.yaml
    set: [control.type=computed_torque_joint, 'control.computed_torque={distribution: improved_closed_form}']
    learn: false
  - name: fastkit_rectangle_cto2
    robot: FASTKIT
    trajectory: Rectangular, CT operational, min 2-norm
    experiment: ../experiments/table2/fastkit_rectangle.yaml
    set: [control.type=computed_torque_operational, 'control.computed_torque={distribution: min_2_norm}']
    learn: false
