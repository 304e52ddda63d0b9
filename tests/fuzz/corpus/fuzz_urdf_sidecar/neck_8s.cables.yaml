# trispace URDF sidecar (docs/urdf.md): what the URDF cannot say about its robot
name: 8S_neck
gravity: [0, 0, -9.81]
joints:
  c7_bone_q1: {q_initial: 0}
  c7_bone_q2: {q_initial: 0}
  c7_bone_q3: {q_initial: 0}
  c6_bone_q1: {q_initial: 0}
  c6_bone_q2: {q_initial: 0}
  c6_bone_q3: {q_initial: 0}
  c5_bone_q1: {q_initial: 0}
  c5_bone_q2: {q_initial: 0}
  c5_bone_q3: {q_initial: 0}
  c4_bone_q1: {q_initial: 0}
  c4_bone_q2: {q_initial: 0}
  c4_bone_q3: {q_initial: 0}
  c3_bone_q1: {q_initial: 0}
  c3_bone_q2: {q_initial: 0}
  c3_bone_q3: {q_initial: 0}
  c2_bone_q1: {q_initial: 0}
  c2_bone_q2: {q_initial: 0}
  c2_bone_q3: {q_initial: 0}
  c1_bone_q1: {q_initial: 0}
  c1_bone_q2: {q_initial: 0}
  c1_bone_q3: {q_initial: 0}
  skull_q1: {q_initial: 0}
  skull_q2: {q_initial: 0}
  skull_q3: {q_initial: 0}
links:
  c7_bone: {end: [0.006416, 0, 0.018035]}
  c6_bone: {end: [0.000430999999999999, 0, 0.013815]}
  c5_bone: {end: [0.00276, 0, 0.0156]}
  c4_bone: {end: [0.0023, 0, 0.0181]}
  c3_bone: {end: [0.000540000000000001, 0, 0.01408]}
  c2_bone: {end: [0.00146, 0, 0.03251]}
  c1_bone: {end: [0.000899999999999998, 0, 0.0114]}
  skull: {end: [0, 0, 0.2]}
cables:
  - name: cleid_mast_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.039579999999999997, -0.057200000000000001, -0.020580000000000001]}
      - {link: skull, location: [-0.0051000000000000004, -0.064299999999999996, 0.0069300000000000056]}
  - name: cleid_occ_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.039579999999999997, -0.057200000000000001, -0.020580000000000001]}
      - {link: skull, location: [-0.035000000000000003, -0.066400000000000001, 0.023000000000000007]}
  - name: deepmult_c4_5_c2_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [-0.018839999999999999, -0.020959999999999999, 0.028400000000000002]}
      - {link: c2_bone, location: [-0.02632, -0.0059899999999999997, 0.0062600000000000008]}
  - name: deepmult_c5_6_c3_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.021009, -0.023599999999999999, 0.025094999999999999]}
      - {link: c3_bone, location: [-0.026069999999999999, -0.00611, 0.0057800000000000004]}
  - name: deepmult_c6_7_c4_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c7_bone, location: [-0.019619999999999999, -0.025080000000000002, 0.026685]}
      - {link: c4_bone, location: [-0.026630000000000001, -0.0064999999999999997, 0.011559999999999999]}
  - name: deepmult_t1_c5_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.035540000000000002, -0.03082, 0.012789999999999999]}
      - {link: c5_bone, location: [-0.033480000000000003, -0.0057800000000000004, 0.018270000000000002]}
  - name: deepmult_t1_c6_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.034509999999999999, -0.028979999999999999, 0.0095899999999999996]}
      - {link: c6_bone, location: [-0.036978999999999998, -0.00579, 0.014874999999999999]}
  - name: deepmult_t2_c7_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.041349999999999998, -0.027709999999999999, -0.01022]}
      - {link: c7_bone, location: [-0.03381, -0.00579, 0.017895000000000001]}
  - name: iliocost_cerv_c5rib_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.036240000000000001, -0.040349999999999997, 0.01508]}
      - {link: c5_bone, location: [-0.01507, -0.025999999999999999, 0.020729999999999998]}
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
      - {link: c4_bone, location: [0.0014999999999999996, -0.024199999999999999, 0.023359999999999999]}
      - {link: c3_bone, location: [0.00726, -0.018970000000000001, 0.019110000000000002]}
      - {link: c2_bone, location: [0.011769999999999999, -0.01477, 0.019520000000000003]}
      - {link: c1_bone, location: [0.015730000000000001, -0.01159, -0.00043000000000000026]}
      - {link: skull, location: [0.0097999999999999997, -0.0035999999999999999, 0.015960000000000002]}
  - name: long_col_c1c5_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [0.0010200000000000001, -0.023800000000000002, 0.01704]}
      - {link: c4_bone, location: [0.0061899999999999993, -0.0207, 0.019209999999999998]}
      - {link: c2_bone, location: [0.011959999999999998, -0.013650000000000001, 0.01282]}
      - {link: c1_bone, location: [0.014800000000000001, -0.0061999999999999998, 0.0012999999999999995]}
  - name: long_col_c1thx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.0013799999999999999, -0.0037000000000000002, -0.057959999999999998]}
      - {link: c7_bone, location: [0.01636, -0.0040000000000000001, 0.0067550000000000006]}
      - {link: c6_bone, location: [0.013721000000000001, -0.0040200000000000001, 0.0063750000000000005]}
      - {link: c5_bone, location: [0.01661, -0.0038999999999999998, 0.010429999999999998]}
      - {link: c4_bone, location: [0.01703, -0.00379, 0.01503]}
      - {link: c3_bone, location: [0.017410000000000002, -0.0036800000000000001, 0.015050000000000001]}
      - {link: c2_bone, location: [0.015789999999999998, -0.0035599999999999998, 0.020959999999999999]}
      - {link: c1_bone, location: [0.015800000000000002, -0.0030999999999999999, 0.0012999999999999995]}
  - name: long_col_c5thx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.00511, -0.017780000000000001, -0.00347]}
      - {link: c7_bone, location: [0.0042700000000000004, -0.019789999999999999, 0.012965000000000001]}
      - {link: c6_bone, location: [0.0001910000000000002, -0.022159999999999999, 0.011195]}
      - {link: c5_bone, location: [0.0010200000000000001, -0.023800000000000002, 0.01704]}
  - name: longissi_cap_sklc6_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.017589, -0.02759, 0.019214999999999999]}
      - {link: skull, location: [-0.0344, -0.055, 0.0051000000000000073]}
  - name: longissi_cerv_c4thx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.033799999999999997, -0.027900000000000001, 0.0117]}
      - {link: c4_bone, location: [-0.012109999999999999, -0.026100000000000002, 0.023289999999999998]}
  - name: obl_cap_inf_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c2_bone, location: [-0.041799999999999997, -0.00547, 0.0047600000000000003]}
      - {link: c1_bone, location: [-0.012490000000000001, -0.037909999999999999, -3.0000000000000079e-05]}
  - name: obl_cap_sup_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c1_bone, location: [-0.0074000000000000038, -0.042000000000000003, 0.00033]}
      - {link: skull, location: [-0.047579999999999997, -0.038179999999999999, 0.0093099999999999988]}
  - name: rectcap_post_maj_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c2_bone, location: [-0.041799999999999997, -0.0023999999999999998, 0.0047600000000000003]}
      - {link: skull, location: [-0.060400000000000002, -0.023, 0.009000000000000008]}
  - name: rectcap_post_min_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c1_bone, location: [-0.042380000000000001, -0.0061000000000000004, -0.0026199999999999999]}
      - {link: skull, location: [-0.066699999999999995, -0.014500000000000001, 0.009000000000000008]}
  - name: scalenus_ant_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.026110000000000001, -0.052900000000000003, -0.028840000000000001]}
      - {link: c4_bone, location: [0.0021099999999999999, -0.023230000000000001, 0.019619999999999999]}
  - name: scalenus_med_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.013520000000000001, -0.062700000000000006, -0.01797]}
      - {link: c3_bone, location: [-0.013729999999999999, -0.021190000000000001, 0.01883]}
  - name: scalenus_post_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.01112, -0.1062, -0.048599999999999997]}
      - {link: c5_bone, location: [-0.0088699999999999994, -0.025700000000000001, 0.021859999999999997]}
  - name: semi_cap_sklc5_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [-0.01498, -0.0235, 0.019689999999999999]}
      - {link: skull, location: [-0.074410000000000004, -0.017999999999999999, 0.020000000000000004]}
  - name: semi_cap_sklthx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03789, -0.034700000000000002, 0.01602]}
      - {link: skull, location: [-0.07671, -0.0111, 0.020000000000000004]}
  - name: semi_cerv_c3thx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.041459999999999997, -0.026069999999999999, -0.01133]}
      - {link: c3_bone, location: [-0.045350000000000001, -0.0023999999999999998, 0.0057999999999999996]}
  - name: splen_cap_sklc6_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.058019000000000001, -0.0030500000000000002, 0.020534999999999998]}
      - {link: skull, location: [-0.06164, -0.043999999999999997, 0.019180000000000003]}
  - name: splen_cap_sklthx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.056340000000000001, -0.0030000000000000001, -0.022280000000000001]}
      - {link: skull, location: [-0.040160000000000001, -0.05423, 0.01100000000000001]}
  - name: splen_cerv_c3thx_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.080979999999999996, -0.0041000000000000003, -0.099080000000000001]}
      - {link: c3_bone, location: [-0.012580000000000001, -0.023650000000000001, 0.01907]}
  - name: stern_mast_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.046800000000000001, -0.0095999999999999992, -0.0344]}
      - {link: skull, location: [-0.0051000000000000004, -0.064299999999999996, 0.0069300000000000056]}
  - name: supmult_c4_5_c2_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [-0.01908, -0.022970000000000001, 0.028089999999999997]}
      - {link: c2_bone, location: [-0.038439999999999995, -0.0048900000000000002, -0.00012000000000000031]}
  - name: supmult_c5_6_c2_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.020969000000000002, -0.02512, 0.024844999999999999]}
      - {link: c2_bone, location: [-0.039379999999999998, -0.0047099999999999998, 0.00074000000000000107]}
  - name: supmult_c5_6_c2_right_2
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c7_bone, location: [-0.019009999999999999, -0.026679999999999999, 0.026765000000000001]}
      - {link: c2_bone, location: [-0.039410000000000001, -0.0047000000000000002, 0.00076999999999999985]}
  - name: supmult_t1_c4_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.036229999999999998, -0.031850000000000003, 0.01225]}
      - {link: c4_bone, location: [-0.035430000000000003, -0.0044900000000000001, 0.012529999999999999]}
  - name: supmult_t1_c5_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.035049999999999998, -0.029850000000000002, 0.01008]}
      - {link: c5_bone, location: [-0.041160000000000002, -0.0050699999999999999, 0.017979999999999999]}
  - name: supmult_t2_c6_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.04129, -0.027640000000000001, -0.01]}
      - {link: c6_bone, location: [-0.046459, -0.0049100000000000003, 0.015195]}
  - name: trap_acr_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.01289, -0.17634, -0.0081600000000000006]}
      - {link: c7_bone, location: [-0.054539999999999998, -0.0030500000000000002, 0.024655]}
  - name: trap_cl_right
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.0063, -0.1089, -0.0028]}
      - {link: skull, location: [-0.080310000000000006, -0.01324, 0.026040000000000008]}
  - name: cleid_mast_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.039579999999999997, 0.057200000000000001, -0.020580000000000001]}
      - {link: skull, location: [-0.0051000000000000004, 0.064299999999999996, 0.0069300000000000056]}
  - name: cleid_occ_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.039579999999999997, 0.057200000000000001, -0.020580000000000001]}
      - {link: skull, location: [-0.035000000000000003, 0.066400000000000001, 0.023000000000000007]}
  - name: deepmult_c4_5_c2_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [-0.018839999999999999, 0.020959999999999999, 0.028400000000000002]}
      - {link: c2_bone, location: [-0.02632, 0.0059899999999999997, 0.0062600000000000008]}
  - name: deepmult_c5_6_c3_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.021009, 0.023599999999999999, 0.025094999999999999]}
      - {link: c3_bone, location: [-0.026069999999999999, 0.00611, 0.0057800000000000004]}
  - name: deepmult_c6_7_c4_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c7_bone, location: [-0.019619999999999999, 0.025080000000000002, 0.026685]}
      - {link: c4_bone, location: [-0.026630000000000001, 0.0064999999999999997, 0.011559999999999999]}
  - name: deepmult_t1_c5_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.035540000000000002, 0.03082, 0.012789999999999999]}
      - {link: c5_bone, location: [-0.033480000000000003, 0.0057800000000000004, 0.018270000000000002]}
  - name: deepmult_t1_c6_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.034509999999999999, 0.028979999999999999, 0.0095899999999999996]}
      - {link: c6_bone, location: [-0.036978999999999998, 0.00579, 0.014874999999999999]}
  - name: deepmult_t2_c7_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.041349999999999998, 0.027709999999999999, -0.01022]}
      - {link: c7_bone, location: [-0.03381, 0.00579, 0.017895000000000001]}
  - name: iliocost_cerv_c5rib_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.036240000000000001, 0.040349999999999997, 0.01508]}
      - {link: c5_bone, location: [-0.01507, 0.025999999999999999, 0.020729999999999998]}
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
      - {link: c4_bone, location: [0.0014999999999999996, 0.024199999999999999, 0.023359999999999999]}
      - {link: c3_bone, location: [0.00726, 0.018970000000000001, 0.019110000000000002]}
      - {link: c2_bone, location: [0.011769999999999999, 0.01477, 0.019520000000000003]}
      - {link: c1_bone, location: [0.015730000000000001, 0.01159, -0.00043000000000000026]}
      - {link: skull, location: [0.0097999999999999997, 0.0035999999999999999, 0.015960000000000002]}
  - name: long_col_c1c5_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [0.0010200000000000001, 0.023800000000000002, 0.01704]}
      - {link: c4_bone, location: [0.0061899999999999993, 0.0207, 0.019209999999999998]}
      - {link: c2_bone, location: [0.011959999999999998, 0.013650000000000001, 0.01282]}
      - {link: c1_bone, location: [0.014800000000000001, 0.0061999999999999998, 0.0012999999999999995]}
  - name: long_col_c1thx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.0013799999999999999, 0.0037000000000000002, -0.057959999999999998]}
      - {link: c7_bone, location: [0.01636, 0.0040000000000000001, 0.0067550000000000006]}
      - {link: c6_bone, location: [0.013721000000000001, 0.0040200000000000001, 0.0063750000000000005]}
      - {link: c5_bone, location: [0.01661, 0.0038999999999999998, 0.010429999999999998]}
      - {link: c4_bone, location: [0.01703, 0.00379, 0.01503]}
      - {link: c3_bone, location: [0.017410000000000002, 0.0036800000000000001, 0.015050000000000001]}
      - {link: c2_bone, location: [0.015789999999999998, 0.0035599999999999998, 0.020959999999999999]}
      - {link: c1_bone, location: [0.015800000000000002, 0.0030999999999999999, 0.0012999999999999995]}
  - name: long_col_c5thx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.00511, 0.017780000000000001, -0.00347]}
      - {link: c7_bone, location: [0.0042700000000000004, 0.019789999999999999, 0.012965000000000001]}
      - {link: c6_bone, location: [0.0001910000000000002, 0.022159999999999999, 0.011195]}
      - {link: c5_bone, location: [0.0010200000000000001, 0.023800000000000002, 0.01704]}
  - name: longissi_cap_sklc6_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.017589, 0.02759, 0.019214999999999999]}
      - {link: skull, location: [-0.0344, 0.055, 0.0051000000000000073]}
  - name: longissi_cerv_c4thx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.033799999999999997, 0.027900000000000001, 0.0117]}
      - {link: c4_bone, location: [-0.012109999999999999, 0.026100000000000002, 0.023289999999999998]}
  - name: obl_cap_inf_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c2_bone, location: [-0.041799999999999997, 0.00547, 0.0047600000000000003]}
      - {link: c1_bone, location: [-0.012490000000000001, 0.037909999999999999, -3.0000000000000079e-05]}
  - name: obl_cap_sup_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c1_bone, location: [-0.0074000000000000038, 0.042000000000000003, 0.00033]}
      - {link: skull, location: [-0.047579999999999997, 0.038179999999999999, 0.0093099999999999988]}
  - name: rectcap_post_maj_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c2_bone, location: [-0.041799999999999997, 0.0023999999999999998, 0.0047600000000000003]}
      - {link: skull, location: [-0.060400000000000002, 0.023, 0.009000000000000008]}
  - name: rectcap_post_min_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c1_bone, location: [-0.042380000000000001, 0.0061000000000000004, -0.0026199999999999999]}
      - {link: skull, location: [-0.066699999999999995, 0.014500000000000001, 0.009000000000000008]}
  - name: scalenus_ant_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.026110000000000001, 0.052900000000000003, -0.028840000000000001]}
      - {link: c4_bone, location: [0.0021099999999999999, 0.023230000000000001, 0.019619999999999999]}
  - name: scalenus_med_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.013520000000000001, 0.062700000000000006, -0.01797]}
      - {link: c3_bone, location: [-0.013729999999999999, 0.021190000000000001, 0.01883]}
  - name: scalenus_post_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.01112, 0.1062, -0.048599999999999997]}
      - {link: c5_bone, location: [-0.0088699999999999994, 0.025700000000000001, 0.021859999999999997]}
  - name: semi_cap_sklc5_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [-0.01498, 0.0235, 0.019689999999999999]}
      - {link: skull, location: [-0.074410000000000004, 0.017999999999999999, 0.020000000000000004]}
  - name: semi_cap_sklthx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.03789, 0.034700000000000002, 0.01602]}
      - {link: skull, location: [-0.07671, 0.0111, 0.020000000000000004]}
  - name: semi_cerv_c3thx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.041459999999999997, 0.026069999999999999, -0.01133]}
      - {link: c3_bone, location: [-0.045350000000000001, 0.0023999999999999998, 0.0057999999999999996]}
  - name: splen_cap_sklc6_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.058019000000000001, 0.0030500000000000002, 0.020534999999999998]}
      - {link: skull, location: [-0.06164, 0.043999999999999997, 0.019180000000000003]}
  - name: splen_cap_sklthx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.056340000000000001, 0.0030000000000000001, -0.022280000000000001]}
      - {link: skull, location: [-0.040160000000000001, 0.05423, 0.01100000000000001]}
  - name: splen_cerv_c3thx_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.080979999999999996, 0.0041000000000000003, -0.099080000000000001]}
      - {link: c3_bone, location: [-0.012580000000000001, 0.023650000000000001, 0.01907]}
  - name: stern_mast_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.046800000000000001, 0.0095999999999999992, -0.0344]}
      - {link: skull, location: [-0.0051000000000000004, 0.064299999999999996, 0.0069300000000000056]}
  - name: supmult_c4_5_c2_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c5_bone, location: [-0.01908, 0.022970000000000001, 0.028089999999999997]}
      - {link: c2_bone, location: [-0.038439999999999995, 0.0048900000000000002, -0.00012000000000000031]}
  - name: supmult_c5_6_c2_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c6_bone, location: [-0.020969000000000002, 0.02512, 0.024844999999999999]}
      - {link: c2_bone, location: [-0.039379999999999998, 0.0047099999999999998, 0.00074000000000000107]}
  - name: supmult_c5_6_c2_left_2
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: c7_bone, location: [-0.019009999999999999, 0.026679999999999999, 0.026765000000000001]}
      - {link: c2_bone, location: [-0.039410000000000001, 0.0047000000000000002, 0.00076999999999999985]}
  - name: supmult_t1_c4_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.036229999999999998, 0.031850000000000003, 0.01225]}
      - {link: c4_bone, location: [-0.035430000000000003, 0.0044900000000000001, 0.012529999999999999]}
  - name: supmult_t1_c5_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.035049999999999998, 0.029850000000000002, 0.01008]}
      - {link: c5_bone, location: [-0.041160000000000002, 0.0050699999999999999, 0.017979999999999999]}
  - name: supmult_t2_c6_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.04129, 0.027640000000000001, -0.01]}
      - {link: c6_bone, location: [-0.046459, 0.0049100000000000003, 0.015195]}
  - name: trap_acr_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [-0.01289, 0.17634, -0.0081600000000000006]}
      - {link: c7_bone, location: [-0.054539999999999998, 0.0030500000000000002, 0.024655]}
  - name: trap_cl_left
    f_min: 0.001
    f_max: 1000
    attachments:
      - {link: base, location: [0.0063, 0.1089, -0.0028]}
      - {link: skull, location: [-0.080310000000000006, 0.01324, 0.026040000000000008]}
operational_spaces:
  - name: head
    type: position
    link: skull
    offset: [0, 0, 0.10000000000000001]
    axes: xyz
