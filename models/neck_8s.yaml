# CASPR's 8S neck (reference model 8S_neck, cable set opensim_vasavada), converted with
# `trispace convert caspr 8S_neck` and given an operational space on the skull: 8 vertebrae on
# spherical joints (n = 24) and 76 muscle cables (m = 76). See docs/caspr.md.
name: 8S_neck
gravity: [0, 0, -9.81]
links:
  - name: c7_bone
    parent: base
    joint:
      type: S_EULER_XYZ
      location: [0, 0, 0]
      q_initial: [0, 0, 0]
      q_min: [-3.1416, -3.1416, -3.1416]
      q_max: [3.1416, 3.1416, 3.1416]
    mass: 0.1
    com: [-0.00684, 0, 0.005655]
    inertia: {xx: 7.5e-06, yy: 7.5e-06, zz: 1.125e-05, xy: 0, xz: 0, yz: 0}
    end: [0.006416, 0, 0.018035]
  - name: c6_bone
    parent: c7_bone
    joint:
      type: S_EULER_XYZ
      location: [0.006416, 0, 0.018035]
      q_initial: [0, 0, 0]
      q_min: [-3.1416, -3.1416, -3.1416]
      q_max: [3.1416, 3.1416, 3.1416]
    mass: 0.1
    com: [-0.009419, 0, 0.004065]
    inertia: {xx: 7.5e-06, yy: 7.5e-06, zz: 1.125e-05, xy: 0, xz: 0, yz: 0}
    end: [0.000430999999999999, 0, 0.013815]
  - name: c5_bone
    parent: c6_bone
    joint:
      type: S_EULER_XYZ
      location: [0.000430999999999999, 0, 0.013815]
      q_initial: [0, 0, 0]
      q_min: [-3.1416, -3.1416, -3.1416]
      q_max: [3.1416, 3.1416, 3.1416]
    mass: 0.1
    com: [-0.00567, 0, 0.00815]
    inertia: {xx: 7.5e-06, yy: 7.5e-06, zz: 1.125e-05, xy: 0, xz: 0, yz: 0}
    end: [0.00276, 0, 0.0156]
  - name: c4_bone
    parent: c5_bone
    joint:
      type: S_EULER_XYZ
      location: [0.00276, 0, 0.0156]
      q_initial: [0, 0, 0]
      q_min: [-3.1416, -3.1416, -3.1416]
      q_max: [3.1416, 3.1416, 3.1416]
    mass: 0.1
    com: [-0.00502, 0, 0.01172]
    inertia: {xx: 7.5e-06, yy: 7.5e-06, zz: 1.125e-05, xy: 0, xz: 0, yz: 0}
    end: [0.0023, 0, 0.0181]
  - name: c3_bone
    parent: c4_bone
    joint:
      type: S_EULER_XYZ
      location: [0.0023, 0, 0.0181]
      q_initial: [0, 0, 0]
      q_min: [-3.1416, -3.1416, -3.1416]
      q_max: [3.1416, 3.1416, 3.1416]
    mass: 0.1
    com: [-0.00471, 0, 0.00902]
    inertia: {xx: 7.5e-06, yy: 7.5e-06, zz: 1.125e-05, xy: 0, xz: 0, yz: 0}
    end: [0.000540000000000001, 0, 0.01408]
  - name: c2_bone
    parent: c3_bone
    joint:
      type: S_EULER_XYZ
      location: [0.000540000000000001, 0, 0.01408]
      q_initial: [0, 0, 0]
      q_min: [-3.1416, -3.1416, -3.1416]
      q_max: [3.1416, 3.1416, 3.1416]
    mass: 0.1
    com: [-0.00543, 0, 0.01123]
    inertia: {xx: 7.5e-06, yy: 7.5e-06, zz: 1.125e-05, xy: 0, xz: 0, yz: 0}
    end: [0.00146, 0, 0.03251]
  - name: c1_bone
    parent: c2_bone
    joint:
      type: S_EULER_XYZ
      location: [0.00146, 0, 0.03251]
      q_initial: [0, 0, 0]
      q_min: [-3.1416, -3.1416, -3.1416]
      q_max: [3.1416, 3.1416, 3.1416]
    mass: 0.1
    com: [-0.04245, 0, -0.00352]
    inertia: {xx: 7.5e-06, yy: 7.5e-06, zz: 1.125e-05, xy: 0, xz: 0, yz: 0}
    end: [0.000899999999999998, 0, 0.0114]
  - name: skull
    parent: c1_bone
    joint:
      type: S_EULER_XYZ
      location: [0.000899999999999998, 0, 0.0114]
      q_initial: [0, 0, 0]
      q_min: [-3.1416, -3.1416, -3.1416]
      q_max: [3.1416, 3.1416, 3.1416]
    mass: 1
    com: [0, 0, 0.1]
    inertia: {xx: 0.001, yy: 0.001, zz: 0.001, xy: 0, xz: 0, yz: 0}
    end: [0, 0, 0.2]
cables:
  - name: cleid_mast_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.03958, -0.0572, -0.02058]}
      - {link: skull, location: [-0.0051, -0.0643, 0.006930000000000006]}
  - name: cleid_occ_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.03958, -0.0572, -0.02058]}
      - {link: skull, location: [-0.035, -0.0664, 0.023000000000000007]}
  - name: deepmult_c4_5_c2_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [-0.01884, -0.02096, 0.0284]}
      - {link: c2_bone, location: [-0.02632, -0.00599, 0.006260000000000001]}
  - name: deepmult_c5_6_c3_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.021009, -0.0236, 0.025095]}
      - {link: c3_bone, location: [-0.02607, -0.00611, 0.00578]}
  - name: deepmult_c6_7_c4_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c7_bone, location: [-0.01962, -0.02508, 0.026685]}
      - {link: c4_bone, location: [-0.02663, -0.0065, 0.011559999999999999]}
  - name: deepmult_t1_c5_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03554, -0.03082, 0.01279]}
      - {link: c5_bone, location: [-0.03348, -0.00578, 0.01827]}
  - name: deepmult_t1_c6_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03451, -0.02898, 0.00959]}
      - {link: c6_bone, location: [-0.036979, -0.00579, 0.014875]}
  - name: deepmult_t2_c7_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.04135, -0.02771, -0.01022]}
      - {link: c7_bone, location: [-0.03381, -0.00579, 0.017895]}
  - name: iliocost_cerv_c5rib_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03624, -0.04035, 0.01508]}
      - {link: c5_bone, location: [-0.01507, -0.026, 0.02073]}
  - name: levator_scap_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.08659, -0.10224, -0.03524]}
      - {link: c2_bone, location: [-0.01729, -0.02121, 0.01848]}
  - name: long_cap_sklc4_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c4_bone, location: [0.0014999999999999996, -0.0242, 0.02336]}
      - {link: c3_bone, location: [0.00726, -0.01897, 0.019110000000000002]}
      - {link: c2_bone, location: [0.01177, -0.01477, 0.019520000000000003]}
      - {link: c1_bone, location: [0.01573, -0.01159, -0.00043000000000000026]}
      - {link: skull, location: [0.0098, -0.0036, 0.015960000000000002]}
  - name: long_col_c1c5_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [0.00102, -0.0238, 0.01704]}
      - {link: c4_bone, location: [0.006189999999999999, -0.0207, 0.019209999999999998]}
      - {link: c2_bone, location: [0.011959999999999998, -0.01365, 0.01282]}
      - {link: c1_bone, location: [0.0148, -0.0062, 0.0012999999999999995]}
  - name: long_col_c1thx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.00138, -0.0037, -0.05796]}
      - {link: c7_bone, location: [0.01636, -0.004, 0.006755000000000001]}
      - {link: c6_bone, location: [0.013721, -0.00402, 0.0063750000000000005]}
      - {link: c5_bone, location: [0.01661, -0.0039, 0.010429999999999998]}
      - {link: c4_bone, location: [0.01703, -0.00379, 0.01503]}
      - {link: c3_bone, location: [0.017410000000000002, -0.00368, 0.015050000000000001]}
      - {link: c2_bone, location: [0.01579, -0.00356, 0.02096]}
      - {link: c1_bone, location: [0.0158, -0.0031, 0.0012999999999999995]}
  - name: long_col_c5thx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.00511, -0.01778, -0.00347]}
      - {link: c7_bone, location: [0.00427, -0.01979, 0.012965]}
      - {link: c6_bone, location: [0.0001910000000000002, -0.02216, 0.011195]}
      - {link: c5_bone, location: [0.00102, -0.0238, 0.01704]}
  - name: longissi_cap_sklc6_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.017589, -0.02759, 0.019215]}
      - {link: skull, location: [-0.0344, -0.055, 0.005100000000000007]}
  - name: longissi_cerv_c4thx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.0338, -0.0279, 0.0117]}
      - {link: c4_bone, location: [-0.01211, -0.0261, 0.023289999999999998]}
  - name: obl_cap_inf_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c2_bone, location: [-0.0418, -0.00547, 0.00476]}
      - {link: c1_bone, location: [-0.012490000000000001, -0.03791, -3.000000000000008e-05]}
  - name: obl_cap_sup_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c1_bone, location: [-0.007400000000000004, -0.042, 0.00033]}
      - {link: skull, location: [-0.04758, -0.03818, 0.009309999999999999]}
  - name: rectcap_post_maj_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c2_bone, location: [-0.0418, -0.0024, 0.00476]}
      - {link: skull, location: [-0.0604, -0.023, 0.009000000000000008]}
  - name: rectcap_post_min_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c1_bone, location: [-0.04238, -0.0061, -0.00262]}
      - {link: skull, location: [-0.0667, -0.0145, 0.009000000000000008]}
  - name: scalenus_ant_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.02611, -0.0529, -0.02884]}
      - {link: c4_bone, location: [0.00211, -0.02323, 0.01962]}
  - name: scalenus_med_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.01352, -0.0627, -0.01797]}
      - {link: c3_bone, location: [-0.01373, -0.02119, 0.01883]}
  - name: scalenus_post_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.01112, -0.1062, -0.0486]}
      - {link: c5_bone, location: [-0.00887, -0.0257, 0.021859999999999997]}
  - name: semi_cap_sklc5_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [-0.01498, -0.0235, 0.01969]}
      - {link: skull, location: [-0.07441, -0.018, 0.020000000000000004]}
  - name: semi_cap_sklthx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03789, -0.0347, 0.01602]}
      - {link: skull, location: [-0.07671, -0.0111, 0.020000000000000004]}
  - name: semi_cerv_c3thx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.04146, -0.02607, -0.01133]}
      - {link: c3_bone, location: [-0.04535, -0.0024, 0.0058]}
  - name: splen_cap_sklc6_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.058019, -0.00305, 0.020534999999999998]}
      - {link: skull, location: [-0.06164, -0.044, 0.019180000000000003]}
  - name: splen_cap_sklthx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.05634, -0.003, -0.02228]}
      - {link: skull, location: [-0.04016, -0.05423, 0.01100000000000001]}
  - name: splen_cerv_c3thx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.08098, -0.0041, -0.09908]}
      - {link: c3_bone, location: [-0.012580000000000001, -0.02365, 0.01907]}
  - name: stern_mast_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.0468, -0.0096, -0.0344]}
      - {link: skull, location: [-0.0051, -0.0643, 0.006930000000000006]}
  - name: supmult_c4_5_c2_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [-0.01908, -0.02297, 0.028089999999999997]}
      - {link: c2_bone, location: [-0.038439999999999995, -0.00489, -0.00012000000000000031]}
  - name: supmult_c5_6_c2_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.020969, -0.02512, 0.024845]}
      - {link: c2_bone, location: [-0.03938, -0.00471, 0.0007400000000000011]}
  - name: supmult_c5_6_c2_right_2
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c7_bone, location: [-0.01901, -0.02668, 0.026765]}
      - {link: c2_bone, location: [-0.03941, -0.0047, 0.0007699999999999999]}
  - name: supmult_t1_c4_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03623, -0.03185, 0.01225]}
      - {link: c4_bone, location: [-0.03543, -0.00449, 0.01253]}
  - name: supmult_t1_c5_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03505, -0.02985, 0.01008]}
      - {link: c5_bone, location: [-0.04116, -0.00507, 0.01798]}
  - name: supmult_t2_c6_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.04129, -0.02764, -0.01]}
      - {link: c6_bone, location: [-0.046459, -0.00491, 0.015195]}
  - name: trap_acr_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.01289, -0.17634, -0.00816]}
      - {link: c7_bone, location: [-0.05454, -0.00305, 0.024655]}
  - name: trap_cl_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.0063, -0.1089, -0.0028]}
      - {link: skull, location: [-0.08031, -0.01324, 0.026040000000000008]}
  - name: cleid_mast_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.03958, 0.0572, -0.02058]}
      - {link: skull, location: [-0.0051, 0.0643, 0.006930000000000006]}
  - name: cleid_occ_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.03958, 0.0572, -0.02058]}
      - {link: skull, location: [-0.035, 0.0664, 0.023000000000000007]}
  - name: deepmult_c4_5_c2_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [-0.01884, 0.02096, 0.0284]}
      - {link: c2_bone, location: [-0.02632, 0.00599, 0.006260000000000001]}
  - name: deepmult_c5_6_c3_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.021009, 0.0236, 0.025095]}
      - {link: c3_bone, location: [-0.02607, 0.00611, 0.00578]}
  - name: deepmult_c6_7_c4_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c7_bone, location: [-0.01962, 0.02508, 0.026685]}
      - {link: c4_bone, location: [-0.02663, 0.0065, 0.011559999999999999]}
  - name: deepmult_t1_c5_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03554, 0.03082, 0.01279]}
      - {link: c5_bone, location: [-0.03348, 0.00578, 0.01827]}
  - name: deepmult_t1_c6_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03451, 0.02898, 0.00959]}
      - {link: c6_bone, location: [-0.036979, 0.00579, 0.014875]}
  - name: deepmult_t2_c7_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.04135, 0.02771, -0.01022]}
      - {link: c7_bone, location: [-0.03381, 0.00579, 0.017895]}
  - name: iliocost_cerv_c5rib_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03624, 0.04035, 0.01508]}
      - {link: c5_bone, location: [-0.01507, 0.026, 0.02073]}
  - name: levator_scap_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.08659, 0.10224, -0.03524]}
      - {link: c2_bone, location: [-0.01729, 0.02121, 0.01848]}
  - name: long_cap_sklc4_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c4_bone, location: [0.0014999999999999996, 0.0242, 0.02336]}
      - {link: c3_bone, location: [0.00726, 0.01897, 0.019110000000000002]}
      - {link: c2_bone, location: [0.01177, 0.01477, 0.019520000000000003]}
      - {link: c1_bone, location: [0.01573, 0.01159, -0.00043000000000000026]}
      - {link: skull, location: [0.0098, 0.0036, 0.015960000000000002]}
  - name: long_col_c1c5_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [0.00102, 0.0238, 0.01704]}
      - {link: c4_bone, location: [0.006189999999999999, 0.0207, 0.019209999999999998]}
      - {link: c2_bone, location: [0.011959999999999998, 0.01365, 0.01282]}
      - {link: c1_bone, location: [0.0148, 0.0062, 0.0012999999999999995]}
  - name: long_col_c1thx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.00138, 0.0037, -0.05796]}
      - {link: c7_bone, location: [0.01636, 0.004, 0.006755000000000001]}
      - {link: c6_bone, location: [0.013721, 0.00402, 0.0063750000000000005]}
      - {link: c5_bone, location: [0.01661, 0.0039, 0.010429999999999998]}
      - {link: c4_bone, location: [0.01703, 0.00379, 0.01503]}
      - {link: c3_bone, location: [0.017410000000000002, 0.00368, 0.015050000000000001]}
      - {link: c2_bone, location: [0.01579, 0.00356, 0.02096]}
      - {link: c1_bone, location: [0.0158, 0.0031, 0.0012999999999999995]}
  - name: long_col_c5thx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.00511, 0.01778, -0.00347]}
      - {link: c7_bone, location: [0.00427, 0.01979, 0.012965]}
      - {link: c6_bone, location: [0.0001910000000000002, 0.02216, 0.011195]}
      - {link: c5_bone, location: [0.00102, 0.0238, 0.01704]}
  - name: longissi_cap_sklc6_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.017589, 0.02759, 0.019215]}
      - {link: skull, location: [-0.0344, 0.055, 0.005100000000000007]}
  - name: longissi_cerv_c4thx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.0338, 0.0279, 0.0117]}
      - {link: c4_bone, location: [-0.01211, 0.0261, 0.023289999999999998]}
  - name: obl_cap_inf_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c2_bone, location: [-0.0418, 0.00547, 0.00476]}
      - {link: c1_bone, location: [-0.012490000000000001, 0.03791, -3.000000000000008e-05]}
  - name: obl_cap_sup_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c1_bone, location: [-0.007400000000000004, 0.042, 0.00033]}
      - {link: skull, location: [-0.04758, 0.03818, 0.009309999999999999]}
  - name: rectcap_post_maj_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c2_bone, location: [-0.0418, 0.0024, 0.00476]}
      - {link: skull, location: [-0.0604, 0.023, 0.009000000000000008]}
  - name: rectcap_post_min_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c1_bone, location: [-0.04238, 0.0061, -0.00262]}
      - {link: skull, location: [-0.0667, 0.0145, 0.009000000000000008]}
  - name: scalenus_ant_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.02611, 0.0529, -0.02884]}
      - {link: c4_bone, location: [0.00211, 0.02323, 0.01962]}
  - name: scalenus_med_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.01352, 0.0627, -0.01797]}
      - {link: c3_bone, location: [-0.01373, 0.02119, 0.01883]}
  - name: scalenus_post_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.01112, 0.1062, -0.0486]}
      - {link: c5_bone, location: [-0.00887, 0.0257, 0.021859999999999997]}
  - name: semi_cap_sklc5_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [-0.01498, 0.0235, 0.01969]}
      - {link: skull, location: [-0.07441, 0.018, 0.020000000000000004]}
  - name: semi_cap_sklthx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03789, 0.0347, 0.01602]}
      - {link: skull, location: [-0.07671, 0.0111, 0.020000000000000004]}
  - name: semi_cerv_c3thx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.04146, 0.02607, -0.01133]}
      - {link: c3_bone, location: [-0.04535, 0.0024, 0.0058]}
  - name: splen_cap_sklc6_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.058019, 0.00305, 0.020534999999999998]}
      - {link: skull, location: [-0.06164, 0.044, 0.019180000000000003]}
  - name: splen_cap_sklthx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.05634, 0.003, -0.02228]}
      - {link: skull, location: [-0.04016, 0.05423, 0.01100000000000001]}
  - name: splen_cerv_c3thx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.08098, 0.0041, -0.09908]}
      - {link: c3_bone, location: [-0.012580000000000001, 0.02365, 0.01907]}
  - name: stern_mast_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.0468, 0.0096, -0.0344]}
      - {link: skull, location: [-0.0051, 0.0643, 0.006930000000000006]}
  - name: supmult_c4_5_c2_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [-0.01908, 0.02297, 0.028089999999999997]}
      - {link: c2_bone, location: [-0.038439999999999995, 0.00489, -0.00012000000000000031]}
  - name: supmult_c5_6_c2_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.020969, 0.02512, 0.024845]}
      - {link: c2_bone, location: [-0.03938, 0.00471, 0.0007400000000000011]}
  - name: supmult_c5_6_c2_left_2
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c7_bone, location: [-0.01901, 0.02668, 0.026765]}
      - {link: c2_bone, location: [-0.03941, 0.0047, 0.0007699999999999999]}
  - name: supmult_t1_c4_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03623, 0.03185, 0.01225]}
      - {link: c4_bone, location: [-0.03543, 0.00449, 0.01253]}
  - name: supmult_t1_c5_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03505, 0.02985, 0.01008]}
      - {link: c5_bone, location: [-0.04116, 0.00507, 0.01798]}
  - name: supmult_t2_c6_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.04129, 0.02764, -0.01]}
      - {link: c6_bone, location: [-0.046459, 0.00491, 0.015195]}
  - name: trap_acr_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.01289, 0.17634, -0.00816]}
      - {link: c7_bone, location: [-0.05454, 0.00305, 0.024655]}
  - name: trap_cl_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.0063, 0.1089, -0.0028]}
      - {link: skull, location: [-0.08031, 0.01324, 0.026040000000000008]}
operational_spaces:
  - name: head
    type: position                  # the centre of the skull (its centre of mass), world frame
    link: skull
    offset: [0, 0, 0.1]
    axes: xyz
