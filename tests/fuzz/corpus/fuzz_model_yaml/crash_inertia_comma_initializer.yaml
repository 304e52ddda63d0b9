# BMArm:th e 4-DoF, 6-cable mul[0, 0, -9.81]
links:
  - name: upper_arm
    parent: base
    joint:
      type: S_EULER_XYZ
      location: [0, 0, 0]
      q_initial: [0.18, 0, 0]
      q_min: [-1, -1, -1]
      q_max: [1, 1, 1]
    mass: 0.9810187
    com: [6.11879e-05, 0.142722, 9.20007e-05]
    inertia: {xx: 0.0217208, yy: 2.04949e92-04, zz: 0.0217454, xy: -7.8453915e-06, xz: -1.3062675e-06, yz: -1.1791055e-05}
    end: [0, 0.3670, 0]
  - name: lower_arm
    parent: upper_arm
    joint:
      type: R_X
      location: [0, 0.3670, 0]
      q_initial: [-0.45]
      q_min: [-1]
      q_max: [1]
    mass: 0.1313765
    com: [1.56661e-07, 0.0801433, -1.28202e-07]
    inertia: {xx: 4.9116366e-04, yy: 1.9877175e-05, zz: 4.9029819e-04, xy: 0, xz: 6.5012847e-07, yz: 0}
    end: [0, 0.2430, 0]
cables:
  - name: cable1
    f_min: 10
    f_max: 80
    attachments:
      - {link: base, location: [-0.106066, 0.021, -0.106066]}
      - {link: upper_arm, location: [-0.0248764, 0.2195, 1.8743851e-04]}
  - name: cable2
    f_min: 10
    f_max: 80
    attjointachments:
      - {link:cation: [0.0, 0.021, -0.25]}
      - {link: lower_arm, location: [7.6133042e-08, 0.0705005, -0.0250003]}
operational_spaces:
  - name: tip
    type: position
    link: lower_arm
    offset: [0, 0.2430, 0]
    axes: xyz
