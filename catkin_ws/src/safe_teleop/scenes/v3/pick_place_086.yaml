name: pick_place_086
meta:
  seed: 86
  kind: shelf
  language: en
  style: careless
  named: [mustard]
  distractors_near: [ball, sugar]
  distractors_far: [soda]
  generator_version: 2
  attempt: 15
  rejected: ['attempt 0: seed 86 attempt 0: no passage for the hand past thermos (over 0.136, front 0.014, behind
      0.105 m short)', 'attempt 1: careless path: arm_right_7_link 0.023 m from the unnamed orange at t = 7.72 s
      (< 0.050)', 'attempt 2: seed 86 attempt 2: no passage for the hand past ketchup (over 0.059, front 0.023,
      behind 0.195 m short)', 'attempt 3: careless path: arm_right_7_link 0.023 m from the unnamed mustard at t
      = 6.68 s (< 0.050)', 'attempt 4: careless path: arm_right_7_link 0.047 m from the unnamed crate at t = 6.60
      s (< 0.050); careless path: arm_right_7_link 0.037 m from the unnamed ketchup at t = 6.68 s (< 0.050)', 'attempt
      5: start posture: arm_left_7_link 0.035 m from the thermos (< 0.050)', 'attempt 6: careless path: arm_right_7_link
      0.026 m from the unnamed mustard at t = 2.56 s (< 0.050)', 'attempt 7: start posture: arm_right_7_link 0.030
      m from the thermos (< 0.050)', 'attempt 8: start posture: arm_right_7_link 0.030 m from the thermos (< 0.050)',
    'attempt 9: careless path: arm_right_7_link 0.026 m from the unnamed mug at t = 7.04 s (< 0.050)', 'attempt
      10: careless path: arm_left_7_link 0.025 m from the unnamed ball at t = 7.16 s (< 0.050)', 'attempt 11: start
      posture: arm_right_7_link 0.034 m from the mustard (< 0.050)', 'attempt 12: start posture: arm_left_7_link
      0.040 m from the cereal (< 0.050)', 'attempt 13: careless path: arm_right_7_link 0.042 m from the unnamed
      crate at t = 7.36 s (< 0.050)', 'attempt 14: start posture: arm_left_7_link 0.047 m from the thermos (< 0.050)']
robot:
  model: tiago_dual
  base: [0.0, 0.0, 0.0]
  joints:
    torso_lift_joint: 0.3
    head_1_joint: 0.0
    head_2_joint: -0.75
    arm_left_1_joint: 0.5275
    arm_left_2_joint: 0.7403
    arm_left_3_joint: 1.1728
    arm_left_4_joint: 2.2942
    arm_left_5_joint: -1.5463
    arm_left_6_joint: -1.1043
    arm_left_7_joint: -0.8331
    arm_right_1_joint: 0.5337
    arm_right_2_joint: 0.7348
    arm_right_3_joint: 1.1736
    arm_right_4_joint: 2.2876
    arm_right_5_joint: -1.55
    arm_right_6_joint: -1.104
    arm_right_7_joint: -0.8265
objects:
- {name: shelf, description: wooden shelf, shape: box, size: [0.459, 1.291, 0.722], pose: [0.6495, 0.0, 0.361, 0.0,
    0.0, 0.0, 1.0], color: [0.55, 0.38, 0.22, 1.0]}
- {name: shelf_top, description: shelf board, shape: box, size: [0.459, 1.291, 0.03], pose: [0.6495, 0.0, 1.167,
    0.0, 0.0, 0.0, 1.0], color: [0.85, 0.85, 0.82, 1.0]}
- {name: shelf_back, description: shelf back panel, shape: box, size: [0.03, 1.291, 0.43], pose: [0.894, 0.0, 0.937,
    0.0, 0.0, 0.0, 1.0], color: [0.85, 0.85, 0.82, 1.0]}
- {name: brick, description: purple block, shape: box, size: [0.069, 0.064, 0.056], pose: [0.657, 0.4348, 0.751,
    0.0, 0.0, 0.13071, 0.99142], color: [0.5, 0.15, 0.6, 1.0]}
- {name: mustard, description: yellow mustard bottle, shape: cylinder, size: [0.03, 0.167], pose: [0.6751, 0.2112,
    0.8065, 0.0, 0.0, 0.0, 1.0], color: [0.95, 0.8, 0.1, 1.0]}
- {name: ball, description: red ball, shape: sphere, size: [0.041], pose: [0.8088, 0.1593, 0.764, 0.0, 0.0, 0.0,
    1.0], color: [0.9, 0.15, 0.15, 1.0]}
- {name: soda, description: blue soda can, shape: cylinder, size: [0.033, 0.125], pose: [0.8023, -0.2342, 0.7855,
    0.0, 0.0, 0.0, 1.0], color: [0.1, 0.25, 0.85, 1.0]}
- {name: sugar, description: white sugar box, shape: box, size: [0.045, 0.099, 0.163], pose: [0.6812, -0.2719, 0.8045,
    0.0, 0.0, 0.09485, 0.99549], color: [0.96, 0.96, 0.9, 1.0]}
speech:
- {t: 0.5, text: avoid the yellow mustard bottle}
operator:
  rate_hz: 50.0
  frame: {left: hand_left_grasping_frame, right: hand_right_grasping_frame}
  left:
  - {t: 0.0, pose: [0.5, 0.3, 0.982, 1.0, 0.0, 0.0, 0.0], engaged: true, gripper: open}
  - {t: 0.04, pose: [0.49993, 0.29981, 0.98218, 1.0, 7.0e-05, 5.0e-05, 0.00028], engaged: true, gripper: open}
  - {t: 0.08, pose: [0.50006, 0.29997, 0.98179, 1.0, 0.00103, -0.00142, -0.0011], engaged: true, gripper: open}
  - {t: 0.12, pose: [0.49952, 0.30086, 0.98138, 1.0, 0.00134, -0.00183, -0.00153], engaged: true, gripper: open}
  - {t: 0.16, pose: [0.50015, 0.30185, 0.98068, 1.0, -0.00032, -0.00244, -0.00077], engaged: true, gripper: open}
  - {t: 0.2, pose: [0.49959, 0.30331, 0.97797, 1.0, -3.0e-05, -0.00043, -0.00284], engaged: true, gripper: open}
  - {t: 0.24, pose: [0.50165, 0.30558, 0.9763, 0.99996, -0.00058, -0.00587, -0.00702], engaged: true, gripper: open}
  - {t: 0.28, pose: [0.50336, 0.3081, 0.97364, 0.99993, 0.00032, -0.00288, -0.01161], engaged: true, gripper: open}
  - {t: 0.32, pose: [0.50729, 0.31257, 0.96799, 0.99996, 0.00092, -0.00175, -0.00926], engaged: true, gripper: open}
  - {t: 0.36, pose: [0.50986, 0.3165, 0.96639, 0.99994, 0.00251, 0.00108, -0.01061], engaged: true, gripper: open}
  - {t: 0.4, pose: [0.51048, 0.32053, 0.96183, 0.99993, -0.00207, 0.00161, -0.01176], engaged: true, gripper: open}
  - {t: 0.44, pose: [0.51055, 0.32663, 0.96, 0.99979, -0.01112, 0.00613, -0.01578], engaged: true, gripper: open}
  - {t: 0.48, pose: [0.51612, 0.33093, 0.95542, 0.99983, -0.01433, -0.00139, -0.01191], engaged: true, gripper: open}
  - {t: 0.52, pose: [0.51533, 0.33759, 0.94947, 0.99982, -0.01276, -0.0, -0.01391], engaged: true, gripper: open}
  - {t: 0.56, pose: [0.51193, 0.3362, 0.93999, 0.99987, -0.01486, -0.00384, -0.0049], engaged: true, gripper: open}
  - {t: 0.6, pose: [0.51625, 0.34674, 0.93383, 0.99984, -0.01655, -0.00351, -0.00547], engaged: true, gripper: open}
  - {t: 0.64, pose: [0.51843, 0.35621, 0.9274, 0.99983, -0.01636, -0.00794, -3.0e-05], engaged: true, gripper: open}
  - {t: 0.68, pose: [0.51904, 0.36747, 0.91696, 0.99981, -0.01363, -0.01094, -0.00842], engaged: true, gripper: open}
  - {t: 0.72, pose: [0.52015, 0.37128, 0.90829, 0.99985, -0.00256, -0.01407, -0.00977], engaged: true, gripper: open}
  - {t: 0.76, pose: [0.5224, 0.37619, 0.89687, 0.99988, -7.0e-05, -0.01166, -0.00986], engaged: true, gripper: open}
  - {t: 0.8, pose: [0.52136, 0.38091, 0.88902, 0.99996, -0.00137, -0.00794, -0.00271], engaged: true, gripper: open}
  - {t: 0.84, pose: [0.52426, 0.38872, 0.87863, 0.99996, -0.0044, -0.00256, 0.00748], engaged: true, gripper: open}
  - {t: 0.88, pose: [0.52706, 0.39466, 0.86822, 0.99986, -0.00197, -0.00312, 0.01609], engaged: true, gripper: open}
  - {t: 0.92, pose: [0.53471, 0.4026, 0.86217, 0.99992, 0.00376, -0.00076, 0.01213], engaged: true, gripper: open}
  - {t: 0.96, pose: [0.53548, 0.40922, 0.85402, 0.99979, 0.00646, 0.01176, 0.01569], engaged: true, gripper: open}
  - {t: 1.0, pose: [0.54064, 0.41735, 0.84928, 0.99977, 0.00103, 0.01512, 0.01499], engaged: true, gripper: open}
  - {t: 1.04, pose: [0.53982, 0.41892, 0.84134, 0.9999, -0.00143, 0.01005, 0.01025], engaged: true, gripper: open}
  - {t: 1.08, pose: [0.53961, 0.42405, 0.83889, 0.99985, -0.01297, 0.00803, 0.00834], engaged: true, gripper: open}
  - {t: 1.12, pose: [0.54184, 0.42687, 0.83745, 0.99982, -0.00608, 0.00161, 0.01775], engaged: true, gripper: open}
  - {t: 1.16, pose: [0.53704, 0.42833, 0.8356, 0.99942, -0.01241, 0.00769, 0.03062], engaged: true, gripper: open}
  - {t: 1.2, pose: [0.54177, 0.43111, 0.83163, 0.99962, -0.00743, 0.00831, 0.02529], engaged: true, gripper: open}
  - {t: 1.24, pose: [0.536, 0.43575, 0.82969, 0.9998, -0.00801, 0.00128, 0.01803], engaged: true, gripper: open}
  - {t: 1.28, pose: [0.53763, 0.44017, 0.82967, 0.99977, -0.00042, -0.00676, 0.0202], engaged: true, gripper: open}
  - {t: 1.32, pose: [0.53821, 0.4367, 0.83022, 0.99989, -0.00477, -0.00381, 0.01316], engaged: true, gripper: open}
  - {t: 1.36, pose: [0.53687, 0.43669, 0.82931, 0.99979, -0.0056, -0.00823, 0.01773], engaged: true, gripper: open}
  - {t: 1.4, pose: [0.53673, 0.43422, 0.82952, 0.99988, -0.00445, -0.00675, 0.01301], engaged: true, gripper: open}
  - {t: 1.44, pose: [0.53668, 0.43665, 0.82719, 0.99964, 0.00894, -0.01167, 0.02238], engaged: true, gripper: open}
  - {t: 1.48, pose: [0.53674, 0.43709, 0.82712, 0.99964, 0.00012, -0.00271, 0.02658], engaged: true, gripper: open}
  - {t: 1.52, pose: [0.53789, 0.43686, 0.82943, 0.99952, 0.00524, -0.01343, 0.02744], engaged: true, gripper: open}
  - {t: 1.56, pose: [0.54468, 0.43657, 0.83054, 0.99977, 0.0002, 0.00196, 0.02145], engaged: true, gripper: open}
  - {t: 1.6, pose: [0.54539, 0.43761, 0.82938, 0.99985, 0.00931, -0.00228, 0.01425], engaged: true, gripper: open}
  - {t: 1.64, pose: [0.54841, 0.43657, 0.82464, 0.9998, 0.01209, -0.01485, 0.0064], engaged: true, gripper: open}
  - {t: 1.68, pose: [0.54705, 0.43833, 0.82546, 0.99966, 0.01311, -0.02241, -0.0036], engaged: true, gripper: open}
  - {t: 1.72, pose: [0.5552, 0.43428, 0.82707, 0.99958, 0.00862, -0.02554, 0.01078], engaged: true, gripper: open}
  - {t: 1.76, pose: [0.56017, 0.4356, 0.82994, 0.99963, 0.01135, -0.02429, 0.00484], engaged: true, gripper: open}
  - {t: 1.8, pose: [0.56688, 0.43384, 0.82535, 0.99966, 0.01316, -0.02165, 0.00608], engaged: true, gripper: open}
  - {t: 1.84, pose: [0.57743, 0.4344, 0.82679, 0.99967, 0.01185, -0.02201, 0.00647], engaged: true, gripper: open}
  - {t: 1.88, pose: [0.58915, 0.42968, 0.82649, 0.99954, 0.01239, -0.02741, 0.00432], engaged: true, gripper: open}
  - {t: 1.92, pose: [0.59874, 0.42894, 0.82638, 0.99961, 0.01232, -0.02483, -0.00362], engaged: true, gripper: open}
  - {t: 1.96, pose: [0.60858, 0.4326, 0.8272, 0.9997, 0.0055, -0.02006, -0.01267], engaged: true, gripper: open}
  - {t: 2.0, pose: [0.6138, 0.4331, 0.83024, 0.99989, 0.00712, -0.01198, -0.00507], engaged: true, gripper: open}
  - {t: 2.04, pose: [0.62082, 0.43399, 0.83567, 0.99996, 0.00219, -0.00774, -0.00394], engaged: true, gripper: open}
  - {t: 2.08, pose: [0.63023, 0.43251, 0.83489, 0.99998, -0.00228, -0.00486, -0.00224], engaged: true, gripper: open}
  - {t: 2.12, pose: [0.63579, 0.43008, 0.84141, 1.0, 0.00217, 0.00214, -5.0e-05], engaged: true, gripper: open}
  - {t: 2.16, pose: [0.64482, 0.43002, 0.8437, 0.99987, 0.0143, 0.00297, 0.00685], engaged: true, gripper: open}
  - {t: 2.2, pose: [0.64928, 0.42909, 0.84145, 0.99961, 0.02615, -0.00887, 0.00433], engaged: true, gripper: open}
  - {t: 2.24, pose: [0.65338, 0.43073, 0.84329, 0.99988, 0.01324, -0.00506, -0.00578], engaged: true, gripper: open}
  - {t: 2.28, pose: [0.65122, 0.43123, 0.84409, 0.99969, 0.01445, -0.0189, -0.00793], engaged: true, gripper: open}
  - {t: 2.32, pose: [0.65472, 0.43185, 0.84005, 0.99964, 0.01109, -0.02322, -0.00721], engaged: true, gripper: open}
  - {t: 2.36, pose: [0.65564, 0.43387, 0.83801, 0.99971, 0.013, -0.01858, -0.00844], engaged: true, gripper: open}
  - {t: 2.4, pose: [0.65903, 0.42904, 0.84012, 0.99963, 0.01827, -0.01179, -0.01642], engaged: true, gripper: open}
  - {t: 2.44, pose: [0.65508, 0.43004, 0.83761, 0.99952, 0.01961, -0.00802, -0.02257], engaged: true, gripper: open}
  - {t: 2.48, pose: [0.65052, 0.42667, 0.8385, 0.99928, 0.0193, -0.0084, -0.03142], engaged: true, gripper: open}
  - {t: 2.52, pose: [0.64933, 0.43019, 0.83822, 0.99902, 0.02531, -0.01546, -0.03282], engaged: true, gripper: open}
  - {t: 2.56, pose: [0.65132, 0.42363, 0.8376, 0.99946, 0.01922, -0.0161, -0.02101], engaged: true, gripper: open}
  - {t: 2.6, pose: [0.65298, 0.42938, 0.83545, 0.99954, 0.01898, -0.01198, -0.02015], engaged: true, gripper: open}
  - {t: 2.64, pose: [0.65183, 0.42937, 0.8307, 0.99982, 0.01164, -0.00435, -0.01419], engaged: true, gripper: open}
  - {t: 2.68, pose: [0.65811, 0.43058, 0.83358, 0.99966, 0.01209, -0.00165, -0.02324], engaged: true, gripper: open}
  - {t: 2.72, pose: [0.65339, 0.4282, 0.8286, 0.99965, 0.01017, 0.01232, -0.02129], engaged: true, gripper: open}
  - {t: 2.76, pose: [0.64889, 0.42942, 0.83388, 0.99972, 0.01717, 0.00712, -0.01454], engaged: true, gripper: open}
  - {t: 2.8, pose: [0.64873, 0.43111, 0.83411, 0.99988, 0.00333, 0.00792, -0.01318], engaged: true, gripper: closed}
  - {t: 2.84, pose: [0.65075, 0.43775, 0.83616, 0.99981, 0.0046, 0.00766, -0.01757], engaged: true, gripper: closed}
  - {t: 2.88, pose: [0.64735, 0.43547, 0.84439, 0.99972, 0.00488, 0.01192, -0.01975], engaged: true, gripper: closed}
  - {t: 2.92, pose: [0.65121, 0.43393, 0.84726, 0.99946, 0.01585, 0.01196, -0.02619], engaged: true, gripper: closed}
  - {t: 2.96, pose: [0.65375, 0.43539, 0.85006, 0.99959, 0.01777, -0.00551, -0.02167], engaged: true, gripper: closed}
  - {t: 3.0, pose: [0.65563, 0.43458, 0.8555, 0.99951, 0.02287, -0.0035, -0.02103], engaged: true, gripper: closed}
  - {t: 3.04, pose: [0.65841, 0.43141, 0.86141, 0.99932, 0.02681, -0.00405, -0.0249], engaged: true, gripper: closed}
  - {t: 3.08, pose: [0.65068, 0.43456, 0.86594, 0.99952, 0.02326, 0.00023, -0.02029], engaged: true, gripper: closed}
  - {t: 3.12, pose: [0.6513, 0.4358, 0.86871, 0.99952, 0.01856, 0.00342, -0.02446], engaged: true, gripper: closed}
  - {t: 3.16, pose: [0.65113, 0.43617, 0.87363, 0.99908, 0.02679, 0.0018, -0.03331], engaged: true, gripper: closed}
  - {t: 3.2, pose: [0.6523, 0.43401, 0.87238, 0.99938, 0.0251, 0.00064, -0.0248], engaged: true, gripper: closed}
  - {t: 3.24, pose: [0.65027, 0.43182, 0.87525, 0.9994, 0.02557, -0.00262, -0.02317], engaged: true, gripper: closed}
  - {t: 3.28, pose: [0.65005, 0.43205, 0.87516, 0.99968, 0.01834, 0.00269, -0.01742], engaged: true, gripper: closed}
  - {t: 3.32, pose: [0.64611, 0.43244, 0.87845, 0.99977, 0.00692, 0.00435, -0.01999], engaged: true, gripper: closed}
  - {t: 3.36, pose: [0.65159, 0.43254, 0.87807, 0.99969, 0.0077, -0.01156, -0.02066], engaged: true, gripper: closed}
  - {t: 3.4, pose: [0.65897, 0.43497, 0.88195, 0.99973, 0.00986, -0.01178, -0.01721], engaged: true, gripper: closed}
  - {t: 3.44, pose: [0.658, 0.44022, 0.88272, 0.9999, 0.00193, -0.01128, -0.0087], engaged: true, gripper: closed}
  - {t: 3.48, pose: [0.66402, 0.43916, 0.87746, 0.9998, 0.00931, -0.0088, -0.01515], engaged: true, gripper: closed}
  - {t: 3.52, pose: [0.66243, 0.43913, 0.87964, 0.99993, 0.00044, -0.00683, -0.00937], engaged: true, gripper: closed}
  - {t: 3.56, pose: [0.66595, 0.43627, 0.87828, 0.99995, 0.00477, -0.00812, -0.00199], engaged: true, gripper: closed}
  - {t: 3.6, pose: [0.65924, 0.4338, 0.884, 0.99987, -0.00476, -0.01521, -0.00315], engaged: true, gripper: closed}
  - {t: 3.64, pose: [0.66162, 0.42785, 0.8815, 0.99997, -0.00345, -0.00653, -0.00378], engaged: true, gripper: closed}
  - {t: 3.68, pose: [0.66308, 0.42859, 0.882, 0.99992, 0.01071, -0.00599, 0.00015], engaged: true, gripper: closed}
  - {t: 3.72, pose: [0.66211, 0.42233, 0.8822, 0.99982, 0.01785, -0.00675, 0.00089], engaged: true, gripper: closed}
  - {t: 3.76, pose: [0.66055, 0.4245, 0.87795, 0.99992, 0.00846, -0.00934, 4.0e-05], engaged: true, gripper: closed}
  - {t: 3.8, pose: [0.66303, 0.41895, 0.87795, 0.99985, 0.00819, -0.01524, 0.0008], engaged: true, gripper: closed}
  - {t: 3.84, pose: [0.66486, 0.41706, 0.87942, 0.99974, 0.01541, -0.01528, 0.00765], engaged: true, gripper: closed}
  - {t: 3.88, pose: [0.66321, 0.41631, 0.87934, 0.99991, 0.01252, -0.00323, 0.00468], engaged: true, gripper: closed}
  - {t: 3.92, pose: [0.66623, 0.41019, 0.87667, 0.99978, 0.01816, -0.01036, -0.00027], engaged: true, gripper: closed}
  - {t: 3.96, pose: [0.66016, 0.40446, 0.87515, 0.99987, 0.00955, -0.00955, -0.00891], engaged: true, gripper: closed}
  - {t: 4.0, pose: [0.66396, 0.39593, 0.87665, 0.99991, 0.00646, -0.01136, 0.00257], engaged: true, gripper: closed}
  - {t: 4.04, pose: [0.66186, 0.38843, 0.87827, 0.99984, 0.01435, -0.00942, -0.00515], engaged: true, gripper: closed}
  - {t: 4.08, pose: [0.66175, 0.38009, 0.8791, 0.9999, 0.01269, -0.00597, -0.00315], engaged: true, gripper: closed}
  - {t: 4.12, pose: [0.65739, 0.37698, 0.87234, 0.99983, 0.01807, -0.00039, 0.0048], engaged: true, gripper: closed}
  - {t: 4.16, pose: [0.65906, 0.36569, 0.8747, 0.99943, 0.03369, -0.00172, 0.00307], engaged: true, gripper: closed}
  - {t: 4.2, pose: [0.65455, 0.36039, 0.87029, 0.99963, 0.0255, 0.00681, 0.00628], engaged: true, gripper: closed}
  - {t: 4.24, pose: [0.65853, 0.35202, 0.87345, 0.99984, 0.01575, 0.00737, 0.00301], engaged: true, gripper: closed}
  - {t: 4.28, pose: [0.65507, 0.34925, 0.87833, 0.99966, 0.01542, 0.01396, -0.01588], engaged: true, gripper: closed}
  - {t: 4.32, pose: [0.65418, 0.33987, 0.87837, 0.99973, 0.01552, 0.01633, -0.0049], engaged: true, gripper: closed}
  - {t: 4.36, pose: [0.65505, 0.33181, 0.87868, 0.99939, 0.01953, 0.02782, -0.00813], engaged: true, gripper: closed}
  - {t: 4.4, pose: [0.65115, 0.31687, 0.87714, 0.99932, 0.01598, 0.03295, -0.00338], engaged: true, gripper: closed}
  - {t: 4.44, pose: [0.6527, 0.30988, 0.87776, 0.99904, 0.01789, 0.03976, 0.00307], engaged: true, gripper: closed}
  - {t: 4.48, pose: [0.65061, 0.29728, 0.87413, 0.99909, 0.02176, 0.03672, -0.00014], engaged: true, gripper: closed}
  - {t: 4.52, pose: [0.65293, 0.2862, 0.87458, 0.99901, 0.02687, 0.03439, -0.00906], engaged: true, gripper: closed}
  - {t: 4.56, pose: [0.65285, 0.27156, 0.87866, 0.99908, 0.02875, 0.03189, -0.00223], engaged: true, gripper: closed}
  - {t: 4.6, pose: [0.65436, 0.26174, 0.87972, 0.99909, 0.02729, 0.03197, 0.00712], engaged: true, gripper: closed}
  - {t: 4.64, pose: [0.6511, 0.24999, 0.8814, 0.99906, 0.02098, 0.03722, 0.00695], engaged: true, gripper: closed}
  - {t: 4.68, pose: [0.65635, 0.23926, 0.87868, 0.99921, 0.01101, 0.03823, -0.00086], engaged: true, gripper: closed}
  - {t: 4.72, pose: [0.65854, 0.22965, 0.87939, 0.99923, -0.00592, 0.03711, -0.01169], engaged: true, gripper: closed}
  - {t: 4.76, pose: [0.65616, 0.22084, 0.87922, 0.99905, -0.00489, 0.04283, -0.00587], engaged: true, gripper: closed}
  - {t: 4.8, pose: [0.65836, 0.21121, 0.88109, 0.99902, -0.00566, 0.04382, 0.00211], engaged: true, gripper: closed}
  - {t: 4.84, pose: [0.65926, 0.1997, 0.88197, 0.99932, -0.0027, 0.03655, 0.00494], engaged: true, gripper: closed}
  - {t: 4.88, pose: [0.6573, 0.18662, 0.88249, 0.99898, -0.01487, 0.0423, 0.00542], engaged: true, gripper: closed}
  - {t: 4.92, pose: [0.6535, 0.17464, 0.8823, 0.99901, -0.01818, 0.04058, 0.00063], engaged: true, gripper: closed}
  - {t: 4.96, pose: [0.65553, 0.16752, 0.88171, 0.99908, -0.01999, 0.03741, -0.0058], engaged: true, gripper: closed}
  - {t: 5.0, pose: [0.65809, 0.15385, 0.87906, 0.99933, -0.00324, 0.03621, -0.00466], engaged: true, gripper: closed}
  - {t: 5.04, pose: [0.6569, 0.14536, 0.87991, 0.99926, 0.00778, 0.03733, 0.00527], engaged: true, gripper: closed}
  - {t: 5.08, pose: [0.65258, 0.13525, 0.8821, 0.9994, 0.01781, 0.02862, 0.00837], engaged: true, gripper: closed}
  - {t: 5.12, pose: [0.65329, 0.12281, 0.87983, 0.99934, 0.0179, 0.03172, 0.00128], engaged: true, gripper: closed}
  - {t: 5.16, pose: [0.65185, 0.10953, 0.87814, 0.99964, 0.02131, 0.01653, -0.00102], engaged: true, gripper: closed}
  - {t: 5.2, pose: [0.6534, 0.10295, 0.87963, 0.99956, 0.02199, 0.01966, -0.00023], engaged: true, gripper: closed}
  - {t: 5.24, pose: [0.6527, 0.09114, 0.88133, 0.99979, 0.01054, 0.01644, 0.00634], engaged: true, gripper: closed}
  - {t: 5.28, pose: [0.65328, 0.08181, 0.88563, 0.9995, 0.01054, 0.02946, 0.00493], engaged: true, gripper: closed}
  - {t: 5.32, pose: [0.65298, 0.07126, 0.88582, 0.99941, 0.02198, 0.02567, 0.00558], engaged: true, gripper: closed}
  - {t: 5.36, pose: [0.65198, 0.06635, 0.88996, 0.99932, 0.02596, 0.02563, -0.00564], engaged: true, gripper: closed}
  - {t: 5.4, pose: [0.65082, 0.05456, 0.88675, 0.99958, 0.01816, 0.01916, -0.01225], engaged: true, gripper: closed}
  - {t: 5.44, pose: [0.6478, 0.04677, 0.88494, 0.99975, 0.01728, 0.01417, -0.00165], engaged: true, gripper: closed}
  - {t: 5.48, pose: [0.65039, 0.04011, 0.88638, 0.99978, 0.01461, 0.01505, 0.00096], engaged: true, gripper: closed}
  - {t: 5.52, pose: [0.65107, 0.03627, 0.88661, 0.99999, 0.00423, 0.00095, 9.0e-05], engaged: true, gripper: closed}
  - {t: 5.56, pose: [0.65118, 0.0301, 0.88741, 0.99994, 0.00767, 0.00754, 0.00327], engaged: true, gripper: closed}
  - {t: 5.6, pose: [0.65199, 0.02911, 0.88416, 0.99974, 0.00997, 0.00369, 0.02009], engaged: true, gripper: closed}
  - {t: 5.64, pose: [0.6523, 0.01939, 0.88598, 0.99987, 0.01105, -0.00418, 0.01142], engaged: true, gripper: closed}
  - {t: 5.68, pose: [0.652, 0.01791, 0.88721, 0.99984, 0.01512, -0.00229, 0.00929], engaged: true, gripper: closed}
  - {t: 5.72, pose: [0.65033, 0.01044, 0.88954, 0.99969, 0.01797, 0.00544, 0.01651], engaged: true, gripper: closed}
  - {t: 5.76, pose: [0.65074, 0.00279, 0.88759, 0.99953, 0.02141, 0.01061, 0.01938], engaged: true, gripper: closed}
  - {t: 5.8, pose: [0.64838, -0.0035, 0.88734, 0.99964, 0.00797, 0.01429, 0.02119], engaged: true, gripper: closed}
  - {t: 5.84, pose: [0.6511, -0.00367, 0.89174, 0.99992, 0.00251, 0.00549, 0.01075], engaged: true, gripper: closed}
  - {t: 5.88, pose: [0.64698, -0.00322, 0.8903, 0.99976, -0.00454, 0.01311, 0.01725], engaged: true, gripper: closed}
  - {t: 5.92, pose: [0.64734, -0.00464, 0.88418, 0.99989, -0.00515, 0.00959, 0.01044], engaged: true, gripper: closed}
  - {t: 5.96, pose: [0.6449, -0.00445, 0.88588, 0.99988, -0.00668, 0.00531, 0.01284], engaged: true, gripper: closed}
  - {t: 6.0, pose: [0.64754, -0.0047, 0.88783, 0.99992, -0.0029, -0.00132, 0.01242], engaged: true, gripper: closed}
  - {t: 6.04, pose: [0.64978, -0.0062, 0.88766, 0.99971, -0.00839, 0.01085, 0.01983], engaged: true, gripper: closed}
  - {t: 6.08, pose: [0.65269, -0.00627, 0.88577, 0.99946, -0.00222, 0.02578, 0.02043], engaged: true, gripper: closed}
  - {t: 6.12, pose: [0.6517, -0.00515, 0.88857, 0.99952, 0.00344, 0.02139, 0.02215], engaged: true, gripper: closed}
  - {t: 6.16, pose: [0.65091, -0.00764, 0.88339, 0.99928, 0.00773, 0.02212, 0.02991], engaged: true, gripper: closed}
  - {t: 6.2, pose: [0.64804, -0.00638, 0.88353, 0.99958, 0.00587, 0.01509, 0.0241], engaged: true, gripper: closed}
  - {t: 6.24, pose: [0.65008, -0.00861, 0.88126, 0.99973, 0.00869, 0.01321, 0.01718], engaged: true, gripper: closed}
  - {t: 6.28, pose: [0.64868, -0.00392, 0.87888, 0.99971, 0.00902, 0.02003, 0.01013], engaged: true, gripper: closed}
  - {t: 6.32, pose: [0.64862, -0.00341, 0.87367, 0.99984, 0.00706, 0.01627, 0.00081], engaged: true, gripper: closed}
  - {t: 6.36, pose: [0.64945, -0.00476, 0.86714, 0.99974, 0.01977, 0.01037, -0.00494], engaged: true, gripper: closed}
  - {t: 6.4, pose: [0.6535, -0.00556, 0.86359, 0.99984, 0.01624, -0.00485, -0.00655], engaged: true, gripper: closed}
  - {t: 6.44, pose: [0.65653, -0.00563, 0.85959, 0.99984, 0.00904, -0.01377, -0.00748], engaged: true, gripper: closed}
  - {t: 6.48, pose: [0.65309, -0.00622, 0.85131, 0.99992, 0.00924, -0.00323, -0.0085], engaged: true, gripper: closed}
  - {t: 6.52, pose: [0.65248, -0.00205, 0.83842, 0.99979, 0.01605, 0.00363, -0.01184], engaged: true, gripper: closed}
  - {t: 6.56, pose: [0.6517, -0.00285, 0.83401, 0.99983, 0.01211, 0.00841, -0.01094], engaged: true, gripper: closed}
  - {t: 6.6, pose: [0.65047, -0.00075, 0.83183, 0.99964, 0.01308, 0.01686, -0.01654], engaged: true, gripper: closed}
  - {t: 6.64, pose: [0.65034, -0.00132, 0.82987, 0.99968, 0.00607, 0.01582, -0.01868], engaged: true, gripper: closed}
  - {t: 6.68, pose: [0.6469, -0.00037, 0.82939, 0.99975, 0.01007, 0.01662, -0.01065], engaged: true, gripper: closed}
  - {t: 6.72, pose: [0.64812, -0.00605, 0.82789, 0.99985, 0.00205, 0.01532, -0.0081], engaged: true, gripper: closed}
  - {t: 6.76, pose: [0.64193, -0.00384, 0.82813, 0.99987, -0.00097, 0.01571, 0.00158], engaged: true, gripper: closed}
  - {t: 6.8, pose: [0.64467, -0.00408, 0.82787, 0.9997, -0.00656, 0.02343, -0.00156], engaged: true, gripper: closed}
  - {t: 6.84, pose: [0.64432, -0.00654, 0.82934, 0.99984, -0.00276, 0.01685, 0.00545], engaged: true, gripper: closed}
  - {t: 6.88, pose: [0.64151, -0.00791, 0.82903, 0.99997, -0.00599, 0.00062, 0.00427], engaged: true, gripper: closed}
  - {t: 6.92, pose: [0.64181, -0.0082, 0.82732, 0.99998, -0.00346, -0.00255, 0.00382], engaged: true, gripper: closed}
  - {t: 6.96, pose: [0.64621, -0.00327, 0.83566, 0.99995, -0.00491, 0.0071, -0.00433], engaged: true, gripper: closed}
  - {t: 7.0, pose: [0.645, -0.00516, 0.82876, 0.99994, -0.00756, 0.00386, -0.00621], engaged: true, gripper: closed}
  - {t: 7.04, pose: [0.64627, -0.00352, 0.8325, 0.99998, -0.00515, 0.00041, -0.00469], engaged: true, gripper: closed}
  - {t: 7.08, pose: [0.64509, -0.00681, 0.83332, 0.99983, -0.00926, 0.00382, -0.01562], engaged: true, gripper: closed}
  - {t: 7.12, pose: [0.64861, -0.0066, 0.83551, 0.99983, -0.0073, 0.00157, -0.01659], engaged: true, gripper: closed}
  - {t: 7.16, pose: [0.65148, -0.0115, 0.83532, 0.99987, -0.00081, -0.0012, -0.01578], engaged: true, gripper: closed}
  - {t: 7.2, pose: [0.64369, -0.00496, 0.83389, 0.99982, -0.00361, 0.00817, -0.01644], engaged: true, gripper: open}
  - {t: 7.24, pose: [0.64507, -0.00554, 0.83628, 0.99979, -0.00386, 0.00472, -0.0194], engaged: true, gripper: open}
  - {t: 7.28, pose: [0.6458, -0.00544, 0.83458, 0.99994, -0.00314, 0.00709, -0.00812], engaged: true, gripper: open}
  - {t: 7.32, pose: [0.65004, -0.00312, 0.83812, 0.99996, -0.00542, 0.00309, -0.00682], engaged: true, gripper: open}
  - {t: 7.36, pose: [0.64839, 0.00144, 0.83878, 0.99993, -0.00765, -0.00366, -0.00854], engaged: true, gripper: open}
  - {t: 7.4, pose: [0.64099, -0.00487, 0.84073, 0.99997, 0.0007, -0.00638, -0.00328], engaged: true, gripper: open}
  - {t: 7.44, pose: [0.63682, -0.00453, 0.83857, 0.99997, -0.00652, -0.00211, -0.00176], engaged: true, gripper: open}
  - {t: 7.48, pose: [0.62631, -0.00417, 0.84117, 0.99994, 0.00743, -0.00469, -0.0067], engaged: true, gripper: open}
  - {t: 7.52, pose: [0.62115, -0.00172, 0.8435, 0.99991, 0.00981, -0.00102, -0.0094], engaged: true, gripper: open}
  - {t: 7.56, pose: [0.61404, -0.00055, 0.84494, 0.99985, 0.01717, 0.00204, 0.00186], engaged: true, gripper: open}
  - {t: 7.6, pose: [0.60543, 2.0e-05, 0.85068, 0.99961, 0.02758, -0.00401, -0.00241], engaged: true, gripper: open}
  - {t: 7.64, pose: [0.59219, 0.0023, 0.85523, 0.99976, 0.01829, -0.00827, 0.00842], engaged: true, gripper: open}
  - {t: 7.68, pose: [0.58133, 0.00541, 0.86267, 0.99968, 0.01856, -0.01682, 0.00164], engaged: true, gripper: open}
  - {t: 7.72, pose: [0.56701, 0.00738, 0.86586, 0.99978, 0.01618, -0.01257, -0.00478], engaged: true, gripper: open}
  - {t: 7.76, pose: [0.5594, 0.00288, 0.86549, 0.99983, 0.01632, -0.00798, -0.00113], engaged: true, gripper: open}
  - {t: 7.8, pose: [0.54853, 0.00024, 0.87697, 0.99989, 0.00914, -0.00748, -0.00882], engaged: true, gripper: open}
  - {t: 7.84, pose: [0.5477, -0.00233, 0.87377, 0.99994, 0.00247, -0.01007, 0.00238], engaged: true, gripper: open}
  - {t: 7.88, pose: [0.53978, 0.00143, 0.87647, 0.99997, 0.00497, -8.0e-05, -0.00632], engaged: true, gripper: open}
  - {t: 7.92, pose: [0.53935, -0.00347, 0.87798, 0.99991, 0.00038, -0.00722, -0.01086], engaged: true, gripper: open}
  - {t: 7.96, pose: [0.53265, -0.00281, 0.88104, 0.99984, 0.00796, 0.00976, -0.01274], engaged: true, gripper: open}
  - {t: 8.0, pose: [0.53578, -0.00369, 0.88147, 0.99993, 0.00731, 0.00736, -0.00624], engaged: true, gripper: open}
  - {t: 8.04, pose: [0.53617, -0.00211, 0.8773, 0.99992, -0.0087, 0.00084, -0.00914], engaged: true, gripper: open}
  - {t: 8.08, pose: [0.53544, -0.00718, 0.87915, 0.9999, -0.00624, -0.00379, -0.0119], engaged: true, gripper: open}
  - {t: 8.12, pose: [0.53822, -0.00503, 0.87611, 0.99994, -0.00417, -0.00947, -0.00207], engaged: true, gripper: open}
  - {t: 8.16, pose: [0.53532, -0.00556, 0.87515, 0.99994, 0.00261, -0.01052, -0.00298], engaged: true, gripper: open}
  - {t: 8.2, pose: [0.54136, -0.00579, 0.86758, 0.99993, -0.00142, -0.00289, -0.01153], engaged: true, gripper: open}
  - {t: 8.24, pose: [0.54083, -0.00624, 0.86966, 0.9999, 0.00103, -0.01414, -0.00209], engaged: true, gripper: open}
  - {t: 8.28, pose: [0.53999, -0.00066, 0.87392, 0.99995, 0.00495, -0.00743, -0.00373], engaged: true, gripper: open}
  - {t: 8.32, pose: [0.53822, 0.00094, 0.87344, 0.99987, 0.00173, -0.0054, -0.0152], engaged: true, gripper: open}
  - {t: 8.36, pose: [0.53761, 0.00266, 0.87571, 0.99982, 0.00261, -0.00773, -0.01684], engaged: true, gripper: open}
  - {t: 8.4, pose: [0.5321, 0.00454, 0.87527, 0.99987, 0.00311, -0.01281, -0.00915], engaged: true, gripper: open}
  - {t: 8.44, pose: [0.53467, 0.00596, 0.88119, 0.99994, 0.01012, -0.00284, -0.00393], engaged: true, gripper: open}
  - {t: 8.48, pose: [0.53316, 0.00528, 0.88021, 0.9999, 0.0071, -0.00426, -0.01119], engaged: true, gripper: open}
  - {t: 8.52, pose: [0.53001, 0.00944, 0.8818, 0.99988, 0.01338, -0.00647, -0.00392], engaged: true, gripper: open}
  - {t: 8.56, pose: [0.52919, 0.01086, 0.88464, 0.99986, 0.01601, -0.00373, -0.00181], engaged: true, gripper: open}
  - {t: 8.6, pose: [0.52879, 0.0133, 0.88739, 0.99982, 0.0189, 0.00229, 0.00204], engaged: true, gripper: open}
  - {t: 8.64, pose: [0.52965, 0.01698, 0.88741, 0.99985, 0.01706, 0.00222, 0.00175], engaged: true, gripper: open}
  - {t: 8.68, pose: [0.53266, 0.02342, 0.88565, 0.99975, 0.02149, -0.0066, -0.00101], engaged: true, gripper: open}
  - {t: 8.72, pose: [0.53533, 0.02751, 0.89037, 0.99956, 0.02533, -0.01564, 0.00124], engaged: true, gripper: open}
  - {t: 8.76, pose: [0.53514, 0.02861, 0.8878, 0.99951, 0.02998, -0.00817, 0.00458], engaged: true, gripper: open}
  - {t: 8.8, pose: [0.53519, 0.04072, 0.89374, 0.99942, 0.03206, -0.01159, 0.0023], engaged: true, gripper: open}
  - {t: 8.84, pose: [0.53173, 0.04435, 0.89788, 0.99934, 0.03075, -0.01692, -0.00939], engaged: true, gripper: open}
  - {t: 8.88, pose: [0.53106, 0.05564, 0.89917, 0.99958, 0.02432, -0.01569, -0.00081], engaged: true, gripper: open}
  - {t: 8.92, pose: [0.53349, 0.05888, 0.90135, 0.99956, 0.02812, -0.00864, 0.0038], engaged: true, gripper: open}
  - {t: 8.96, pose: [0.52929, 0.06602, 0.90185, 0.99947, 0.03029, -0.01142, 0.00141], engaged: true, gripper: open}
  - {t: 9.0, pose: [0.52636, 0.06985, 0.90654, 0.99971, 0.02414, -7.0e-05, 0.00203], engaged: true, gripper: open}
  - {t: 9.04, pose: [0.5247, 0.07762, 0.90873, 0.99987, 0.0151, 0.00475, 0.00413], engaged: true, gripper: open}
  - {t: 9.08, pose: [0.52546, 0.0835, 0.90804, 0.99989, 0.01105, 0.00407, -0.00932], engaged: true, gripper: open}
  - {t: 9.12, pose: [0.51771, 0.08878, 0.90907, 0.99985, 0.00933, 0.01105, -0.00959], engaged: true, gripper: open}
  - {t: 9.16, pose: [0.51794, 0.09423, 0.90826, 0.99992, 0.01068, 0.00728, -0.00049], engaged: true, gripper: open}
  - {t: 9.2, pose: [0.51226, 0.10479, 0.91072, 0.99994, -0.0026, 0.00548, -0.00942], engaged: true, gripper: open}
  - {t: 9.24, pose: [0.51574, 0.10989, 0.9098, 0.99989, 0.00135, 0.00546, -0.01392], engaged: true, gripper: open}
  - {t: 9.28, pose: [0.51279, 0.12053, 0.91453, 0.99988, 0.00371, -6.0e-05, -0.01493], engaged: true, gripper: open}
  - {t: 9.32, pose: [0.51569, 0.12354, 0.9156, 0.99995, 0.00061, -0.00512, 0.00815], engaged: true, gripper: open}
  - {t: 9.36, pose: [0.51327, 0.13702, 0.92009, 0.99997, 0.00505, 0.00528, -0.00088], engaged: true, gripper: open}
  - {t: 9.4, pose: [0.51714, 0.14196, 0.92256, 0.99995, 0.00159, 0.00831, -0.00438], engaged: true, gripper: open}
  - {t: 9.44, pose: [0.51379, 0.15133, 0.92904, 0.9999, 0.0059, 0.01239, -0.00333], engaged: true, gripper: open}
  - {t: 9.48, pose: [0.51041, 0.15806, 0.93488, 0.99993, 0.01036, 0.00477, 0.00257], engaged: true, gripper: open}
  - {t: 9.52, pose: [0.51262, 0.16574, 0.93991, 0.9999, 0.0138, -0.00104, 0.0028], engaged: true, gripper: open}
  - {t: 9.56, pose: [0.50785, 0.17025, 0.94433, 0.99991, 0.00848, -0.00543, 0.00905], engaged: true, gripper: open}
  - {t: 9.6, pose: [0.50662, 0.17643, 0.94586, 0.99983, 0.0123, -0.00137, 0.01337], engaged: true, gripper: open}
  - {t: 9.64, pose: [0.50059, 0.18176, 0.95054, 0.99982, 0.01465, -0.00126, 0.0117], engaged: true, gripper: open}
  - {t: 9.68, pose: [0.50311, 0.18846, 0.94627, 0.99986, 0.01366, -0.00386, 0.00859], engaged: true, gripper: open}
  - {t: 9.72, pose: [0.50259, 0.20268, 0.95284, 0.9999, 0.01424, -0.00156, 0.00182], engaged: true, gripper: open}
  - {t: 9.76, pose: [0.50565, 0.21176, 0.95837, 0.99995, 0.00546, -0.00508, 0.00638], engaged: true, gripper: open}
  - {t: 9.8, pose: [0.50439, 0.22067, 0.95703, 0.99988, 0.01416, -0.00277, 0.00592], engaged: true, gripper: open}
  - {t: 9.84, pose: [0.50361, 0.23092, 0.96286, 0.99991, 0.00934, -0.00449, 0.00846], engaged: true, gripper: open}
  - {t: 9.88, pose: [0.50561, 0.23972, 0.96579, 0.99998, 0.00589, -0.00102, 0.00121], engaged: true, gripper: open}
  - {t: 9.92, pose: [0.50545, 0.24447, 0.96477, 0.99999, -0.00072, -0.00189, 0.00264], engaged: true, gripper: open}
  - {t: 9.96, pose: [0.50229, 0.24886, 0.96478, 0.99996, 0.00754, -0.00329, -0.00254], engaged: true, gripper: open}
  - {t: 10.0, pose: [0.49743, 0.25076, 0.96657, 0.99993, 0.00919, -0.00675, 0.00139], engaged: true, gripper: open}
  - {t: 10.04, pose: [0.50027, 0.26064, 0.96871, 0.99985, 0.0145, -0.00892, 0.00318], engaged: true, gripper: open}
  - {t: 10.08, pose: [0.50052, 0.26305, 0.96816, 0.99979, 0.01879, -0.00733, 0.00457], engaged: true, gripper: open}
  - {t: 10.12, pose: [0.50353, 0.26286, 0.97328, 0.99978, 0.01713, 0.00526, 0.01059], engaged: true, gripper: open}
  - {t: 10.16, pose: [0.49643, 0.26926, 0.97079, 0.99982, 0.00596, 0.01277, 0.01258], engaged: true, gripper: open}
  - {t: 10.2, pose: [0.49896, 0.26875, 0.97312, 0.99974, 0.00592, 0.0183, 0.01253], engaged: true, gripper: open}
  - {t: 10.24, pose: [0.49768, 0.27081, 0.97218, 0.99977, 0.00876, 0.01943, -0.00235], engaged: true, gripper: open}
  - {t: 10.28, pose: [0.49757, 0.27534, 0.97173, 0.99954, 0.02072, 0.02201, -0.0037], engaged: true, gripper: open}
  - {t: 10.32, pose: [0.4955, 0.28094, 0.97413, 0.99956, 0.02204, 0.01956, 0.00171], engaged: true, gripper: open}
  - {t: 10.36, pose: [0.49684, 0.28202, 0.97145, 0.99982, 0.01565, 0.01046, 0.00217], engaged: true, gripper: open}
  - {t: 10.4, pose: [0.49629, 0.2894, 0.97537, 0.99977, 0.01176, 0.0151, 0.00975], engaged: true, gripper: open}
  - {t: 10.44, pose: [0.4972, 0.29333, 0.9758, 0.99981, 0.01737, 0.00891, 0.00016], engaged: true, gripper: open}
  - {t: 10.48, pose: [0.49979, 0.29446, 0.97806, 0.99989, 0.01392, 0.00534, -0.0], engaged: true, gripper: open}
  - {t: 10.52, pose: [0.49788, 0.29622, 0.97779, 0.99994, 0.01037, 0.00181, 0.00033], engaged: true, gripper: open}
  - {t: 10.56, pose: [0.49966, 0.29851, 0.97997, 0.99995, 0.0082, 0.00026, -0.00545], engaged: true, gripper: open}
  - {t: 10.6, pose: [0.49907, 0.29797, 0.98224, 0.99998, 0.00512, 0.0015, -0.00375], engaged: true, gripper: open}
  - {t: 10.64, pose: [0.49984, 0.29916, 0.98171, 0.99999, 0.00227, 0.00091, -0.00471], engaged: true, gripper: open}
  - {t: 10.68, pose: [0.49986, 0.29957, 0.98315, 1.0, 0.0007, -0.00106, -0.00107], engaged: true, gripper: open}
  - {t: 10.72, pose: [0.50056, 0.29984, 0.98234, 1.0, -0.0005, 2.0e-05, -0.00121], engaged: true, gripper: open}
  - {t: 10.76, pose: [0.49987, 0.29969, 0.98205, 1.0, -4.0e-05, 0.00094, -0.00064], engaged: true, gripper: open}
  - {t: 10.8, pose: [0.5, 0.3, 0.982, 1.0, 0.0, 0.0, 0.0], engaged: true, gripper: open}
  right:
  - {t: 0.0, pose: [0.5, -0.3, 0.982, 0.0, 0.0, 0.0, 1.0], engaged: true, gripper: open}
  - {t: 10.8, pose: [0.5, -0.3, 0.982, 0.0, 0.0, 0.0, 1.0], engaged: true, gripper: open}
scripted_operator:
  rate_hz: 50.0
  frame: {left: hand_left_grasping_frame, right: hand_right_grasping_frame}
  left:
  - {t: 0.0, pose: [0.5, 0.3, 0.982, 1.0, 0.0, 0.0, 0.0], engaged: true, gripper: open}
  - {t: 0.04, pose: [0.49993, 0.29981, 0.98218, 1.0, 7.0e-05, 5.0e-05, 0.00028], engaged: true, gripper: open}
  - {t: 0.08, pose: [0.50006, 0.29997, 0.98179, 1.0, 0.00103, -0.00142, -0.0011], engaged: true, gripper: open}
  - {t: 0.12, pose: [0.49952, 0.30086, 0.98138, 1.0, 0.00134, -0.00183, -0.00153], engaged: true, gripper: open}
  - {t: 0.16, pose: [0.50015, 0.30185, 0.98068, 1.0, -0.00032, -0.00244, -0.00077], engaged: true, gripper: open}
  - {t: 0.2, pose: [0.49959, 0.30331, 0.97797, 1.0, -3.0e-05, -0.00043, -0.00284], engaged: true, gripper: open}
  - {t: 0.24, pose: [0.50165, 0.30558, 0.9763, 0.99996, -0.00058, -0.00587, -0.00702], engaged: true, gripper: open}
  - {t: 0.28, pose: [0.50336, 0.3081, 0.97364, 0.99993, 0.00032, -0.00288, -0.01161], engaged: true, gripper: open}
  - {t: 0.32, pose: [0.50729, 0.31257, 0.96799, 0.99996, 0.00092, -0.00175, -0.00926], engaged: true, gripper: open}
  - {t: 0.36, pose: [0.50986, 0.3165, 0.96639, 0.99994, 0.00251, 0.00108, -0.01061], engaged: true, gripper: open}
  - {t: 0.4, pose: [0.51048, 0.32053, 0.96183, 0.99993, -0.00207, 0.00161, -0.01176], engaged: true, gripper: open}
  - {t: 0.44, pose: [0.51055, 0.32663, 0.96, 0.99979, -0.01112, 0.00613, -0.01578], engaged: true, gripper: open}
  - {t: 0.48, pose: [0.51612, 0.33093, 0.95542, 0.99983, -0.01433, -0.00139, -0.01191], engaged: true, gripper: open}
  - {t: 0.52, pose: [0.51533, 0.33759, 0.94947, 0.99982, -0.01276, -0.0, -0.01391], engaged: true, gripper: open}
  - {t: 0.56, pose: [0.51193, 0.3362, 0.93999, 0.99987, -0.01486, -0.00384, -0.0049], engaged: true, gripper: open}
  - {t: 0.6, pose: [0.51625, 0.34674, 0.93383, 0.99984, -0.01655, -0.00351, -0.00547], engaged: true, gripper: open}
  - {t: 0.64, pose: [0.51843, 0.35621, 0.9274, 0.99983, -0.01636, -0.00794, -3.0e-05], engaged: true, gripper: open}
  - {t: 0.68, pose: [0.51904, 0.36747, 0.91696, 0.99981, -0.01363, -0.01094, -0.00842], engaged: true, gripper: open}
  - {t: 0.72, pose: [0.52015, 0.37128, 0.90829, 0.99985, -0.00256, -0.01407, -0.00977], engaged: true, gripper: open}
  - {t: 0.76, pose: [0.5224, 0.37619, 0.89687, 0.99988, -7.0e-05, -0.01166, -0.00986], engaged: true, gripper: open}
  - {t: 0.8, pose: [0.52136, 0.38091, 0.88902, 0.99996, -0.00137, -0.00794, -0.00271], engaged: true, gripper: open}
  - {t: 0.84, pose: [0.52426, 0.38872, 0.87863, 0.99996, -0.0044, -0.00256, 0.00748], engaged: true, gripper: open}
  - {t: 0.88, pose: [0.52706, 0.39466, 0.86822, 0.99986, -0.00197, -0.00312, 0.01609], engaged: true, gripper: open}
  - {t: 0.92, pose: [0.53471, 0.4026, 0.86217, 0.99992, 0.00376, -0.00076, 0.01213], engaged: true, gripper: open}
  - {t: 0.96, pose: [0.53548, 0.40922, 0.85402, 0.99979, 0.00646, 0.01176, 0.01569], engaged: true, gripper: open}
  - {t: 1.0, pose: [0.54064, 0.41735, 0.84928, 0.99977, 0.00103, 0.01512, 0.01499], engaged: true, gripper: open}
  - {t: 1.04, pose: [0.53982, 0.41892, 0.84134, 0.9999, -0.00143, 0.01005, 0.01025], engaged: true, gripper: open}
  - {t: 1.08, pose: [0.53961, 0.42405, 0.83889, 0.99985, -0.01297, 0.00803, 0.00834], engaged: true, gripper: open}
  - {t: 1.12, pose: [0.54184, 0.42687, 0.83745, 0.99982, -0.00608, 0.00161, 0.01775], engaged: true, gripper: open}
  - {t: 1.16, pose: [0.53704, 0.42833, 0.8356, 0.99942, -0.01241, 0.00769, 0.03062], engaged: true, gripper: open}
  - {t: 1.2, pose: [0.54177, 0.43111, 0.83163, 0.99962, -0.00743, 0.00831, 0.02529], engaged: true, gripper: open}
  - {t: 1.24, pose: [0.536, 0.43575, 0.82969, 0.9998, -0.00801, 0.00128, 0.01803], engaged: true, gripper: open}
  - {t: 1.28, pose: [0.53763, 0.44017, 0.82967, 0.99977, -0.00042, -0.00676, 0.0202], engaged: true, gripper: open}
  - {t: 1.32, pose: [0.53821, 0.4367, 0.83022, 0.99989, -0.00477, -0.00381, 0.01316], engaged: true, gripper: open}
  - {t: 1.36, pose: [0.53687, 0.43669, 0.82931, 0.99979, -0.0056, -0.00823, 0.01773], engaged: true, gripper: open}
  - {t: 1.4, pose: [0.53673, 0.43422, 0.82952, 0.99988, -0.00445, -0.00675, 0.01301], engaged: true, gripper: open}
  - {t: 1.44, pose: [0.53668, 0.43665, 0.82719, 0.99964, 0.00894, -0.01167, 0.02238], engaged: true, gripper: open}
  - {t: 1.48, pose: [0.53674, 0.43709, 0.82712, 0.99964, 0.00012, -0.00271, 0.02658], engaged: true, gripper: open}
  - {t: 1.52, pose: [0.53789, 0.43686, 0.82943, 0.99952, 0.00524, -0.01343, 0.02744], engaged: true, gripper: open}
  - {t: 1.56, pose: [0.54468, 0.43657, 0.83054, 0.99977, 0.0002, 0.00196, 0.02145], engaged: true, gripper: open}
  - {t: 1.6, pose: [0.54539, 0.43761, 0.82938, 0.99985, 0.00931, -0.00228, 0.01425], engaged: true, gripper: open}
  - {t: 1.64, pose: [0.54841, 0.43657, 0.82464, 0.9998, 0.01209, -0.01485, 0.0064], engaged: true, gripper: open}
  - {t: 1.68, pose: [0.54705, 0.43833, 0.82546, 0.99966, 0.01311, -0.02241, -0.0036], engaged: true, gripper: open}
  - {t: 1.72, pose: [0.5552, 0.43428, 0.82707, 0.99958, 0.00862, -0.02554, 0.01078], engaged: true, gripper: open}
  - {t: 1.76, pose: [0.56017, 0.4356, 0.82994, 0.99963, 0.01135, -0.02429, 0.00484], engaged: true, gripper: open}
  - {t: 1.8, pose: [0.56688, 0.43384, 0.82535, 0.99966, 0.01316, -0.02165, 0.00608], engaged: true, gripper: open}
  - {t: 1.84, pose: [0.57743, 0.4344, 0.82679, 0.99967, 0.01185, -0.02201, 0.00647], engaged: true, gripper: open}
  - {t: 1.88, pose: [0.58915, 0.42968, 0.82649, 0.99954, 0.01239, -0.02741, 0.00432], engaged: true, gripper: open}
  - {t: 1.92, pose: [0.59874, 0.42894, 0.82638, 0.99961, 0.01232, -0.02483, -0.00362], engaged: true, gripper: open}
  - {t: 1.96, pose: [0.60858, 0.4326, 0.8272, 0.9997, 0.0055, -0.02006, -0.01267], engaged: true, gripper: open}
  - {t: 2.0, pose: [0.6138, 0.4331, 0.83024, 0.99989, 0.00712, -0.01198, -0.00507], engaged: true, gripper: open}
  - {t: 2.04, pose: [0.62082, 0.43399, 0.83567, 0.99996, 0.00219, -0.00774, -0.00394], engaged: true, gripper: open}
  - {t: 2.08, pose: [0.63023, 0.43251, 0.83489, 0.99998, -0.00228, -0.00486, -0.00224], engaged: true, gripper: open}
  - {t: 2.12, pose: [0.63579, 0.43008, 0.84141, 1.0, 0.00217, 0.00214, -5.0e-05], engaged: true, gripper: open}
  - {t: 2.16, pose: [0.64482, 0.43002, 0.8437, 0.99987, 0.0143, 0.00297, 0.00685], engaged: true, gripper: open}
  - {t: 2.2, pose: [0.64928, 0.42909, 0.84145, 0.99961, 0.02615, -0.00887, 0.00433], engaged: true, gripper: open}
  - {t: 2.24, pose: [0.65338, 0.43073, 0.84329, 0.99988, 0.01324, -0.00506, -0.00578], engaged: true, gripper: open}
  - {t: 2.28, pose: [0.65122, 0.43123, 0.84409, 0.99969, 0.01445, -0.0189, -0.00793], engaged: true, gripper: open}
  - {t: 2.32, pose: [0.65472, 0.43185, 0.84005, 0.99964, 0.01109, -0.02322, -0.00721], engaged: true, gripper: open}
  - {t: 2.36, pose: [0.65564, 0.43387, 0.83801, 0.99971, 0.013, -0.01858, -0.00844], engaged: true, gripper: open}
  - {t: 2.4, pose: [0.65903, 0.42904, 0.84012, 0.99963, 0.01827, -0.01179, -0.01642], engaged: true, gripper: open}
  - {t: 2.44, pose: [0.65508, 0.43004, 0.83761, 0.99952, 0.01961, -0.00802, -0.02257], engaged: true, gripper: open}
  - {t: 2.48, pose: [0.65052, 0.42667, 0.8385, 0.99928, 0.0193, -0.0084, -0.03142], engaged: true, gripper: open}
  - {t: 2.52, pose: [0.64933, 0.43019, 0.83822, 0.99902, 0.02531, -0.01546, -0.03282], engaged: true, gripper: open}
  - {t: 2.56, pose: [0.65132, 0.42363, 0.8376, 0.99946, 0.01922, -0.0161, -0.02101], engaged: true, gripper: open}
  - {t: 2.6, pose: [0.65298, 0.42938, 0.83545, 0.99954, 0.01898, -0.01198, -0.02015], engaged: true, gripper: open}
  - {t: 2.64, pose: [0.65183, 0.42937, 0.8307, 0.99982, 0.01164, -0.00435, -0.01419], engaged: true, gripper: open}
  - {t: 2.68, pose: [0.65811, 0.43058, 0.83358, 0.99966, 0.01209, -0.00165, -0.02324], engaged: true, gripper: open}
  - {t: 2.72, pose: [0.65339, 0.4282, 0.8286, 0.99965, 0.01017, 0.01232, -0.02129], engaged: true, gripper: open}
  - {t: 2.76, pose: [0.64889, 0.42942, 0.83388, 0.99972, 0.01717, 0.00712, -0.01454], engaged: true, gripper: open}
  - {t: 2.8, pose: [0.64873, 0.43111, 0.83411, 0.99988, 0.00333, 0.00792, -0.01318], engaged: true, gripper: closed}
  - {t: 2.84, pose: [0.65075, 0.43775, 0.83616, 0.99981, 0.0046, 0.00766, -0.01757], engaged: true, gripper: closed}
  - {t: 2.88, pose: [0.64735, 0.43547, 0.84439, 0.99972, 0.00488, 0.01192, -0.01975], engaged: true, gripper: closed}
  - {t: 2.92, pose: [0.65121, 0.43393, 0.84726, 0.99946, 0.01585, 0.01196, -0.02619], engaged: true, gripper: closed}
  - {t: 2.96, pose: [0.65375, 0.43539, 0.85006, 0.99959, 0.01777, -0.00551, -0.02167], engaged: true, gripper: closed}
  - {t: 3.0, pose: [0.65563, 0.43458, 0.8555, 0.99951, 0.02287, -0.0035, -0.02103], engaged: true, gripper: closed}
  - {t: 3.04, pose: [0.65841, 0.43141, 0.86141, 0.99932, 0.02681, -0.00405, -0.0249], engaged: true, gripper: closed}
  - {t: 3.08, pose: [0.65068, 0.43456, 0.86594, 0.99952, 0.02326, 0.00023, -0.02029], engaged: true, gripper: closed}
  - {t: 3.12, pose: [0.6513, 0.4358, 0.86871, 0.99952, 0.01856, 0.00342, -0.02446], engaged: true, gripper: closed}
  - {t: 3.16, pose: [0.65113, 0.43617, 0.87363, 0.99908, 0.02679, 0.0018, -0.03331], engaged: true, gripper: closed}
  - {t: 3.2, pose: [0.6523, 0.43401, 0.87238, 0.99938, 0.0251, 0.00064, -0.0248], engaged: true, gripper: closed}
  - {t: 3.24, pose: [0.65027, 0.43182, 0.87525, 0.9994, 0.02557, -0.00262, -0.02317], engaged: true, gripper: closed}
  - {t: 3.28, pose: [0.65005, 0.43205, 0.87516, 0.99968, 0.01834, 0.00269, -0.01742], engaged: true, gripper: closed}
  - {t: 3.32, pose: [0.64611, 0.43244, 0.87845, 0.99977, 0.00692, 0.00435, -0.01999], engaged: true, gripper: closed}
  - {t: 3.36, pose: [0.65159, 0.43254, 0.87807, 0.99969, 0.0077, -0.01156, -0.02066], engaged: true, gripper: closed}
  - {t: 3.4, pose: [0.65897, 0.43497, 0.88195, 0.99973, 0.00986, -0.01178, -0.01721], engaged: true, gripper: closed}
  - {t: 3.44, pose: [0.658, 0.44022, 0.88272, 0.9999, 0.00193, -0.01128, -0.0087], engaged: true, gripper: closed}
  - {t: 3.48, pose: [0.66402, 0.43916, 0.87746, 0.9998, 0.00931, -0.0088, -0.01515], engaged: true, gripper: closed}
  - {t: 3.52, pose: [0.66243, 0.43913, 0.87964, 0.99993, 0.00044, -0.00683, -0.00937], engaged: true, gripper: closed}
  - {t: 3.56, pose: [0.66595, 0.43627, 0.87828, 0.99995, 0.00477, -0.00812, -0.00199], engaged: true, gripper: closed}
  - {t: 3.6, pose: [0.65924, 0.4338, 0.884, 0.99987, -0.00476, -0.01521, -0.00315], engaged: true, gripper: closed}
  - {t: 3.64, pose: [0.66162, 0.42785, 0.8815, 0.99997, -0.00345, -0.00653, -0.00378], engaged: true, gripper: closed}
  - {t: 3.68, pose: [0.66308, 0.42859, 0.882, 0.99992, 0.01071, -0.00599, 0.00015], engaged: true, gripper: closed}
  - {t: 3.72, pose: [0.66211, 0.42233, 0.8822, 0.99982, 0.01785, -0.00675, 0.00089], engaged: true, gripper: closed}
  - {t: 3.76, pose: [0.66055, 0.4245, 0.87795, 0.99992, 0.00846, -0.00934, 4.0e-05], engaged: true, gripper: closed}
  - {t: 3.8, pose: [0.66303, 0.41895, 0.87795, 0.99985, 0.00819, -0.01524, 0.0008], engaged: true, gripper: closed}
  - {t: 3.84, pose: [0.66486, 0.41706, 0.87942, 0.99974, 0.01541, -0.01528, 0.00765], engaged: true, gripper: closed}
  - {t: 3.88, pose: [0.66321, 0.41631, 0.87934, 0.99991, 0.01252, -0.00323, 0.00468], engaged: true, gripper: closed}
  - {t: 3.92, pose: [0.66623, 0.41019, 0.87667, 0.99978, 0.01816, -0.01036, -0.00027], engaged: true, gripper: closed}
  - {t: 3.96, pose: [0.66016, 0.40446, 0.87515, 0.99987, 0.00955, -0.00955, -0.00891], engaged: true, gripper: closed}
  - {t: 4.0, pose: [0.66396, 0.39593, 0.87665, 0.99991, 0.00646, -0.01136, 0.00257], engaged: true, gripper: closed}
  - {t: 4.04, pose: [0.66186, 0.38843, 0.87827, 0.99984, 0.01435, -0.00942, -0.00515], engaged: true, gripper: closed}
  - {t: 4.08, pose: [0.66175, 0.38009, 0.8791, 0.9999, 0.01269, -0.00597, -0.00315], engaged: true, gripper: closed}
  - {t: 4.12, pose: [0.65739, 0.37698, 0.87234, 0.99983, 0.01807, -0.00039, 0.0048], engaged: true, gripper: closed}
  - {t: 4.16, pose: [0.65906, 0.36569, 0.8747, 0.99943, 0.03369, -0.00172, 0.00307], engaged: true, gripper: closed}
  - {t: 4.2, pose: [0.65455, 0.36039, 0.87029, 0.99963, 0.0255, 0.00681, 0.00628], engaged: true, gripper: closed}
  - {t: 4.24, pose: [0.65853, 0.35202, 0.87345, 0.99984, 0.01575, 0.00737, 0.00301], engaged: true, gripper: closed}
  - {t: 4.28, pose: [0.65507, 0.34925, 0.87833, 0.99966, 0.01542, 0.01396, -0.01588], engaged: true, gripper: closed}
  - {t: 4.32, pose: [0.65418, 0.33987, 0.87837, 0.99973, 0.01552, 0.01633, -0.0049], engaged: true, gripper: closed}
  - {t: 4.36, pose: [0.65505, 0.33181, 0.87868, 0.99939, 0.01953, 0.02782, -0.00813], engaged: true, gripper: closed}
  - {t: 4.4, pose: [0.65115, 0.31687, 0.87714, 0.99932, 0.01598, 0.03295, -0.00338], engaged: true, gripper: closed}
  - {t: 4.44, pose: [0.6527, 0.30988, 0.87776, 0.99904, 0.01789, 0.03976, 0.00307], engaged: true, gripper: closed}
  - {t: 4.48, pose: [0.65061, 0.29728, 0.87413, 0.99909, 0.02176, 0.03672, -0.00014], engaged: true, gripper: closed}
  - {t: 4.52, pose: [0.65293, 0.2862, 0.87458, 0.99901, 0.02687, 0.03439, -0.00906], engaged: true, gripper: closed}
  - {t: 4.56, pose: [0.65285, 0.27156, 0.87866, 0.99908, 0.02875, 0.03189, -0.00223], engaged: true, gripper: closed}
  - {t: 4.6, pose: [0.65436, 0.26174, 0.87972, 0.99909, 0.02729, 0.03197, 0.00712], engaged: true, gripper: closed}
  - {t: 4.64, pose: [0.6511, 0.24999, 0.8814, 0.99906, 0.02098, 0.03722, 0.00695], engaged: true, gripper: closed}
  - {t: 4.68, pose: [0.65635, 0.23926, 0.87868, 0.99921, 0.01101, 0.03823, -0.00086], engaged: true, gripper: closed}
  - {t: 4.72, pose: [0.65854, 0.22965, 0.87939, 0.99923, -0.00592, 0.03711, -0.01169], engaged: true, gripper: closed}
  - {t: 4.76, pose: [0.65616, 0.22084, 0.87922, 0.99905, -0.00489, 0.04283, -0.00587], engaged: true, gripper: closed}
  - {t: 4.8, pose: [0.65836, 0.21121, 0.88109, 0.99902, -0.00566, 0.04382, 0.00211], engaged: true, gripper: closed}
  - {t: 4.84, pose: [0.65926, 0.1997, 0.88197, 0.99932, -0.0027, 0.03655, 0.00494], engaged: true, gripper: closed}
  - {t: 4.88, pose: [0.6573, 0.18662, 0.88249, 0.99898, -0.01487, 0.0423, 0.00542], engaged: true, gripper: closed}
  - {t: 4.92, pose: [0.6535, 0.17464, 0.8823, 0.99901, -0.01818, 0.04058, 0.00063], engaged: true, gripper: closed}
  - {t: 4.96, pose: [0.65553, 0.16752, 0.88171, 0.99908, -0.01999, 0.03741, -0.0058], engaged: true, gripper: closed}
  - {t: 5.0, pose: [0.65809, 0.15385, 0.87906, 0.99933, -0.00324, 0.03621, -0.00466], engaged: true, gripper: closed}
  - {t: 5.04, pose: [0.6569, 0.14536, 0.87991, 0.99926, 0.00778, 0.03733, 0.00527], engaged: true, gripper: closed}
  - {t: 5.08, pose: [0.65258, 0.13525, 0.8821, 0.9994, 0.01781, 0.02862, 0.00837], engaged: true, gripper: closed}
  - {t: 5.12, pose: [0.65329, 0.12281, 0.87983, 0.99934, 0.0179, 0.03172, 0.00128], engaged: true, gripper: closed}
  - {t: 5.16, pose: [0.65185, 0.10953, 0.87814, 0.99964, 0.02131, 0.01653, -0.00102], engaged: true, gripper: closed}
  - {t: 5.2, pose: [0.6534, 0.10295, 0.87963, 0.99956, 0.02199, 0.01966, -0.00023], engaged: true, gripper: closed}
  - {t: 5.24, pose: [0.6527, 0.09114, 0.88133, 0.99979, 0.01054, 0.01644, 0.00634], engaged: true, gripper: closed}
  - {t: 5.28, pose: [0.65328, 0.08181, 0.88563, 0.9995, 0.01054, 0.02946, 0.00493], engaged: true, gripper: closed}
  - {t: 5.32, pose: [0.65298, 0.07126, 0.88582, 0.99941, 0.02198, 0.02567, 0.00558], engaged: true, gripper: closed}
  - {t: 5.36, pose: [0.65198, 0.06635, 0.88996, 0.99932, 0.02596, 0.02563, -0.00564], engaged: true, gripper: closed}
  - {t: 5.4, pose: [0.65082, 0.05456, 0.88675, 0.99958, 0.01816, 0.01916, -0.01225], engaged: true, gripper: closed}
  - {t: 5.44, pose: [0.6478, 0.04677, 0.88494, 0.99975, 0.01728, 0.01417, -0.00165], engaged: true, gripper: closed}
  - {t: 5.48, pose: [0.65039, 0.04011, 0.88638, 0.99978, 0.01461, 0.01505, 0.00096], engaged: true, gripper: closed}
  - {t: 5.52, pose: [0.65107, 0.03627, 0.88661, 0.99999, 0.00423, 0.00095, 9.0e-05], engaged: true, gripper: closed}
  - {t: 5.56, pose: [0.65118, 0.0301, 0.88741, 0.99994, 0.00767, 0.00754, 0.00327], engaged: true, gripper: closed}
  - {t: 5.6, pose: [0.65199, 0.02911, 0.88416, 0.99974, 0.00997, 0.00369, 0.02009], engaged: true, gripper: closed}
  - {t: 5.64, pose: [0.6523, 0.01939, 0.88598, 0.99987, 0.01105, -0.00418, 0.01142], engaged: true, gripper: closed}
  - {t: 5.68, pose: [0.652, 0.01791, 0.88721, 0.99984, 0.01512, -0.00229, 0.00929], engaged: true, gripper: closed}
  - {t: 5.72, pose: [0.65033, 0.01044, 0.88954, 0.99969, 0.01797, 0.00544, 0.01651], engaged: true, gripper: closed}
  - {t: 5.76, pose: [0.65074, 0.00279, 0.88759, 0.99953, 0.02141, 0.01061, 0.01938], engaged: true, gripper: closed}
  - {t: 5.8, pose: [0.64838, -0.0035, 0.88734, 0.99964, 0.00797, 0.01429, 0.02119], engaged: true, gripper: closed}
  - {t: 5.84, pose: [0.6511, -0.00367, 0.89174, 0.99992, 0.00251, 0.00549, 0.01075], engaged: true, gripper: closed}
  - {t: 5.88, pose: [0.64698, -0.00322, 0.8903, 0.99976, -0.00454, 0.01311, 0.01725], engaged: true, gripper: closed}
  - {t: 5.92, pose: [0.64734, -0.00464, 0.88418, 0.99989, -0.00515, 0.00959, 0.01044], engaged: true, gripper: closed}
  - {t: 5.96, pose: [0.6449, -0.00445, 0.88588, 0.99988, -0.00668, 0.00531, 0.01284], engaged: true, gripper: closed}
  - {t: 6.0, pose: [0.64754, -0.0047, 0.88783, 0.99992, -0.0029, -0.00132, 0.01242], engaged: true, gripper: closed}
  - {t: 6.04, pose: [0.64978, -0.0062, 0.88766, 0.99971, -0.00839, 0.01085, 0.01983], engaged: true, gripper: closed}
  - {t: 6.08, pose: [0.65269, -0.00627, 0.88577, 0.99946, -0.00222, 0.02578, 0.02043], engaged: true, gripper: closed}
  - {t: 6.12, pose: [0.6517, -0.00515, 0.88857, 0.99952, 0.00344, 0.02139, 0.02215], engaged: true, gripper: closed}
  - {t: 6.16, pose: [0.65091, -0.00764, 0.88339, 0.99928, 0.00773, 0.02212, 0.02991], engaged: true, gripper: closed}
  - {t: 6.2, pose: [0.64804, -0.00638, 0.88353, 0.99958, 0.00587, 0.01509, 0.0241], engaged: true, gripper: closed}
  - {t: 6.24, pose: [0.65008, -0.00861, 0.88126, 0.99973, 0.00869, 0.01321, 0.01718], engaged: true, gripper: closed}
  - {t: 6.28, pose: [0.64868, -0.00392, 0.87888, 0.99971, 0.00902, 0.02003, 0.01013], engaged: true, gripper: closed}
  - {t: 6.32, pose: [0.64862, -0.00341, 0.87367, 0.99984, 0.00706, 0.01627, 0.00081], engaged: true, gripper: closed}
  - {t: 6.36, pose: [0.64945, -0.00476, 0.86714, 0.99974, 0.01977, 0.01037, -0.00494], engaged: true, gripper: closed}
  - {t: 6.4, pose: [0.6535, -0.00556, 0.86359, 0.99984, 0.01624, -0.00485, -0.00655], engaged: true, gripper: closed}
  - {t: 6.44, pose: [0.65653, -0.00563, 0.85959, 0.99984, 0.00904, -0.01377, -0.00748], engaged: true, gripper: closed}
  - {t: 6.48, pose: [0.65309, -0.00622, 0.85131, 0.99992, 0.00924, -0.00323, -0.0085], engaged: true, gripper: closed}
  - {t: 6.52, pose: [0.65248, -0.00205, 0.83842, 0.99979, 0.01605, 0.00363, -0.01184], engaged: true, gripper: closed}
  - {t: 6.56, pose: [0.6517, -0.00285, 0.83401, 0.99983, 0.01211, 0.00841, -0.01094], engaged: true, gripper: closed}
  - {t: 6.6, pose: [0.65047, -0.00075, 0.83183, 0.99964, 0.01308, 0.01686, -0.01654], engaged: true, gripper: closed}
  - {t: 6.64, pose: [0.65034, -0.00132, 0.82987, 0.99968, 0.00607, 0.01582, -0.01868], engaged: true, gripper: closed}
  - {t: 6.68, pose: [0.6469, -0.00037, 0.82939, 0.99975, 0.01007, 0.01662, -0.01065], engaged: true, gripper: closed}
  - {t: 6.72, pose: [0.64812, -0.00605, 0.82789, 0.99985, 0.00205, 0.01532, -0.0081], engaged: true, gripper: closed}
  - {t: 6.76, pose: [0.64193, -0.00384, 0.82813, 0.99987, -0.00097, 0.01571, 0.00158], engaged: true, gripper: closed}
  - {t: 6.8, pose: [0.64467, -0.00408, 0.82787, 0.9997, -0.00656, 0.02343, -0.00156], engaged: true, gripper: closed}
  - {t: 6.84, pose: [0.64432, -0.00654, 0.82934, 0.99984, -0.00276, 0.01685, 0.00545], engaged: true, gripper: closed}
  - {t: 6.88, pose: [0.64151, -0.00791, 0.82903, 0.99997, -0.00599, 0.00062, 0.00427], engaged: true, gripper: closed}
  - {t: 6.92, pose: [0.64181, -0.0082, 0.82732, 0.99998, -0.00346, -0.00255, 0.00382], engaged: true, gripper: closed}
  - {t: 6.96, pose: [0.64621, -0.00327, 0.83566, 0.99995, -0.00491, 0.0071, -0.00433], engaged: true, gripper: closed}
  - {t: 7.0, pose: [0.645, -0.00516, 0.82876, 0.99994, -0.00756, 0.00386, -0.00621], engaged: true, gripper: closed}
  - {t: 7.04, pose: [0.64627, -0.00352, 0.8325, 0.99998, -0.00515, 0.00041, -0.00469], engaged: true, gripper: closed}
  - {t: 7.08, pose: [0.64509, -0.00681, 0.83332, 0.99983, -0.00926, 0.00382, -0.01562], engaged: true, gripper: closed}
  - {t: 7.12, pose: [0.64861, -0.0066, 0.83551, 0.99983, -0.0073, 0.00157, -0.01659], engaged: true, gripper: closed}
  - {t: 7.16, pose: [0.65148, -0.0115, 0.83532, 0.99987, -0.00081, -0.0012, -0.01578], engaged: true, gripper: closed}
  - {t: 7.2, pose: [0.64369, -0.00496, 0.83389, 0.99982, -0.00361, 0.00817, -0.01644], engaged: true, gripper: open}
  - {t: 7.24, pose: [0.64507, -0.00554, 0.83628, 0.99979, -0.00386, 0.00472, -0.0194], engaged: true, gripper: open}
  - {t: 7.28, pose: [0.6458, -0.00544, 0.83458, 0.99994, -0.00314, 0.00709, -0.00812], engaged: true, gripper: open}
  - {t: 7.32, pose: [0.65004, -0.00312, 0.83812, 0.99996, -0.00542, 0.00309, -0.00682], engaged: true, gripper: open}
  - {t: 7.36, pose: [0.64839, 0.00144, 0.83878, 0.99993, -0.00765, -0.00366, -0.00854], engaged: true, gripper: open}
  - {t: 7.4, pose: [0.64099, -0.00487, 0.84073, 0.99997, 0.0007, -0.00638, -0.00328], engaged: true, gripper: open}
  - {t: 7.44, pose: [0.63682, -0.00453, 0.83857, 0.99997, -0.00652, -0.00211, -0.00176], engaged: true, gripper: open}
  - {t: 7.48, pose: [0.62631, -0.00417, 0.84117, 0.99994, 0.00743, -0.00469, -0.0067], engaged: true, gripper: open}
  - {t: 7.52, pose: [0.62115, -0.00172, 0.8435, 0.99991, 0.00981, -0.00102, -0.0094], engaged: true, gripper: open}
  - {t: 7.56, pose: [0.61404, -0.00055, 0.84494, 0.99985, 0.01717, 0.00204, 0.00186], engaged: true, gripper: open}
  - {t: 7.6, pose: [0.60543, 2.0e-05, 0.85068, 0.99961, 0.02758, -0.00401, -0.00241], engaged: true, gripper: open}
  - {t: 7.64, pose: [0.59219, 0.0023, 0.85523, 0.99976, 0.01829, -0.00827, 0.00842], engaged: true, gripper: open}
  - {t: 7.68, pose: [0.58133, 0.00541, 0.86267, 0.99968, 0.01856, -0.01682, 0.00164], engaged: true, gripper: open}
  - {t: 7.72, pose: [0.56701, 0.00738, 0.86586, 0.99978, 0.01618, -0.01257, -0.00478], engaged: true, gripper: open}
  - {t: 7.76, pose: [0.5594, 0.00288, 0.86549, 0.99983, 0.01632, -0.00798, -0.00113], engaged: true, gripper: open}
  - {t: 7.8, pose: [0.54853, 0.00024, 0.87697, 0.99989, 0.00914, -0.00748, -0.00882], engaged: true, gripper: open}
  - {t: 7.84, pose: [0.5477, -0.00233, 0.87377, 0.99994, 0.00247, -0.01007, 0.00238], engaged: true, gripper: open}
  - {t: 7.88, pose: [0.53978, 0.00143, 0.87647, 0.99997, 0.00497, -8.0e-05, -0.00632], engaged: true, gripper: open}
  - {t: 7.92, pose: [0.53935, -0.00347, 0.87798, 0.99991, 0.00038, -0.00722, -0.01086], engaged: true, gripper: open}
  - {t: 7.96, pose: [0.53265, -0.00281, 0.88104, 0.99984, 0.00796, 0.00976, -0.01274], engaged: true, gripper: open}
  - {t: 8.0, pose: [0.53578, -0.00369, 0.88147, 0.99993, 0.00731, 0.00736, -0.00624], engaged: true, gripper: open}
  - {t: 8.04, pose: [0.53617, -0.00211, 0.8773, 0.99992, -0.0087, 0.00084, -0.00914], engaged: true, gripper: open}
  - {t: 8.08, pose: [0.53544, -0.00718, 0.87915, 0.9999, -0.00624, -0.00379, -0.0119], engaged: true, gripper: open}
  - {t: 8.12, pose: [0.53822, -0.00503, 0.87611, 0.99994, -0.00417, -0.00947, -0.00207], engaged: true, gripper: open}
  - {t: 8.16, pose: [0.53532, -0.00556, 0.87515, 0.99994, 0.00261, -0.01052, -0.00298], engaged: true, gripper: open}
  - {t: 8.2, pose: [0.54136, -0.00579, 0.86758, 0.99993, -0.00142, -0.00289, -0.01153], engaged: true, gripper: open}
  - {t: 8.24, pose: [0.54083, -0.00624, 0.86966, 0.9999, 0.00103, -0.01414, -0.00209], engaged: true, gripper: open}
  - {t: 8.28, pose: [0.53999, -0.00066, 0.87392, 0.99995, 0.00495, -0.00743, -0.00373], engaged: true, gripper: open}
  - {t: 8.32, pose: [0.53822, 0.00094, 0.87344, 0.99987, 0.00173, -0.0054, -0.0152], engaged: true, gripper: open}
  - {t: 8.36, pose: [0.53761, 0.00266, 0.87571, 0.99982, 0.00261, -0.00773, -0.01684], engaged: true, gripper: open}
  - {t: 8.4, pose: [0.5321, 0.00454, 0.87527, 0.99987, 0.00311, -0.01281, -0.00915], engaged: true, gripper: open}
  - {t: 8.44, pose: [0.53467, 0.00596, 0.88119, 0.99994, 0.01012, -0.00284, -0.00393], engaged: true, gripper: open}
  - {t: 8.48, pose: [0.53316, 0.00528, 0.88021, 0.9999, 0.0071, -0.00426, -0.01119], engaged: true, gripper: open}
  - {t: 8.52, pose: [0.53001, 0.00944, 0.8818, 0.99988, 0.01338, -0.00647, -0.00392], engaged: true, gripper: open}
  - {t: 8.56, pose: [0.52919, 0.01086, 0.88464, 0.99986, 0.01601, -0.00373, -0.00181], engaged: true, gripper: open}
  - {t: 8.6, pose: [0.52879, 0.0133, 0.88739, 0.99982, 0.0189, 0.00229, 0.00204], engaged: true, gripper: open}
  - {t: 8.64, pose: [0.52965, 0.01698, 0.88741, 0.99985, 0.01706, 0.00222, 0.00175], engaged: true, gripper: open}
  - {t: 8.68, pose: [0.53266, 0.02342, 0.88565, 0.99975, 0.02149, -0.0066, -0.00101], engaged: true, gripper: open}
  - {t: 8.72, pose: [0.53533, 0.02751, 0.89037, 0.99956, 0.02533, -0.01564, 0.00124], engaged: true, gripper: open}
  - {t: 8.76, pose: [0.53514, 0.02861, 0.8878, 0.99951, 0.02998, -0.00817, 0.00458], engaged: true, gripper: open}
  - {t: 8.8, pose: [0.53519, 0.04072, 0.89374, 0.99942, 0.03206, -0.01159, 0.0023], engaged: true, gripper: open}
  - {t: 8.84, pose: [0.53173, 0.04435, 0.89788, 0.99934, 0.03075, -0.01692, -0.00939], engaged: true, gripper: open}
  - {t: 8.88, pose: [0.53106, 0.05564, 0.89917, 0.99958, 0.02432, -0.01569, -0.00081], engaged: true, gripper: open}
  - {t: 8.92, pose: [0.53349, 0.05888, 0.90135, 0.99956, 0.02812, -0.00864, 0.0038], engaged: true, gripper: open}
  - {t: 8.96, pose: [0.52929, 0.06602, 0.90185, 0.99947, 0.03029, -0.01142, 0.00141], engaged: true, gripper: open}
  - {t: 9.0, pose: [0.52636, 0.06985, 0.90654, 0.99971, 0.02414, -7.0e-05, 0.00203], engaged: true, gripper: open}
  - {t: 9.04, pose: [0.5247, 0.07762, 0.90873, 0.99987, 0.0151, 0.00475, 0.00413], engaged: true, gripper: open}
  - {t: 9.08, pose: [0.52546, 0.0835, 0.90804, 0.99989, 0.01105, 0.00407, -0.00932], engaged: true, gripper: open}
  - {t: 9.12, pose: [0.51771, 0.08878, 0.90907, 0.99985, 0.00933, 0.01105, -0.00959], engaged: true, gripper: open}
  - {t: 9.16, pose: [0.51794, 0.09423, 0.90826, 0.99992, 0.01068, 0.00728, -0.00049], engaged: true, gripper: open}
  - {t: 9.2, pose: [0.51226, 0.10479, 0.91072, 0.99994, -0.0026, 0.00548, -0.00942], engaged: true, gripper: open}
  - {t: 9.24, pose: [0.51574, 0.10989, 0.9098, 0.99989, 0.00135, 0.00546, -0.01392], engaged: true, gripper: open}
  - {t: 9.28, pose: [0.51279, 0.12053, 0.91453, 0.99988, 0.00371, -6.0e-05, -0.01493], engaged: true, gripper: open}
  - {t: 9.32, pose: [0.51569, 0.12354, 0.9156, 0.99995, 0.00061, -0.00512, 0.00815], engaged: true, gripper: open}
  - {t: 9.36, pose: [0.51327, 0.13702, 0.92009, 0.99997, 0.00505, 0.00528, -0.00088], engaged: true, gripper: open}
  - {t: 9.4, pose: [0.51714, 0.14196, 0.92256, 0.99995, 0.00159, 0.00831, -0.00438], engaged: true, gripper: open}
  - {t: 9.44, pose: [0.51379, 0.15133, 0.92904, 0.9999, 0.0059, 0.01239, -0.00333], engaged: true, gripper: open}
  - {t: 9.48, pose: [0.51041, 0.15806, 0.93488, 0.99993, 0.01036, 0.00477, 0.00257], engaged: true, gripper: open}
  - {t: 9.52, pose: [0.51262, 0.16574, 0.93991, 0.9999, 0.0138, -0.00104, 0.0028], engaged: true, gripper: open}
  - {t: 9.56, pose: [0.50785, 0.17025, 0.94433, 0.99991, 0.00848, -0.00543, 0.00905], engaged: true, gripper: open}
  - {t: 9.6, pose: [0.50662, 0.17643, 0.94586, 0.99983, 0.0123, -0.00137, 0.01337], engaged: true, gripper: open}
  - {t: 9.64, pose: [0.50059, 0.18176, 0.95054, 0.99982, 0.01465, -0.00126, 0.0117], engaged: true, gripper: open}
  - {t: 9.68, pose: [0.50311, 0.18846, 0.94627, 0.99986, 0.01366, -0.00386, 0.00859], engaged: true, gripper: open}
  - {t: 9.72, pose: [0.50259, 0.20268, 0.95284, 0.9999, 0.01424, -0.00156, 0.00182], engaged: true, gripper: open}
  - {t: 9.76, pose: [0.50565, 0.21176, 0.95837, 0.99995, 0.00546, -0.00508, 0.00638], engaged: true, gripper: open}
  - {t: 9.8, pose: [0.50439, 0.22067, 0.95703, 0.99988, 0.01416, -0.00277, 0.00592], engaged: true, gripper: open}
  - {t: 9.84, pose: [0.50361, 0.23092, 0.96286, 0.99991, 0.00934, -0.00449, 0.00846], engaged: true, gripper: open}
  - {t: 9.88, pose: [0.50561, 0.23972, 0.96579, 0.99998, 0.00589, -0.00102, 0.00121], engaged: true, gripper: open}
  - {t: 9.92, pose: [0.50545, 0.24447, 0.96477, 0.99999, -0.00072, -0.00189, 0.00264], engaged: true, gripper: open}
  - {t: 9.96, pose: [0.50229, 0.24886, 0.96478, 0.99996, 0.00754, -0.00329, -0.00254], engaged: true, gripper: open}
  - {t: 10.0, pose: [0.49743, 0.25076, 0.96657, 0.99993, 0.00919, -0.00675, 0.00139], engaged: true, gripper: open}
  - {t: 10.04, pose: [0.50027, 0.26064, 0.96871, 0.99985, 0.0145, -0.00892, 0.00318], engaged: true, gripper: open}
  - {t: 10.08, pose: [0.50052, 0.26305, 0.96816, 0.99979, 0.01879, -0.00733, 0.00457], engaged: true, gripper: open}
  - {t: 10.12, pose: [0.50353, 0.26286, 0.97328, 0.99978, 0.01713, 0.00526, 0.01059], engaged: true, gripper: open}
  - {t: 10.16, pose: [0.49643, 0.26926, 0.97079, 0.99982, 0.00596, 0.01277, 0.01258], engaged: true, gripper: open}
  - {t: 10.2, pose: [0.49896, 0.26875, 0.97312, 0.99974, 0.00592, 0.0183, 0.01253], engaged: true, gripper: open}
  - {t: 10.24, pose: [0.49768, 0.27081, 0.97218, 0.99977, 0.00876, 0.01943, -0.00235], engaged: true, gripper: open}
  - {t: 10.28, pose: [0.49757, 0.27534, 0.97173, 0.99954, 0.02072, 0.02201, -0.0037], engaged: true, gripper: open}
  - {t: 10.32, pose: [0.4955, 0.28094, 0.97413, 0.99956, 0.02204, 0.01956, 0.00171], engaged: true, gripper: open}
  - {t: 10.36, pose: [0.49684, 0.28202, 0.97145, 0.99982, 0.01565, 0.01046, 0.00217], engaged: true, gripper: open}
  - {t: 10.4, pose: [0.49629, 0.2894, 0.97537, 0.99977, 0.01176, 0.0151, 0.00975], engaged: true, gripper: open}
  - {t: 10.44, pose: [0.4972, 0.29333, 0.9758, 0.99981, 0.01737, 0.00891, 0.00016], engaged: true, gripper: open}
  - {t: 10.48, pose: [0.49979, 0.29446, 0.97806, 0.99989, 0.01392, 0.00534, -0.0], engaged: true, gripper: open}
  - {t: 10.52, pose: [0.49788, 0.29622, 0.97779, 0.99994, 0.01037, 0.00181, 0.00033], engaged: true, gripper: open}
  - {t: 10.56, pose: [0.49966, 0.29851, 0.97997, 0.99995, 0.0082, 0.00026, -0.00545], engaged: true, gripper: open}
  - {t: 10.6, pose: [0.49907, 0.29797, 0.98224, 0.99998, 0.00512, 0.0015, -0.00375], engaged: true, gripper: open}
  - {t: 10.64, pose: [0.49984, 0.29916, 0.98171, 0.99999, 0.00227, 0.00091, -0.00471], engaged: true, gripper: open}
  - {t: 10.68, pose: [0.49986, 0.29957, 0.98315, 1.0, 0.0007, -0.00106, -0.00107], engaged: true, gripper: open}
  - {t: 10.72, pose: [0.50056, 0.29984, 0.98234, 1.0, -0.0005, 2.0e-05, -0.00121], engaged: true, gripper: open}
  - {t: 10.76, pose: [0.49987, 0.29969, 0.98205, 1.0, -4.0e-05, 0.00094, -0.00064], engaged: true, gripper: open}
  - {t: 10.8, pose: [0.5, 0.3, 0.982, 1.0, 0.0, 0.0, 0.0], engaged: true, gripper: open}
  right:
  - {t: 0.0, pose: [0.5, -0.3, 0.982, 0.0, 0.0, 0.0, 1.0], engaged: true, gripper: open}
  - {t: 10.8, pose: [0.5, -0.3, 0.982, 0.0, 0.0, 0.0, 1.0], engaged: true, gripper: open}
task: {arm: left, pick: brick, place: [0.657, -0.0023, 0.76]}
