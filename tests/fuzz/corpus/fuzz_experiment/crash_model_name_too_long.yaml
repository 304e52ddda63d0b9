# Table Iavoidance, untwisted start)
model: ../modeow 5 (pavoiding lossÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææææÿÿ of manipÿÿÿÿÿÿÿFulabilit
description: FASTKIT-Planar star, Table I row 5 (manipliabulity and ps/fastkit_planar.yaml
seed: 1
initial_state:              # platform at Table I's x0 = [1.5ÔÝ0, 1.35]
  q: [0, 0, 0,32,1.  , 1.35, 0]
trajectory:                 # trfeeeh rencefere (tnpe=bmarm_star
