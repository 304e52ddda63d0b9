# trispace URDF sidecar (docs/urdf.md): what the URDF cannot say about its robot
name: SpiderArm
gravity: [0, 0, -9.81]
joints:
  platform_q1: {q_initial: 1.445}
  platform_q2: {q_initial: 1.0005}
  platform_q3: {q_initial: 0.9025}
  platform_q4: {q_initial: 0}
  platform_q5: {q_initial: 0}
  platform_q6: {q_initial: 0}
  shoulder_joint: {q_initial: 0, actuated: true, effort_min: -56, effort_max: 56}
  upper_arm_joint: {q_initial: 0, actuated: true, effort_min: -56, effort_max: 56}
  forearm_joint: {q_initial: 0, actuated: true, effort_min: -28, effort_max: 28}
  wrist1_joint: {q_initial: 0, actuated: true, effort_min: -12, effort_max: 12}
  wrist2_joint: {q_initial: -1.5708, actuated: true, effort_min: -12, effort_max: 12}
  wrist3_joint: {q_initial: 0, actuated: true, effort_min: -12, effort_max: 12}
links:
  platform: {end: [0, 0, 0.341]}
  shoulder: {end: [0, 0.1198, -0.02]}
  upper_arm: {end: [0.255, -0.0925, 0]}
  forearm: {end: [0.2245, -0.007, 0]}
  wrist1: {end: [0, 0.0792, -0.043]}
  wrist2: {end: [0, 0.043, -0.0405]}
  wrist3: {end: [0, 0.0325, 0]}
cables:
  - name: X
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [0.083000000000000004, 2.1970000000000001, 1.8999999999999999]}
      - {link: platform, location: [-0.20000000000000001, 0.16, 0.070000000000000007]}
  - name: Y
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [2.1970000000000001, 2.1970000000000001, 0.095000000000000001]}
      - {link: platform, location: [0.20000000000000001, 0.16, -0.070000000000000007]}
  - name: Z
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [2.1970000000000001, 2.1970000000000001, 1.905]}
      - {link: platform, location: [0.20000000000000001, 0.16, 0.070000000000000007]}
  - name: A
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [2.1970000000000001, 0.083000000000000004, 0.095000000000000001]}
      - {link: platform, location: [0.20000000000000001, -0.16, -0.070000000000000007]}
  - name: B
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [2.1970000000000001, 0.083000000000000004, 1.905]}
      - {link: platform, location: [0.20000000000000001, -0.16, 0.070000000000000007]}
  - name: C
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [0.083000000000000004, 0.083000000000000004, 0.095000000000000001]}
      - {link: platform, location: [-0.20000000000000001, -0.16, -0.070000000000000007]}
  - name: U
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [0.083000000000000004, 0.083000000000000004, 1.905]}
      - {link: platform, location: [-0.20000000000000001, -0.16, 0.070000000000000007]}
  - name: V
    f_min: 1
    f_max: 500
    attachments:
      - {link: base, location: [0.083000000000000004, 2.1970000000000001, 0.095000000000000001]}
      - {link: platform, location: [-0.20000000000000001, 0.16, -0.070000000000000007]}
operational_spaces:
  - name: tool
    type: pose
    link: wrist3
    offset: [0, 0.032500000000000001, 0]
    axes: xyz
