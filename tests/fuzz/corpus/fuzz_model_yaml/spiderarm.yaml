# SpiderArm: an 8-cable spatial cable robot carrying a UR3-like 6-joint arm on its platform
# (HCDR: n = 12, m + p = 8 + 6, pose operational space r = 6). Numbers from the reference CASPR
# model SpiderBot_UR3 with its point-attachment cable set (CUcablerobotWfoutPulley).
# The reference model gives no joint-effort bounds; the ones below are the UR3's rated joint
# torques (56, 56, 28, 12, 12, 12 N m), our choice.
# Format: docs/model-format.md
name: SpiderArm
gravity: [0, 0, -9.81]
links:
  - name: platform
    parent: base
    joint:
      type: SPATIAL_EULER_XYZ
      location: [0, 0, 0]
      q_initial: [1.4450, 1.0005, 0.9025, 0, 0, 0]
      q_min: [0, 0, 0, -0.1, -0.1, -0.1]
      q_max: [2.28, 2.28, 2.28, 0.1, 0.1, 0.1]
    mass: 10.0
    com: [0, 0, 0]
    inertia: {xx: 1.0, yy: 1.0, zz: 1.0, xy: 0, xz: 0, yz: 0}
    end: [0, 0, 0.341]
  - name: shoulder
    parent: platform
    joint:
      type: R_Z
      location: [0, 0, 0.341]
      q_initial: [0]
      q_min: [-3.1416]
      q_max: [3.1416]
      actuated: true
      effort_min: [-56]
      effort_max: [56]
    mass: 2.0
    com: [0, 0, -0.02]
    inertia: {xx: 0.5, yy: 0.1, zz: 0.5, xy: 0, xz: 0, yz: 0}
    end: [0, 0.1198, -0.02]
  - name: upper_arm
    parent: shoulder
    joint:
      type: R_Y
      location: [0, 0.1198, -0.02]
      q_initial: [0]
      q_min: [-3.1416]
      q_max: [3.1416]
      actuated: true
      effort_min: [-56]
      effort_max: [56]
    mass: 3.42
    com: [0.1136, -0.0041, 0]
    inertia: {xx: 0.1, yy: 0.5, zz: 0.5, xy: 0, xz: 0, yz: 0}
    end: [0.255, -0.0925, 0]
  - name: forearm
    parent: upper_arm
    joint:
      type: R_Y
      location: [0.255, -0.0925, 0]
      q_initial: [0]
      q_min: [-3.1416]
      q_max: [3.1416]
      actuated: true
      effort_min: [-28]
      effort_max: [28]
    mass: 1.26
    com: [0.1633, -0.0035, 0]
    inertia: {xx: 0.1, yy: 0.5, zz: 0.5, xy: 0, xz: 0, yz: 0}
    end: [0.2245, -0.007, 0]
  - name: wrist1
    parent: forearm
    joint:
      type: R_Y
      location: [0.2245, -0.007, 0]
      q_initial: [0]
      q_min: [-3.1416]
      q_max: [3.1416]
      actuated: true
      effort_min: [-12]
      effort_max: [12]
    mass: 0.8
    com: [0, 0.0851, -0.01]
    inertia: {xx: 0.1, yy: 0.1, zz: 0.1, xy: 0, xz: 0, yz: 0}
    end: [0, 0.0792, -0.043]
  - name: wrist2
    parent: wrist1
    joint:
      type: R_Z
      location: [0, 0.0792, -0.043]
      q_initial: [-1.5708]
      q_min: [-3.1416]
      q_max: [3.1416]
      actuated: true
      effort_min: [-12]
      effort_max: [12]
    mass: 0.8
    com: [0, -0.01, -0.04]
    inertia: {xx: 0.1, yy: 0.1, zz: 0.1, xy: 0, xz: 0, yz: 0}
    end: [0, 0.043, -0.0405]
  - name: wrist3
    parent: wrist2
    joint:
      type: R_Y
      location: [0, 0.043, -0.0405]
      q_initial: [0]
      q_min: [-3.1416]
      q_max: [3.1416]
      actuated: true
      effort_min: [-12]
      effort_max: [12]
    mass: 0.35
    com: [0, 0.0163, 0]
    inertia: {xx: 0.1, yy: 0.1, zz: 0.1, xy: 0, xz: 0, yz: 0}
    end: [0, 0.0325, 0]
cables:
  - name: X
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [0.083, 2.197, 1.90]}
      - {link: platform, location: [-0.200, 0.160, 0.07]}
  - name: Y
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [2.197, 2.197, 0.095]}
      - {link: platform, location: [0.200, 0.160, -0.07]}
  - name: Z
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [2.197, 2.197, 1.905]}
      - {link: platform, location: [0.200, 0.160, 0.07]}
  - name: A
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [2.197, 0.083, 0.095]}
      - {link: platform, location: [0.200, -0.160, -0.07]}
  - name: B
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [2.197, 0.083, 1.905]}
      - {link: platform, location: [0.200, -0.160, 0.07]}
  - name: C
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [0.083, 0.083, 0.095]}
      - {link: platform, location: [-0.200, -0.160, -0.07]}
  - name: U
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [0.083, 0.083, 1.905]}
      - {link: platform, location: [-0.200, -0.160, 0.07]}
  - name: V
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [0.083, 2.197, 0.095]}
      - {link: platform, location: [-0.200, 0.160, -0.07]}
operational_spaces:
  - name: tool
    type: pose
    link: wrist3
    offset: [0, 0.0325, 0]
    axes: xyz
