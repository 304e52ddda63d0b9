# The BMArm's cables, initial state and hand point, for bmarm.urdf (docs/urdf.md). Points on the
# arm are in the URDF links' frames: models/bmarm.yaml's with (x, y, z) -> (y, -x, z).
joints:
  shoulder_x: {q_initial: up}
  elbow: {q_initial: -0.45}
links:
  upper_arm: {end: [0.367, 0, 0]}
  lower_arm: {end: [0.243, 0, 0]}
cables:
  - name: cable1
    f_min: 10
    f_max: 80
    attachments:
      - {link: world, location: [-0.106066, 0.021, -0.106066]}
      - {link: upper_arm, location: [0.2195, 0.0248764, 1.8743851e-04]}
  - name: cable2
    f_min: 10
    f_max: 80
    attachments:
      - {link: world, location: [-0.106066, 0.021, 0.106066]}
      - {link: upper_arm, location: [0.2545, 0.0248764, 1.8743851e-04]}
  - name: cable3
    f_min: 10
    f_max: 80
    attachments:
      - {link: world, location: [0.106066, 0.021, -0.106066]}
      - {link: upper_arm, location: [0.2195, -0.025124, 1.8743851e-04]}
  - name: cable4
    f_min: 10
    f_max: 80
    attachments:
      - {link: world, location: [0.106066, 0.021, 0.106066]}
      - {link: upper_arm, location: [0.2545, -0.025124, 1.8743851e-04]}
  - name: cable5
    f_min: 10
    f_max: 80
    attachments:
      - {link: world, location: [0.0, 0.021, 0.25]}
      - {link: lower_arm, location: [0.0705005, -7.6133042e-08, 0.0249999]}
  - name: cable6
    f_min: 10
    f_max: 80
    attachments:
      - {link: world, location: [0.0, 0.021, -0.25]}
      - {link: lower_arm, location: [0.0705005, -7.6133042e-08, -0.0250003]}
operational_spaces:
  - {name: tip, type: position, link: lower_arm, offset: [0.243, 0, 0]}
