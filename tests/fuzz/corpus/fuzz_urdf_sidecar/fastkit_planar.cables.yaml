# trispace URDF sidecar (docs/urdf.md): what the URDF cannot say about its robot
name: FASTKIT-Planar
gravity: [0, 0, -9.81]
joints:
  mobile_base_1_q1: {q_initial: 0, actuated: true, effort_min: -300, effort_max: 300}
  mobile_base_1_q2: {q_initial: 0, actuated: true, effort_min: -300, effort_max: 300}
  mobile_base_1_q3: {q_initial: 0, actuated: true, effort_min: -100, effort_max: 100}
  mobile_base_2_joint: {q_initial: 3, actuated: true, effort_min: -300, effort_max: 300}
  platform_q1: {q_initial: 1.5}
  platform_q2: {q_initial: 1.75}
  platform_q3: {q_initial: 0}
links:
  mobile_base_1: {end: [0, 0, 2]}
  mobile_base_2: {end: [0, 0, 2]}
cables:
  - name: cable1
    f_min: 0
    f_max: 100
    attachments:
      - {link: mobile_base_1, location: [0, 0, 0.75]}
      - {link: platform, location: [-0.061199999999999997, 0, -0.035400000000000001]}
  - name: cable2
    f_min: 0
    f_max: 100
    attachments:
      - {link: mobile_base_1, location: [0, 0, 2]}
      - {link: platform, location: [-0.061199999999999997, 0, 0.035400000000000001]}
  - name: cable3
    f_min: 0
    f_max: 100
    attachments:
      - {link: mobile_base_2, location: [0, 0, 0.75]}
      - {link: platform, location: [0.061199999999999997, 0, -0.035400000000000001]}
  - name: cable4
    f_min: 0
    f_max: 100
    attachments:
      - {link: mobile_base_2, location: [0, 0, 2]}
      - {link: platform, location: [0.061199999999999997, 0, 0.035400000000000001]}
operational_spaces:
  - name: platform
    type: position
    link: platform
    offset: [0, 0, 0]
    axes: xyz
