# FASTKIT-Planar: a planar cable robot between two mobile bases (HCDR: n = 7, m + p = 4 + 4,
# r = 3). q1..q3: planar pose (x, y, yaw) of mobile base 1, q4: distance to mobile base 2
# (prismatic), q5..q7: the platform's pose (x, z, pitch) in base 1's x-z plane.
# Numbers from the reference CASPR model FASTKIT_Planar. The reference model gives no effort
# bounds for the mobile bases; the ones below (300 N, 300 N, 100 N m, 300 N) are our choice.
# Format: docs/model-format.md
name: FASTKIT-Planar
gravity: [0, 0, -9.81]
links:
  - name: mobile_base_1
    parent: base
    joint:
      type: PLANAR_XY
      location: [0, 0, 0]
      q_initial: [0, 0, 0]
      q_min: [-10, -10, -3.1416]
      q_max: [10, 10, 3.1416]
      actuated: true
      effort_min: [-300, -300, -100]
      effort_max: [300, 300, 100]
    mass: 10
    com: [0, 0, 0.35]
    inertia: {xx: 1.0, yy: 1.0, zz: 0.1, xy: 0, xz: 0, yz: 0}
    end: [0, 0, 2]
  - name: mobile_base_2
    parent: mobile_base_1
    joint:
      type: P_X
      location: [0, 0, 0]
      q_initial: [3]
      q_min: [2]
      q_max: [4]
      actuated: true
      effort_min: [-300]
      effort_max: [300]
    mass: 10
    com: [0, 0, 0.35]
    inertia: {xx: 1.0, yy: 1.0, zz: 0.1, xy: 0, xz: 0, yz: 0}
    end: [0, 0, 2]
  - name: platform
    parent: mobile_base_1
    joint:
      type: PLANAR_XZ
      location: [0, 0, 0]
      q_initial: [1.5, 1.75, 0]
      q_min: [0.5, 0.0, -3.1416]
      q_max: [2.5, 2.0, 3.1416]
    mass: 1
    com: [0, 0, 0]
    inertia: {xx: 0.1, yy: 0.1, zz: 0.1, xy: 0, xz: 0, yz: 0}
    end: [0, 0, 0]
cables:
  - name: cable1
    f_min: 0
    f_max: 100
    attachments:
      - {link: mobile_base_1, location: [0, 0, 0.75]}
      - {link: platform, location: [-0.0612, 0, -0.0354]}
  - name: cable2
    f_min: 0
    f_max: 100
    attachments:
      - {link: mobile_base_1, location: [0, 0, 2]}
      - {link: platform, location: [-0.0612, 0, 0.0354]}
  - name: cable3
    f_min: 0
    f_max: 100
    attachments:
      - {link: mobile_base_2, location: [0, 0, 0.75]}
      - {link: platform, location: [0.0612, 0, -0.0354]}
  - name: cable4
    f_min: 0
    f_max: 100
    attachments:
      - {link: mobile_base_2, location: [0, 0, 2]}
      - {link: platform, location: [0.0612, 0, 0.0354]}
operational_spaces:
  - name: platform
    type: position
    link: platform
    offset: [0, 0, 0]
    axes: xyz
