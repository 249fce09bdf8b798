name: pick_place_049
meta:
  seed: 49
  kind: shelf
  language: es
  style: careless
  named: [mustard]
  distractors_near: [ketchup]
  distractors_far: [mug]
  generator_version: 2
  attempt: 10
  rejected: ['attempt 0: seed 49 attempt 0: no passage for the hand past thermos (over 0.092, front 0.015, behind
      0.140 m short)', 'attempt 1: start posture: arm_right_7_link 0.049 m from the mustard (< 0.050)', 'attempt
      2: careless path: hand_left_ring_flex_3_link 0.042 m from the unnamed apple at t = 7.52 s (< 0.050)', 'attempt
      3: careless path: arm_left_7_link 0.047 m from the unnamed sugar at t = 5.32 s (< 0.050)', 'attempt 4: start
      posture: arm_left_7_link 0.041 m from the mustard (< 0.050)', 'attempt 5: seed 49 attempt 5: no passage for
      the hand past sugar (over 0.051, front 0.039, behind 0.102 m short)', 'attempt 6: seed 49 attempt 6: no passage
      for the hand past ketchup (over 0.043, front 0.029, behind 0.099 m short)', 'attempt 7: start posture: arm_left_7_link
      0.044 m from the cereal (< 0.050)', 'attempt 8: seed 49 attempt 8: no passage for the hand past ketchup (over
      0.049, front 0.035, behind 0.076 m short)', 'attempt 9: careless path: arm_right_7_link 0.041 m from the unnamed
      orange at t = 6.84 s (< 0.050)']
robot:
  model: tiago_dual
  base: [0.0, 0.0, 0.0]
  joints:
    torso_lift_joint: 0.3
    head_1_joint: 0.0
    head_2_joint: -0.75
    arm_left_1_joint: 0.5272
    arm_left_2_joint: 0.7461
    arm_left_3_joint: 1.1732
    arm_left_4_joint: 2.294
    arm_left_5_joint: -1.5487
    arm_left_6_joint: -1.1018
    arm_left_7_joint: -0.8368
    arm_right_1_joint: 0.5335
    arm_right_2_joint: 0.7406
    arm_right_3_joint: 1.1739
    arm_right_4_joint: 2.2875
    arm_right_5_joint: -1.5525
    arm_right_6_joint: -1.1016
    arm_right_7_joint: -0.8302
objects:
- {name: shelf, description: wooden shelf, shape: box, size: [0.597, 1.291, 0.721], pose: [0.7185, 0.0, 0.3605,
    0.0, 0.0, 0.0, 1.0], color: [0.55, 0.38, 0.22, 1.0]}
- {name: shelf_top, description: shelf board, shape: box, size: [0.597, 1.291, 0.03], pose: [0.7185, 0.0, 1.151,
    0.0, 0.0, 0.0, 1.0], color: [0.85, 0.85, 0.82, 1.0]}
- {name: shelf_back, description: shelf back panel, shape: box, size: [0.03, 1.291, 0.415], pose: [1.032, 0.0, 0.9285,
    0.0, 0.0, 0.0, 1.0], color: [0.85, 0.85, 0.82, 1.0]}
- {name: orange, description: orange, shape: sphere, size: [0.037], pose: [0.688, -0.4111, 0.759, 0.0, 0.0, 0.0,
    1.0], color: [1.0, 0.55, 0.05, 1.0]}
- {name: mustard, description: yellow mustard bottle, shape: cylinder, size: [0.029, 0.207], pose: [0.6749, -0.2138,
    0.8255, 0.0, 0.0, 0.0, 1.0], color: [0.95, 0.8, 0.1, 1.0]}
- {name: ketchup, description: red sauce bottle, shape: cylinder, size: [0.035, 0.199], pose: [0.6629, 0.16, 0.8215,
    0.0, 0.0, 0.0, 1.0], color: [0.8, 0.08, 0.08, 1.0]}
- {name: mug, description: white mug, shape: cylinder, size: [0.043, 0.092], pose: [0.5572, 0.5575, 0.768, 0.0,
    0.0, 0.0, 1.0], color: [0.93, 0.93, 0.93, 1.0]}
speech:
- {t: 0.5, text: evita la mostaza}
operator:
  rate_hz: 50.0
  frame: {left: hand_left_grasping_frame, right: hand_right_grasping_frame}
  left:
  - {t: 0.0, pose: [0.5, 0.3, 0.981, 1.0, 0.0, 0.0, 0.0], engaged: true, gripper: open}
  - {t: 10.84, pose: [0.5, 0.3, 0.981, 1.0, 0.0, 0.0, 0.0], engaged: true, gripper: open}
  right:
  - {t: 0.0, pose: [0.5, -0.3, 0.981, 0.0, 0.0, 0.0, 1.0], engaged: true, gripper: open}
  - {t: 0.04, pose: [0.50033, -0.29995, 0.98135, 0.00031, -0.00018, 0.00061, 1.0], engaged: true, gripper: open}
  - {t: 0.08, pose: [0.5012, -0.3007, 0.98144, 0.00133, -0.00014, 0.00082, 1.0], engaged: true, gripper: open}
  - {t: 0.12, pose: [0.50299, -0.3006, 0.98229, 0.00181, 0.00194, -0.00133, 1.0], engaged: true, gripper: open}
  - {t: 0.16, pose: [0.50412, -0.30231, 0.98207, 0.00285, 0.00456, 0.00079, 0.99999], engaged: true, gripper: open}
  - {t: 0.2, pose: [0.50617, -0.3018, 0.98147, 0.00748, 0.00661, -0.00154, 0.99995], engaged: true, gripper: open}
  - {t: 0.24, pose: [0.50841, -0.30454, 0.97954, 0.01358, 0.00724, 0.00266, 0.99988], engaged: true, gripper: open}
  - {t: 0.28, pose: [0.50802, -0.3049, 0.98125, 0.00838, 0.00552, 0.00021, 0.99995], engaged: true, gripper: open}
  - {t: 0.32, pose: [0.50899, -0.3073, 0.97728, 0.00883, 0.0096, 0.00774, 0.99988], engaged: true, gripper: open}
  - {t: 0.36, pose: [0.5105, -0.30785, 0.97427, 0.00762, 0.00862, 0.0099, 0.99988], engaged: true, gripper: open}
  - {t: 0.4, pose: [0.51783, -0.31298, 0.97505, 0.02628, 0.00609, 0.003, 0.99963], engaged: true, gripper: open}
  - {t: 0.44, pose: [0.51989, -0.31598, 0.97145, 0.02178, 0.00486, 0.01061, 0.99969], engaged: true, gripper: open}
  - {t: 0.48, pose: [0.52109, -0.31739, 0.9665, 0.02747, 0.0045, 0.00784, 0.99958], engaged: true, gripper: open}
  - {t: 0.52, pose: [0.51859, -0.31974, 0.96499, 0.01968, 0.00647, 0.00172, 0.99978], engaged: true, gripper: open}
  - {t: 0.56, pose: [0.52014, -0.32546, 0.95633, 0.00723, 0.0232, 0.00386, 0.9997], engaged: true, gripper: open}
  - {t: 0.6, pose: [0.5213, -0.32904, 0.95366, 0.00279, 0.02799, -0.00919, 0.99956], engaged: true, gripper: open}
  - {t: 0.64, pose: [0.52594, -0.33111, 0.94822, 0.00916, 0.03477, -0.01101, 0.99929], engaged: true, gripper: open}
  - {t: 0.68, pose: [0.52919, -0.33821, 0.93993, 0.01168, 0.02487, -0.0099, 0.99957], engaged: true, gripper: open}
  - {t: 0.72, pose: [0.52645, -0.34053, 0.93203, 0.0035, 0.02056, -0.01565, 0.99966], engaged: true, gripper: open}
  - {t: 0.76, pose: [0.53119, -0.34939, 0.92652, -0.00421, 0.03337, -0.01132, 0.99937], engaged: true, gripper: open}
  - {t: 0.8, pose: [0.53495, -0.35527, 0.91793, 0.00336, 0.03425, -0.00877, 0.99937], engaged: true, gripper: open}
  - {t: 0.84, pose: [0.53808, -0.36129, 0.91315, 0.00174, 0.03024, -0.01156, 0.99947], engaged: true, gripper: open}
  - {t: 0.88, pose: [0.539, -0.36673, 0.91037, 0.01575, 0.0279, -0.00935, 0.99944], engaged: true, gripper: open}
  - {t: 0.92, pose: [0.54251, -0.37115, 0.89956, 0.01306, 0.0286, -0.0145, 0.9994], engaged: true, gripper: open}
  - {t: 0.96, pose: [0.5466, -0.37194, 0.89204, 0.00917, 0.01965, -0.00998, 0.99972], engaged: true, gripper: open}
  - {t: 1.0, pose: [0.5486, -0.37805, 0.88804, 0.01155, 0.01853, -0.01085, 0.9997], engaged: true, gripper: open}
  - {t: 1.04, pose: [0.55173, -0.38303, 0.88141, 0.00924, 0.01247, -0.00857, 0.99984], engaged: true, gripper: open}
  - {t: 1.08, pose: [0.55479, -0.39211, 0.87694, 0.00168, 0.00486, -0.01689, 0.99984], engaged: true, gripper: open}
  - {t: 1.12, pose: [0.55522, -0.39468, 0.86593, 6.0e-05, 0.001, -0.00918, 0.99996], engaged: true, gripper: open}
  - {t: 1.16, pose: [0.55617, -0.39802, 0.86237, -0.01199, -0.00593, -0.01202, 0.99984], engaged: true, gripper: open}
  - {t: 1.2, pose: [0.55959, -0.40062, 0.86121, -0.00523, -0.0077, -0.00992, 0.99991], engaged: true, gripper: open}
  - {t: 1.24, pose: [0.56266, -0.40524, 0.85414, -0.00574, -0.01067, -0.00946, 0.99988], engaged: true, gripper: open}
  - {t: 1.28, pose: [0.56298, -0.40787, 0.84729, -0.01444, -0.00833, -0.00878, 0.99982], engaged: true, gripper: open}
  - {t: 1.32, pose: [0.56624, -0.40781, 0.84307, -0.01382, -0.0113, -0.00123, 0.99984], engaged: true, gripper: open}
  - {t: 1.36, pose: [0.56298, -0.40962, 0.8424, -0.00589, -0.00704, 0.00524, 0.99994], engaged: true, gripper: open}
  - {t: 1.4, pose: [0.56252, -0.40766, 0.84176, -0.01283, -0.00752, 0.01055, 0.99983], engaged: true, gripper: open}
  - {t: 1.44, pose: [0.56711, -0.41396, 0.83965, -0.01907, 0.00083, 0.007, 0.99979], engaged: true, gripper: open}
  - {t: 1.48, pose: [0.56672, -0.41319, 0.83542, -0.01914, 0.00045, 0.01215, 0.99974], engaged: true, gripper: open}
  - {t: 1.52, pose: [0.56376, -0.41878, 0.83511, -0.01589, 0.02017, 0.00571, 0.99965], engaged: true, gripper: open}
  - {t: 1.56, pose: [0.56711, -0.41919, 0.83482, -0.01782, 0.00087, 0.01253, 0.99976], engaged: true, gripper: open}
  - {t: 1.6, pose: [0.56616, -0.42099, 0.83504, -0.01544, 0.00742, 0.01546, 0.99973], engaged: true, gripper: open}
  - {t: 1.64, pose: [0.56792, -0.41388, 0.84166, -0.01129, 0.01214, 0.02316, 0.99959], engaged: true, gripper: open}
  - {t: 1.68, pose: [0.56562, -0.41754, 0.83875, -0.00572, 0.01133, 0.03018, 0.99946], engaged: true, gripper: open}
  - {t: 1.72, pose: [0.56792, -0.41654, 0.83996, 0.00408, 0.01042, 0.03651, 0.99927], engaged: true, gripper: open}
  - {t: 1.76, pose: [0.56911, -0.41142, 0.84082, 0.00576, 0.02386, 0.04684, 0.9986], engaged: true, gripper: open}
  - {t: 1.8, pose: [0.56756, -0.41552, 0.83746, 0.01029, 0.01182, 0.03144, 0.99938], engaged: true, gripper: open}
  - {t: 1.84, pose: [0.56823, -0.41536, 0.83673, 0.00423, 0.00179, 0.02649, 0.99964], engaged: true, gripper: open}
  - {t: 1.88, pose: [0.57914, -0.41266, 0.83862, 0.00446, -0.0012, 0.02171, 0.99975], engaged: true, gripper: open}
  - {t: 1.92, pose: [0.58077, -0.41593, 0.83762, -0.0043, 0.00788, 0.01584, 0.99983], engaged: true, gripper: open}
  - {t: 1.96, pose: [0.58922, -0.41461, 0.83735, -0.00862, 0.00648, 0.01858, 0.99977], engaged: true, gripper: open}
  - {t: 2.0, pose: [0.59776, -0.41132, 0.83519, -0.01059, 0.01338, 0.01235, 0.99978], engaged: true, gripper: open}
  - {t: 2.04, pose: [0.60573, -0.41342, 0.8345, -0.00939, 0.01654, 0.0098, 0.99977], engaged: true, gripper: open}
  - {t: 2.08, pose: [0.61258, -0.40824, 0.83831, -0.0076, 0.00981, 0.01001, 0.99987], engaged: true, gripper: open}
  - {t: 2.12, pose: [0.62036, -0.40939, 0.84007, -0.00356, -0.00374, 0.01573, 0.99986], engaged: true, gripper: open}
  - {t: 2.16, pose: [0.63107, -0.40763, 0.83843, -0.00605, -0.0024, 0.01755, 0.99982], engaged: true, gripper: open}
  - {t: 2.2, pose: [0.64047, -0.41186, 0.83835, -0.00431, 0.01136, 0.00755, 0.9999], engaged: true, gripper: open}
  - {t: 2.24, pose: [0.64618, -0.40839, 0.83799, -0.01003, 0.01728, 0.0056, 0.99978], engaged: true, gripper: open}
  - {t: 2.28, pose: [0.65505, -0.4036, 0.83795, -0.00807, 0.0166, 0.0084, 0.99979], engaged: true, gripper: open}
  - {t: 2.32, pose: [0.66429, -0.40664, 0.83814, 0.00276, 0.01802, 0.00424, 0.99982], engaged: true, gripper: open}
  - {t: 2.36, pose: [0.66913, -0.4082, 0.83977, 0.00181, 0.01282, -0.00043, 0.99992], engaged: true, gripper: open}
  - {t: 2.4, pose: [0.68047, -0.40952, 0.84003, -0.00025, 0.0165, 0.0021, 0.99986], engaged: true, gripper: open}
  - {t: 2.44, pose: [0.6854, -0.40837, 0.84104, -0.00245, 0.01301, 0.00541, 0.9999], engaged: true, gripper: open}
  - {t: 2.48, pose: [0.68657, -0.4128, 0.83791, 0.00808, 0.0043, 0.00763, 0.99993], engaged: true, gripper: open}
  - {t: 2.52, pose: [0.68672, -0.40999, 0.83654, 0.01825, 0.00356, 0.011, 0.99977], engaged: true, gripper: open}
  - {t: 2.56, pose: [0.68551, -0.41121, 0.83811, 0.02441, 0.01001, 0.01131, 0.99959], engaged: true, gripper: open}
  - {t: 2.6, pose: [0.68657, -0.4074, 0.83936, 0.02432, 0.00505, 0.02105, 0.99947], engaged: true, gripper: open}
  - {t: 2.64, pose: [0.69056, -0.41045, 0.84091, 0.01815, 0.01258, 0.02005, 0.99955], engaged: true, gripper: open}
  - {t: 2.68, pose: [0.68519, -0.40804, 0.84518, 0.00776, 0.00448, 0.0214, 0.99973], engaged: true, gripper: open}
  - {t: 2.72, pose: [0.68744, -0.41249, 0.84311, 0.00504, 0.009, 0.01565, 0.99982], engaged: true, gripper: open}
  - {t: 2.76, pose: [0.69289, -0.40948, 0.84745, -0.00679, 0.00903, 0.02456, 0.99963], engaged: true, gripper: open}
  - {t: 2.8, pose: [0.69278, -0.41244, 0.84466, -0.00074, -0.0051, 0.02124, 0.99976], engaged: true, gripper: open}
  - {t: 2.84, pose: [0.69021, -0.41108, 0.84388, -0.0034, 0.00183, 0.02028, 0.99979], engaged: true, gripper: open}
  - {t: 2.88, pose: [0.69248, -0.40994, 0.84376, 0.00083, -0.00073, 0.02528, 0.99968], engaged: true, gripper: open}
  - {t: 2.92, pose: [0.6869, -0.40788, 0.84205, -0.0074, 0.00287, 0.02885, 0.99955], engaged: true, gripper: open}
  - {t: 2.96, pose: [0.69123, -0.41217, 0.83937, -0.00545, 0.00471, 0.02566, 0.99964], engaged: true, gripper: open}
  - {t: 3.0, pose: [0.69209, -0.41142, 0.84123, -0.0066, 0.01162, 0.02726, 0.99954], engaged: true, gripper: open}
  - {t: 3.04, pose: [0.69042, -0.41021, 0.83811, -0.02249, 0.00303, 0.03123, 0.99925], engaged: true, gripper: open}
  - {t: 3.08, pose: [0.69147, -0.41407, 0.8406, -0.01002, -0.00144, 0.02336, 0.99968], engaged: true, gripper: closed}
  - {t: 3.12, pose: [0.68681, -0.41491, 0.84194, -0.01183, -0.00919, 0.02176, 0.99965], engaged: true, gripper: closed}
  - {t: 3.16, pose: [0.68609, -0.41265, 0.8419, -0.00948, -0.00203, 0.02645, 0.9996], engaged: true, gripper: closed}
  - {t: 3.2, pose: [0.68785, -0.41056, 0.84113, -0.0042, -0.00313, 0.02603, 0.99965], engaged: true, gripper: closed}
  - {t: 3.24, pose: [0.68615, -0.4112, 0.8476, -0.01267, -0.00793, 0.0257, 0.99956], engaged: true, gripper: closed}
  - {t: 3.28, pose: [0.68718, -0.41117, 0.85133, -0.00784, -0.00661, 0.02747, 0.99957], engaged: true, gripper: closed}
  - {t: 3.32, pose: [0.68952, -0.40939, 0.85305, -0.01476, 0.00733, 0.02922, 0.99944], engaged: true, gripper: closed}
  - {t: 3.36, pose: [0.68782, -0.41031, 0.85712, -0.0138, 0.00141, 0.03481, 0.9993], engaged: true, gripper: closed}
  - {t: 3.4, pose: [0.69252, -0.40926, 0.86367, -0.02053, 0.00023, 0.03153, 0.99929], engaged: true, gripper: closed}
  - {t: 3.44, pose: [0.69338, -0.40731, 0.86716, -0.02086, 0.00542, 0.02513, 0.99945], engaged: true, gripper: closed}
  - {t: 3.48, pose: [0.68742, -0.4108, 0.87207, -0.01943, 0.01302, 0.02937, 0.99929], engaged: true, gripper: closed}
  - {t: 3.52, pose: [0.69261, -0.41247, 0.87491, -0.02418, 0.00589, 0.0283, 0.99929], engaged: true, gripper: closed}
  - {t: 3.56, pose: [0.69411, -0.41189, 0.87896, -0.02069, 0.00856, 0.01953, 0.99956], engaged: true, gripper: closed}
  - {t: 3.6, pose: [0.69745, -0.41419, 0.87737, -0.02256, 0.01496, 0.01578, 0.99951], engaged: true, gripper: closed}
  - {t: 3.64, pose: [0.69626, -0.41174, 0.87389, -0.02026, 0.00331, 0.00365, 0.99978], engaged: true, gripper: closed}
  - {t: 3.68, pose: [0.69504, -0.41657, 0.87482, -0.00799, -0.01191, 0.00121, 0.9999], engaged: true, gripper: closed}
  - {t: 3.72, pose: [0.6983, -0.41651, 0.87656, -0.01446, -0.01353, -0.00661, 0.99978], engaged: true, gripper: closed}
  - {t: 3.76, pose: [0.69754, -0.41567, 0.87591, -0.00961, -0.01087, -0.00783, 0.99986], engaged: true, gripper: closed}
  - {t: 3.8, pose: [0.69308, -0.41372, 0.87906, -0.00846, -0.01623, -0.00923, 0.99979], engaged: true, gripper: closed}
  - {t: 3.84, pose: [0.69344, -0.4124, 0.87696, -0.00848, -0.01688, -0.0103, 0.99977], engaged: true, gripper: closed}
  - {t: 3.88, pose: [0.69194, -0.4048, 0.87583, -0.00594, -0.01345, -0.00662, 0.99987], engaged: true, gripper: closed}
  - {t: 3.92, pose: [0.69092, -0.40444, 0.8798, -0.02125, -0.01349, 0.00102, 0.99968], engaged: true, gripper: closed}
  - {t: 3.96, pose: [0.6904, -0.39609, 0.87999, -0.00224, -0.01452, -0.00031, 0.99989], engaged: true, gripper: closed}
  - {t: 4.0, pose: [0.69126, -0.39549, 0.87966, -0.00696, -0.03064, 0.00035, 0.99951], engaged: true, gripper: closed}
  - {t: 4.04, pose: [0.68973, -0.39368, 0.88227, -0.00322, -0.02606, 0.01171, 0.99959], engaged: true, gripper: closed}
  - {t: 4.08, pose: [0.6922, -0.39096, 0.88239, -0.00274, -0.01082, 0.01026, 0.99989], engaged: true, gripper: closed}
  - {t: 4.12, pose: [0.68989, -0.38538, 0.88111, 0.00045, -0.01181, 0.01692, 0.99979], engaged: true, gripper: closed}
  - {t: 4.16, pose: [0.68762, -0.38146, 0.88094, -0.00186, -0.009, 0.01075, 0.9999], engaged: true, gripper: closed}
  - {t: 4.2, pose: [0.69291, -0.38223, 0.87863, -0.00217, -0.00225, 0.01541, 0.99988], engaged: true, gripper: closed}
  - {t: 4.24, pose: [0.68849, -0.37859, 0.87793, -0.00396, -0.00962, 0.02171, 0.99971], engaged: true, gripper: closed}
  - {t: 4.28, pose: [0.69053, -0.3744, 0.87761, -0.00753, -0.01626, 0.01335, 0.99975], engaged: true, gripper: closed}
  - {t: 4.32, pose: [0.68559, -0.36538, 0.87759, -0.00026, -0.01668, 0.01551, 0.99974], engaged: true, gripper: closed}
  - {t: 4.36, pose: [0.68643, -0.36147, 0.87944, -0.00139, -0.00904, 0.01173, 0.99989], engaged: true, gripper: closed}
  - {t: 4.4, pose: [0.68584, -0.35308, 0.87693, -0.00824, -0.00823, 0.0139, 0.99984], engaged: true, gripper: closed}
  - {t: 4.44, pose: [0.68666, -0.34917, 0.87465, -0.00297, -0.01373, 0.01312, 0.99982], engaged: true, gripper: closed}
  - {t: 4.48, pose: [0.68767, -0.33984, 0.87591, -0.00219, -0.01845, 0.01108, 0.99977], engaged: true, gripper: closed}
  - {t: 4.52, pose: [0.68987, -0.32737, 0.8799, -0.00316, -0.02213, 0.0007, 0.99975], engaged: true, gripper: closed}
  - {t: 4.56, pose: [0.68541, -0.3184, 0.87894, -0.0078, -0.02564, -0.00618, 0.99962], engaged: true, gripper: closed}
  - {t: 4.6, pose: [0.6855, -0.31188, 0.88034, 0.00065, -0.02213, -0.00873, 0.99972], engaged: true, gripper: closed}
  - {t: 4.64, pose: [0.68861, -0.2979, 0.87983, -0.00508, -0.02005, -0.00945, 0.99974], engaged: true, gripper: closed}
  - {t: 4.68, pose: [0.68365, -0.28608, 0.88364, -0.00119, -0.01605, -0.01601, 0.99974], engaged: true, gripper: closed}
  - {t: 4.72, pose: [0.68799, -0.27603, 0.88791, 0.00485, -0.01646, -0.01001, 0.9998], engaged: true, gripper: closed}
  - {t: 4.76, pose: [0.69103, -0.26062, 0.88263, 0.00631, -0.01669, -0.00453, 0.99983], engaged: true, gripper: closed}
  - {t: 4.8, pose: [0.68559, -0.24925, 0.88095, 0.00078, -0.01096, -0.00648, 0.99992], engaged: true, gripper: closed}
  - {t: 4.84, pose: [0.68929, -0.24033, 0.88268, -0.00012, -0.00501, -0.01131, 0.99992], engaged: true, gripper: closed}
  - {t: 4.88, pose: [0.68947, -0.23379, 0.87989, 0.00138, -0.00586, -0.01905, 0.9998], engaged: true, gripper: closed}
  - {t: 4.92, pose: [0.6856, -0.21947, 0.88194, -0.00898, -0.01515, -0.02606, 0.99951], engaged: true, gripper: closed}
  - {t: 4.96, pose: [0.6872, -0.2068, 0.88212, -0.00591, -0.01427, -0.01608, 0.99975], engaged: true, gripper: closed}
  - {t: 5.0, pose: [0.68436, -0.1931, 0.879, -0.0039, -0.00846, -0.01394, 0.99986], engaged: true, gripper: closed}
  - {t: 5.04, pose: [0.6825, -0.18544, 0.88148, -0.00392, -0.01766, -0.00946, 0.99979], engaged: true, gripper: closed}
  - {t: 5.08, pose: [0.68539, -0.1766, 0.8826, -0.0049, -0.01488, -0.01627, 0.99974], engaged: true, gripper: closed}
  - {t: 5.12, pose: [0.68413, -0.16682, 0.88322, -0.00785, -0.00098, -0.02357, 0.99969], engaged: true, gripper: closed}
  - {t: 5.16, pose: [0.68444, -0.15554, 0.88239, -0.0086, -0.00546, -0.02417, 0.99966], engaged: true, gripper: closed}
  - {t: 5.2, pose: [0.68329, -0.145, 0.88363, -0.00771, -0.00791, -0.01918, 0.99976], engaged: true, gripper: closed}
  - {t: 5.24, pose: [0.6855, -0.13403, 0.88221, -0.01417, -0.00955, -0.02127, 0.99963], engaged: true, gripper: closed}
  - {t: 5.28, pose: [0.68997, -0.1254, 0.88594, -0.01155, -0.00644, -0.01916, 0.99973], engaged: true, gripper: closed}
  - {t: 5.32, pose: [0.69009, -0.11565, 0.88756, -0.01292, -0.01263, -0.01529, 0.99972], engaged: true, gripper: closed}
  - {t: 5.36, pose: [0.6869, -0.1086, 0.88506, -0.00959, -0.0142, -0.01133, 0.99979], engaged: true, gripper: closed}
  - {t: 5.4, pose: [0.68943, -0.10117, 0.88917, -0.00899, -0.01764, -0.00736, 0.99978], engaged: true, gripper: closed}
  - {t: 5.44, pose: [0.68903, -0.08857, 0.88717, -0.01351, -0.01419, -0.00589, 0.99979], engaged: true, gripper: closed}
  - {t: 5.48, pose: [0.68831, -0.08015, 0.8873, 0.00294, -0.00525, 0.00093, 0.99998], engaged: true, gripper: closed}
  - {t: 5.52, pose: [0.68875, -0.07317, 0.88809, 0.0088, -0.00337, 0.00766, 0.99993], engaged: true, gripper: closed}
  - {t: 5.56, pose: [0.68778, -0.07239, 0.89029, -0.00599, 0.00097, 0.00334, 0.99998], engaged: true, gripper: closed}
  - {t: 5.6, pose: [0.68648, -0.06491, 0.89152, -0.0005, -0.00525, -0.00401, 0.99998], engaged: true, gripper: closed}
  - {t: 5.64, pose: [0.68419, -0.06114, 0.89584, 0.00517, -0.01751, -0.00936, 0.99979], engaged: true, gripper: closed}
  - {t: 5.68, pose: [0.68352, -0.05147, 0.8909, 0.00424, -0.0062, -0.01588, 0.99985], engaged: true, gripper: closed}
  - {t: 5.72, pose: [0.68835, -0.0453, 0.89158, 0.00518, -0.00518, -0.00839, 0.99994], engaged: true, gripper: closed}
  - {t: 5.76, pose: [0.68839, -0.04185, 0.89097, 0.01354, -0.00213, -0.00405, 0.9999], engaged: true, gripper: closed}
  - {t: 5.8, pose: [0.68887, -0.03829, 0.88695, 0.01619, 0.00264, -0.001, 0.99986], engaged: true, gripper: closed}
  - {t: 5.84, pose: [0.68884, -0.03376, 0.88708, 0.02101, -0.00923, -0.00289, 0.99973], engaged: true, gripper: closed}
  - {t: 5.88, pose: [0.68472, -0.03281, 0.88797, 0.02052, -0.01011, 0.00062, 0.99974], engaged: true, gripper: closed}
  - {t: 5.92, pose: [0.68369, -0.02971, 0.88569, 0.0221, -0.01163, -0.00751, 0.99966], engaged: true, gripper: closed}
  - {t: 5.96, pose: [0.69021, -0.02559, 0.88877, 0.01379, -0.00786, -0.01044, 0.99982], engaged: true, gripper: closed}
  - {t: 6.0, pose: [0.68669, -0.02113, 0.89211, 0.00752, -0.00446, -0.01016, 0.99991], engaged: true, gripper: closed}
  - {t: 6.04, pose: [0.68789, -0.01248, 0.89056, 0.01543, -0.00458, -0.01616, 0.99974], engaged: true, gripper: closed}
  - {t: 6.08, pose: [0.68706, -0.01135, 0.8881, 0.00928, -0.00788, -0.00431, 0.99992], engaged: true, gripper: closed}
  - {t: 6.12, pose: [0.68435, -0.00951, 0.88758, 0.00599, -0.0095, -0.0025, 0.99993], engaged: true, gripper: closed}
  - {t: 6.16, pose: [0.68814, -0.0116, 0.88496, -0.00179, -0.01281, 0.00602, 0.9999], engaged: true, gripper: closed}
  - {t: 6.2, pose: [0.68729, -0.01135, 0.88425, -0.00584, -0.01612, 0.00924, 0.99981], engaged: true, gripper: closed}
  - {t: 6.24, pose: [0.68523, -0.01333, 0.87946, -0.01023, -0.03028, 0.01032, 0.99944], engaged: true, gripper: closed}
  - {t: 6.28, pose: [0.68602, -0.01382, 0.88404, -0.00523, -0.02438, 0.01778, 0.99953], engaged: true, gripper: closed}
  - {t: 6.32, pose: [0.68608, -0.01528, 0.8856, -0.00168, -0.02322, 0.0252, 0.99941], engaged: true, gripper: closed}
  - {t: 6.36, pose: [0.68608, -0.01276, 0.88669, 0.00256, -0.0103, 0.01958, 0.99975], engaged: true, gripper: closed}
  - {t: 6.4, pose: [0.68852, -0.01687, 0.88757, -0.01136, -0.01524, 0.01903, 0.99964], engaged: true, gripper: closed}
  - {t: 6.44, pose: [0.69017, -0.01457, 0.88907, -0.0095, -0.02261, 0.01867, 0.99952], engaged: true, gripper: closed}
  - {t: 6.48, pose: [0.69055, -0.01648, 0.88449, -0.00438, -0.02373, 0.02185, 0.99947], engaged: true, gripper: closed}
  - {t: 6.52, pose: [0.69203, -0.01598, 0.87988, 0.00696, -0.02252, 0.02752, 0.99934], engaged: true, gripper: closed}
  - {t: 6.56, pose: [0.69073, -0.01556, 0.87083, 0.00165, -0.02343, 0.03453, 0.99913], engaged: true, gripper: closed}
  - {t: 6.6, pose: [0.69034, -0.01376, 0.8621, -0.00708, -0.02636, 0.03947, 0.99885], engaged: true, gripper: closed}
  - {t: 6.64, pose: [0.69219, -0.01029, 0.85994, -0.00948, -0.02545, 0.02725, 0.99926], engaged: true, gripper: closed}
  - {t: 6.68, pose: [0.69073, -0.01269, 0.85464, -0.00145, -0.01252, 0.01975, 0.99973], engaged: true, gripper: closed}
  - {t: 6.72, pose: [0.69291, -0.01022, 0.8484, -0.0048, -0.01104, 0.01484, 0.99982], engaged: true, gripper: closed}
  - {t: 6.76, pose: [0.69285, -0.01204, 0.84648, -0.00521, -0.00896, 0.01644, 0.99981], engaged: true, gripper: closed}
  - {t: 6.8, pose: [0.6961, -0.01304, 0.84686, -0.01134, -0.01099, 0.01232, 0.9998], engaged: true, gripper: closed}
  - {t: 6.84, pose: [0.70268, -0.0116, 0.84236, -0.00601, -0.0096, 0.00606, 0.99992], engaged: true, gripper: closed}
  - {t: 6.88, pose: [0.69686, -0.00784, 0.84191, -0.01091, -0.00429, 0.02121, 0.99971], engaged: true, gripper: closed}
  - {t: 6.92, pose: [0.69838, -0.01209, 0.83575, -0.0163, 0.00521, 0.01174, 0.99978], engaged: true, gripper: closed}
  - {t: 6.96, pose: [0.69607, -0.01522, 0.8371, -0.02268, 0.00797, 0.01878, 0.99953], engaged: true, gripper: closed}
  - {t: 7.0, pose: [0.69293, -0.0143, 0.84074, -0.02265, 0.00814, 0.01621, 0.99958], engaged: true, gripper: closed}
  - {t: 7.04, pose: [0.69707, -0.01094, 0.83921, -0.01729, 0.00352, 0.01426, 0.99974], engaged: true, gripper: closed}
  - {t: 7.08, pose: [0.68948, -0.01359, 0.83931, -0.00691, 0.00408, 0.01503, 0.99985], engaged: true, gripper: closed}
  - {t: 7.12, pose: [0.68643, -0.01214, 0.84367, -0.01158, -0.00929, 0.00884, 0.99985], engaged: true, gripper: closed}
  - {t: 7.16, pose: [0.68919, -0.0118, 0.84167, -0.00623, -0.00855, 0.00552, 0.99993], engaged: true, gripper: closed}
  - {t: 7.2, pose: [0.69193, -0.01187, 0.84134, -0.0073, -0.00443, -0.00111, 0.99996], engaged: true, gripper: closed}
  - {t: 7.24, pose: [0.6937, -0.01331, 0.84144, -0.00773, 0.0123, 0.00463, 0.99988], engaged: true, gripper: closed}
  - {t: 7.28, pose: [0.6935, -0.01091, 0.84016, -0.00867, 0.00325, -0.00462, 0.99995], engaged: true, gripper: closed}
  - {t: 7.32, pose: [0.69357, -0.01249, 0.8398, -0.00409, 0.00701, -0.00286, 0.99996], engaged: true, gripper: open}
  - {t: 7.36, pose: [0.6941, -0.0182, 0.84253, -0.00478, 0.01752, -0.00998, 0.99979], engaged: true, gripper: open}
  - {t: 7.4, pose: [0.69693, -0.01628, 0.83618, -0.00917, 0.01829, -0.01139, 0.99973], engaged: true, gripper: open}
  - {t: 7.44, pose: [0.69381, -0.01779, 0.84102, -0.01259, 0.02811, -0.01562, 0.9994], engaged: true, gripper: open}
  - {t: 7.48, pose: [0.69259, -0.01075, 0.84337, -0.00381, 0.02421, -0.01033, 0.99965], engaged: true, gripper: open}
  - {t: 7.52, pose: [0.68587, -0.01561, 0.84577, 0.00244, 0.01715, -0.01114, 0.99979], engaged: true, gripper: open}
  - {t: 7.56, pose: [0.68239, -0.01258, 0.85217, 0.0003, 0.00331, -0.00592, 0.99998], engaged: true, gripper: open}
  - {t: 7.6, pose: [0.67424, -0.01051, 0.85421, 0.00211, -0.0056, 0.01339, 0.99989], engaged: true, gripper: open}
  - {t: 7.64, pose: [0.66308, -0.00698, 0.85824, -0.00064, -0.0011, 0.00326, 0.99999], engaged: true, gripper: open}
  - {t: 7.68, pose: [0.65689, -0.00686, 0.85794, -0.0079, -0.01069, 0.00525, 0.9999], engaged: true, gripper: open}
  - {t: 7.72, pose: [0.64944, -0.00497, 0.85839, -0.01133, -0.01304, -0.00594, 0.99983], engaged: true, gripper: open}
  - {t: 7.76, pose: [0.63845, -0.00679, 0.85972, -0.01355, -0.00614, -0.00111, 0.99989], engaged: true, gripper: open}
  - {t: 7.8, pose: [0.6302, -0.00979, 0.87083, -0.01173, -0.0136, 0.002, 0.99984], engaged: true, gripper: open}
  - {t: 7.84, pose: [0.62339, -0.01102, 0.87061, -0.01369, -0.01231, -0.00523, 0.99982], engaged: true, gripper: open}
  - {t: 7.88, pose: [0.61159, -0.01337, 0.87318, -0.01865, -0.01084, -0.00743, 0.99974], engaged: true, gripper: open}
  - {t: 7.92, pose: [0.60492, -0.01145, 0.87889, -0.02316, -0.00589, -0.00614, 0.9997], engaged: true, gripper: open}
  - {t: 7.96, pose: [0.59839, -0.01025, 0.87701, -0.02604, -0.00303, -0.00189, 0.99965], engaged: true, gripper: open}
  - {t: 8.0, pose: [0.58751, -0.00761, 0.88015, -0.01966, -0.00274, 0.00263, 0.9998], engaged: true, gripper: open}
  - {t: 8.04, pose: [0.5826, -0.00969, 0.88398, -0.00642, 0.00504, 0.00452, 0.99996], engaged: true, gripper: open}
  - {t: 8.08, pose: [0.57944, -0.00793, 0.88498, 0.00024, 0.00711, -0.00472, 0.99996], engaged: true, gripper: open}
  - {t: 8.12, pose: [0.57184, -0.0126, 0.88769, -0.01317, 0.00689, -0.00415, 0.99988], engaged: true, gripper: open}
  - {t: 8.16, pose: [0.56616, -0.01262, 0.89167, -0.0149, 0.01006, 0.00417, 0.99983], engaged: true, gripper: open}
  - {t: 8.2, pose: [0.56528, -0.01601, 0.88931, -0.01388, 0.01016, 0.01043, 0.9998], engaged: true, gripper: open}
  - {t: 8.24, pose: [0.56488, -0.0166, 0.88984, -0.01439, -0.00165, 0.00765, 0.99987], engaged: true, gripper: open}
  - {t: 8.28, pose: [0.56691, -0.01691, 0.89094, -0.0105, 0.00278, 0.00864, 0.9999], engaged: true, gripper: open}
  - {t: 8.32, pose: [0.56467, -0.01456, 0.88964, -0.01159, -0.00305, 0.0193, 0.99974], engaged: true, gripper: open}
  - {t: 8.36, pose: [0.56507, -0.01303, 0.88925, -0.00612, -0.00381, 0.02333, 0.9997], engaged: true, gripper: open}
  - {t: 8.4, pose: [0.56676, -0.0153, 0.88714, -0.01191, -0.00529, 0.0156, 0.99979], engaged: true, gripper: open}
  - {t: 8.44, pose: [0.56611, -0.01322, 0.88395, -0.01807, -0.01231, 0.00873, 0.99972], engaged: true, gripper: open}
  - {t: 8.48, pose: [0.56735, -0.0126, 0.88528, -0.01687, -0.01208, 0.01359, 0.99969], engaged: true, gripper: open}
  - {t: 8.52, pose: [0.56831, -0.00949, 0.88736, -0.00736, -0.01033, 0.01221, 0.99984], engaged: true, gripper: open}
  - {t: 8.56, pose: [0.567, -0.00987, 0.89004, -0.01777, 0.00072, 0.01415, 0.99974], engaged: true, gripper: open}
  - {t: 8.6, pose: [0.57331, -0.00719, 0.8928, -0.01179, 0.01085, 0.00938, 0.99983], engaged: true, gripper: open}
  - {t: 8.64, pose: [0.57384, -0.01173, 0.89133, -0.00357, 0.00673, 0.02187, 0.99973], engaged: true, gripper: open}
  - {t: 8.68, pose: [0.57433, -0.01377, 0.8907, -0.01106, -0.00495, 0.01667, 0.99979], engaged: true, gripper: open}
  - {t: 8.72, pose: [0.57765, -0.01833, 0.89229, -0.01639, -0.0039, 0.00025, 0.99986], engaged: true, gripper: open}
  - {t: 8.76, pose: [0.57306, -0.02036, 0.89449, -0.02021, -0.01083, 0.01084, 0.99968], engaged: true, gripper: open}
  - {t: 8.8, pose: [0.57084, -0.02477, 0.89571, -0.01104, -0.01209, 0.01012, 0.99981], engaged: true, gripper: open}
  - {t: 8.84, pose: [0.56869, -0.02644, 0.89739, -0.01672, -0.01004, 0.01656, 0.99967], engaged: true, gripper: open}
  - {t: 8.88, pose: [0.56867, -0.02986, 0.8972, -0.01875, 0.00011, 0.0069, 0.9998], engaged: true, gripper: open}
  - {t: 8.92, pose: [0.57152, -0.03277, 0.89984, -0.00102, -0.01739, 0.01369, 0.99975], engaged: true, gripper: open}
  - {t: 8.96, pose: [0.57277, -0.03696, 0.90207, 0.00387, -0.01546, 0.00659, 0.99985], engaged: true, gripper: open}
  - {t: 9.0, pose: [0.56975, -0.04341, 0.90149, -0.00077, -0.02205, -0.0043, 0.99975], engaged: true, gripper: open}
  - {t: 9.04, pose: [0.56771, -0.04946, 0.90172, 0.00053, -0.02338, 0.00613, 0.99971], engaged: true, gripper: open}
  - {t: 9.08, pose: [0.56456, -0.05863, 0.90443, -0.00628, -0.02418, 0.01107, 0.99963], engaged: true, gripper: open}
  - {t: 9.12, pose: [0.56427, -0.06303, 0.90644, 0.00145, -0.0172, 0.01332, 0.99976], engaged: true, gripper: open}
  - {t: 9.16, pose: [0.56172, -0.07401, 0.90982, 0.00581, -0.02251, 0.00481, 0.99972], engaged: true, gripper: open}
  - {t: 9.2, pose: [0.55958, -0.07688, 0.91055, -0.00164, -0.01467, 0.00031, 0.99989], engaged: true, gripper: open}
  - {t: 9.24, pose: [0.55877, -0.08671, 0.90985, -0.0058, -0.02278, -0.00167, 0.99972], engaged: true, gripper: open}
  - {t: 9.28, pose: [0.55802, -0.09613, 0.91613, -0.00011, -0.0142, -0.00762, 0.99987], engaged: true, gripper: open}
  - {t: 9.32, pose: [0.55217, -0.10146, 0.91605, -0.00536, -0.01532, -0.00877, 0.99983], engaged: true, gripper: open}
  - {t: 9.36, pose: [0.54913, -0.10569, 0.91715, -0.00336, -0.01232, -0.01051, 0.99986], engaged: true, gripper: open}
  - {t: 9.4, pose: [0.54403, -0.11521, 0.92224, -0.00722, -0.01336, -0.00312, 0.99988], engaged: true, gripper: open}
  - {t: 9.44, pose: [0.54158, -0.12297, 0.92638, -0.00747, -0.02083, 0.00229, 0.99975], engaged: true, gripper: open}
  - {t: 9.48, pose: [0.53957, -0.12843, 0.9304, -0.02195, -0.01131, 0.00929, 0.99965], engaged: true, gripper: open}
  - {t: 9.52, pose: [0.53404, -0.13625, 0.93309, -0.01087, -0.00642, 0.0131, 0.99983], engaged: true, gripper: open}
  - {t: 9.56, pose: [0.53502, -0.14412, 0.93714, 0.00353, -0.00357, 0.00557, 0.99997], engaged: true, gripper: open}
  - {t: 9.6, pose: [0.53543, -0.15157, 0.9425, 0.01335, -0.00581, 0.00519, 0.99988], engaged: true, gripper: open}
  - {t: 9.64, pose: [0.52804, -0.16046, 0.94405, 0.00478, -0.01525, 0.00788, 0.99984], engaged: true, gripper: open}
  - {t: 9.68, pose: [0.52469, -0.17287, 0.94447, -0.00566, -0.01327, 0.00826, 0.99986], engaged: true, gripper: open}
  - {t: 9.72, pose: [0.52525, -0.17909, 0.95088, -0.01264, -0.00274, 0.00897, 0.99988], engaged: true, gripper: open}
  - {t: 9.76, pose: [0.51855, -0.18978, 0.95254, -0.01517, -0.00156, 0.0119, 0.99981], engaged: true, gripper: open}
  - {t: 9.8, pose: [0.51935, -0.19285, 0.95465, -0.01077, 0.00785, 0.01803, 0.99975], engaged: true, gripper: open}
  - {t: 9.84, pose: [0.51687, -0.20505, 0.96158, -0.00463, 0.0015, 0.0212, 0.99976], engaged: true, gripper: open}
  - {t: 9.88, pose: [0.51419, -0.21162, 0.96202, -0.00524, -0.00238, 0.01324, 0.9999], engaged: true, gripper: open}
  - {t: 9.92, pose: [0.51338, -0.21636, 0.96463, 0.00554, -0.00372, 0.0015, 0.99998], engaged: true, gripper: open}
  - {t: 9.96, pose: [0.51288, -0.22506, 0.96632, 0.004, 0.0004, 0.00512, 0.99998], engaged: true, gripper: open}
  - {t: 10.0, pose: [0.51121, -0.24024, 0.96461, 0.00199, -0.00414, 0.00878, 0.99995], engaged: true, gripper: open}
  - {t: 10.04, pose: [0.51114, -0.24641, 0.97146, 0.00178, -0.01293, 0.01787, 0.99976], engaged: true, gripper: open}
  - {t: 10.08, pose: [0.51609, -0.24766, 0.97119, 0.00348, -0.01112, 0.01572, 0.99981], engaged: true, gripper: open}
  - {t: 10.12, pose: [0.51308, -0.25611, 0.96978, 0.00979, -0.00427, 0.00342, 0.99994], engaged: true, gripper: open}
  - {t: 10.16, pose: [0.50942, -0.26195, 0.96919, -0.00012, 0.00093, 0.00883, 0.99996], engaged: true, gripper: open}
  - {t: 10.2, pose: [0.50679, -0.26487, 0.96855, -0.00137, -0.00765, 0.00856, 0.99993], engaged: true, gripper: open}
  - {t: 10.24, pose: [0.50465, -0.27096, 0.96853, -0.00874, -0.00921, 0.00933, 0.99988], engaged: true, gripper: open}
  - {t: 10.28, pose: [0.50569, -0.27751, 0.97202, -0.00679, -0.00432, 0.00879, 0.99993], engaged: true, gripper: open}
  - {t: 10.32, pose: [0.51008, -0.27934, 0.97715, -0.01094, 0.00976, 0.00725, 0.99987], engaged: true, gripper: open}
  - {t: 10.36, pose: [0.50872, -0.28777, 0.97496, -0.01256, 0.00086, 0.00727, 0.99989], engaged: true, gripper: open}
  - {t: 10.4, pose: [0.5078, -0.28715, 0.97979, -0.0186, 0.00171, 0.01009, 0.99977], engaged: true, gripper: open}
  - {t: 10.44, pose: [0.5054, -0.29062, 0.98117, -0.00439, 0.00678, 0.00877, 0.99993], engaged: true, gripper: open}
  - {t: 10.48, pose: [0.50479, -0.29174, 0.98179, -0.0026, 0.0006, 0.00885, 0.99996], engaged: true, gripper: open}
  - {t: 10.52, pose: [0.5025, -0.29397, 0.98229, -0.00189, -0.00298, 0.00176, 0.99999], engaged: true, gripper: open}
  - {t: 10.56, pose: [0.50355, -0.29578, 0.98398, 0.00111, -0.00794, 0.00184, 0.99997], engaged: true, gripper: open}
  - {t: 10.6, pose: [0.50186, -0.29664, 0.98258, 0.00083, -0.00666, -0.00435, 0.99997], engaged: true, gripper: open}
  - {t: 10.64, pose: [0.50244, -0.29727, 0.98289, 0.00253, -0.00742, 0.00056, 0.99997], engaged: true, gripper: open}
  - {t: 10.68, pose: [0.50184, -0.29851, 0.98215, 0.00156, -0.00582, -0.00137, 0.99998], engaged: true, gripper: open}
  - {t: 10.72, pose: [0.50069, -0.29982, 0.98239, -0.001, -0.00347, -0.0027, 0.99999], engaged: true, gripper: open}
  - {t: 10.76, pose: [0.50005, -0.29992, 0.9823, -2.0e-05, -0.00196, -0.00236, 1.0], engaged: true, gripper: open}
  - {t: 10.8, pose: [0.50018, -0.29997, 0.98152, 0.0005, -0.00182, -0.00088, 1.0], engaged: true, gripper: open}
  - {t: 10.84, pose: [0.5, -0.3, 0.981, 0.0, 0.0, 0.0, 1.0], engaged: true, gripper: open}
scripted_operator:
  rate_hz: 50.0
  frame: {left: hand_left_grasping_frame, right: hand_right_grasping_frame}
  left:
  - {t: 0.0, pose: [0.5, 0.3, 0.981, 1.0, 0.0, 0.0, 0.0], engaged: true, gripper: open}
  - {t: 10.84, pose: [0.5, 0.3, 0.981, 1.0, 0.0, 0.0, 0.0], engaged: true, gripper: open}
  right:
  - {t: 0.0, pose: [0.5, -0.3, 0.981, 0.0, 0.0, 0.0, 1.0], engaged: true, gripper: open}
  - {t: 0.04, pose: [0.50033, -0.29995, 0.98135, 0.00031, -0.00018, 0.00061, 1.0], engaged: true, gripper: open}
  - {t: 0.08, pose: [0.5012, -0.3007, 0.98144, 0.00133, -0.00014, 0.00082, 1.0], engaged: true, gripper: open}
  - {t: 0.12, pose: [0.50299, -0.3006, 0.98229, 0.00181, 0.00194, -0.00133, 1.0], engaged: true, gripper: open}
  - {t: 0.16, pose: [0.50412, -0.30231, 0.98207, 0.00285, 0.00456, 0.00079, 0.99999], engaged: true, gripper: open}
  - {t: 0.2, pose: [0.50617, -0.3018, 0.98147, 0.00748, 0.00661, -0.00154, 0.99995], engaged: true, gripper: open}
  - {t: 0.24, pose: [0.50841, -0.30454, 0.97954, 0.01358, 0.00724, 0.00266, 0.99988], engaged: true, gripper: open}
  - {t: 0.28, pose: [0.50802, -0.3049, 0.98125, 0.00838, 0.00552, 0.00021, 0.99995], engaged: true, gripper: open}
  - {t: 0.32, pose: [0.50899, -0.3073, 0.97728, 0.00883, 0.0096, 0.00774, 0.99988], engaged: true, gripper: open}
  - {t: 0.36, pose: [0.5105, -0.30785, 0.97427, 0.00762, 0.00862, 0.0099, 0.99988], engaged: true, gripper: open}
  - {t: 0.4, pose: [0.51783, -0.31298, 0.97505, 0.02628, 0.00609, 0.003, 0.99963], engaged: true, gripper: open}
  - {t: 0.44, pose: [0.51989, -0.31598, 0.97145, 0.02178, 0.00486, 0.01061, 0.99969], engaged: true, gripper: open}
  - {t: 0.48, pose: [0.52109, -0.31739, 0.9665, 0.02747, 0.0045, 0.00784, 0.99958], engaged: true, gripper: open}
  - {t: 0.52, pose: [0.51859, -0.31974, 0.96499, 0.01968, 0.00647, 0.00172, 0.99978], engaged: true, gripper: open}
  - {t: 0.56, pose: [0.52014, -0.32546, 0.95633, 0.00723, 0.0232, 0.00386, 0.9997], engaged: true, gripper: open}
  - {t: 0.6, pose: [0.5213, -0.32904, 0.95366, 0.00279, 0.02799, -0.00919, 0.99956], engaged: true, gripper: open}
  - {t: 0.64, pose: [0.52594, -0.33111, 0.94822, 0.00916, 0.03477, -0.01101, 0.99929], engaged: true, gripper: open}
  - {t: 0.68, pose: [0.52919, -0.33821, 0.93993, 0.01168, 0.02487, -0.0099, 0.99957], engaged: true, gripper: open}
  - {t: 0.72, pose: [0.52645, -0.34053, 0.93203, 0.0035, 0.02056, -0.01565, 0.99966], engaged: true, gripper: open}
  - {t: 0.76, pose: [0.53119, -0.34939, 0.92652, -0.00421, 0.03337, -0.01132, 0.99937], engaged: true, gripper: open}
  - {t: 0.8, pose: [0.53495, -0.35527, 0.91793, 0.00336, 0.03425, -0.00877, 0.99937], engaged: true, gripper: open}
  - {t: 0.84, pose: [0.53808, -0.36129, 0.91315, 0.00174, 0.03024, -0.01156, 0.99947], engaged: true, gripper: open}
  - {t: 0.88, pose: [0.539, -0.36673, 0.91037, 0.01575, 0.0279, -0.00935, 0.99944], engaged: true, gripper: open}
  - {t: 0.92, pose: [0.54251, -0.37115, 0.89956, 0.01306, 0.0286, -0.0145, 0.9994], engaged: true, gripper: open}
  - {t: 0.96, pose: [0.5466, -0.37194, 0.89204, 0.00917, 0.01965, -0.00998, 0.99972], engaged: true, gripper: open}
  - {t: 1.0, pose: [0.5486, -0.37805, 0.88804, 0.01155, 0.01853, -0.01085, 0.9997], engaged: true, gripper: open}
  - {t: 1.04, pose: [0.55173, -0.38303, 0.88141, 0.00924, 0.01247, -0.00857, 0.99984], engaged: true, gripper: open}
  - {t: 1.08, pose: [0.55479, -0.39211, 0.87694, 0.00168, 0.00486, -0.01689, 0.99984], engaged: true, gripper: open}
  - {t: 1.12, pose: [0.55522, -0.39468, 0.86593, 6.0e-05, 0.001, -0.00918, 0.99996], engaged: true, gripper: open}
  - {t: 1.16, pose: [0.55617, -0.39802, 0.86237, -0.01199, -0.00593, -0.01202, 0.99984], engaged: true, gripper: open}
  - {t: 1.2, pose: [0.55959, -0.40062, 0.86121, -0.00523, -0.0077, -0.00992, 0.99991], engaged: true, gripper: open}
  - {t: 1.24, pose: [0.56266, -0.40524, 0.85414, -0.00574, -0.01067, -0.00946, 0.99988], engaged: true, gripper: open}
  - {t: 1.28, pose: [0.56298, -0.40787, 0.84729, -0.01444, -0.00833, -0.00878, 0.99982], engaged: true, gripper: open}
  - {t: 1.32, pose: [0.56624, -0.40781, 0.84307, -0.01382, -0.0113, -0.00123, 0.99984], engaged: true, gripper: open}
  - {t: 1.36, pose: [0.56298, -0.40962, 0.8424, -0.00589, -0.00704, 0.00524, 0.99994], engaged: true, gripper: open}
  - {t: 1.4, pose: [0.56252, -0.40766, 0.84176, -0.01283, -0.00752, 0.01055, 0.99983], engaged: true, gripper: open}
  - {t: 1.44, pose: [0.56711, -0.41396, 0.83965, -0.01907, 0.00083, 0.007, 0.99979], engaged: true, gripper: open}
  - {t: 1.48, pose: [0.56672, -0.41319, 0.83542, -0.01914, 0.00045, 0.01215, 0.99974], engaged: true, gripper: open}
  - {t: 1.52, pose: [0.56376, -0.41878, 0.83511, -0.01589, 0.02017, 0.00571, 0.99965], engaged: true, gripper: open}
  - {t: 1.56, pose: [0.56711, -0.41919, 0.83482, -0.01782, 0.00087, 0.01253, 0.99976], engaged: true, gripper: open}
  - {t: 1.6, pose: [0.56616, -0.42099, 0.83504, -0.01544, 0.00742, 0.01546, 0.99973], engaged: true, gripper: open}
  - {t: 1.64, pose: [0.56792, -0.41388, 0.84166, -0.01129, 0.01214, 0.02316, 0.99959], engaged: true, gripper: open}
  - {t: 1.68, pose: [0.56562, -0.41754, 0.83875, -0.00572, 0.01133, 0.03018, 0.99946], engaged: true, gripper: open}
  - {t: 1.72, pose: [0.56792, -0.41654, 0.83996, 0.00408, 0.01042, 0.03651, 0.99927], engaged: true, gripper: open}
  - {t: 1.76, pose: [0.56911, -0.41142, 0.84082, 0.00576, 0.02386, 0.04684, 0.9986], engaged: true, gripper: open}
  - {t: 1.8, pose: [0.56756, -0.41552, 0.83746, 0.01029, 0.01182, 0.03144, 0.99938], engaged: true, gripper: open}
  - {t: 1.84, pose: [0.56823, -0.41536, 0.83673, 0.00423, 0.00179, 0.02649, 0.99964], engaged: true, gripper: open}
  - {t: 1.88, pose: [0.57914, -0.41266, 0.83862, 0.00446, -0.0012, 0.02171, 0.99975], engaged: true, gripper: open}
  - {t: 1.92, pose: [0.58077, -0.41593, 0.83762, -0.0043, 0.00788, 0.01584, 0.99983], engaged: true, gripper: open}
  - {t: 1.96, pose: [0.58922, -0.41461, 0.83735, -0.00862, 0.00648, 0.01858, 0.99977], engaged: true, gripper: open}
  - {t: 2.0, pose: [0.59776, -0.41132, 0.83519, -0.01059, 0.01338, 0.01235, 0.99978], engaged: true, gripper: open}
  - {t: 2.04, pose: [0.60573, -0.41342, 0.8345, -0.00939, 0.01654, 0.0098, 0.99977], engaged: true, gripper: open}
  - {t: 2.08, pose: [0.61258, -0.40824, 0.83831, -0.0076, 0.00981, 0.01001, 0.99987], engaged: true, gripper: open}
  - {t: 2.12, pose: [0.62036, -0.40939, 0.84007, -0.00356, -0.00374, 0.01573, 0.99986], engaged: true, gripper: open}
  - {t: 2.16, pose: [0.63107, -0.40763, 0.83843, -0.00605, -0.0024, 0.01755, 0.99982], engaged: true, gripper: open}
  - {t: 2.2, pose: [0.64047, -0.41186, 0.83835, -0.00431, 0.01136, 0.00755, 0.9999], engaged: true, gripper: open}
  - {t: 2.24, pose: [0.64618, -0.40839, 0.83799, -0.01003, 0.01728, 0.0056, 0.99978], engaged: true, gripper: open}
  - {t: 2.28, pose: [0.65505, -0.4036, 0.83795, -0.00807, 0.0166, 0.0084, 0.99979], engaged: true, gripper: open}
  - {t: 2.32, pose: [0.66429, -0.40664, 0.83814, 0.00276, 0.01802, 0.00424, 0.99982], engaged: true, gripper: open}
  - {t: 2.36, pose: [0.66913, -0.4082, 0.83977, 0.00181, 0.01282, -0.00043, 0.99992], engaged: true, gripper: open}
  - {t: 2.4, pose: [0.68047, -0.40952, 0.84003, -0.00025, 0.0165, 0.0021, 0.99986], engaged: true, gripper: open}
  - {t: 2.44, pose: [0.6854, -0.40837, 0.84104, -0.00245, 0.01301, 0.00541, 0.9999], engaged: true, gripper: open}
  - {t: 2.48, pose: [0.68657, -0.4128, 0.83791, 0.00808, 0.0043, 0.00763, 0.99993], engaged: true, gripper: open}
  - {t: 2.52, pose: [0.68672, -0.40999, 0.83654, 0.01825, 0.00356, 0.011, 0.99977], engaged: true, gripper: open}
  - {t: 2.56, pose: [0.68551, -0.41121, 0.83811, 0.02441, 0.01001, 0.01131, 0.99959], engaged: true, gripper: open}
  - {t: 2.6, pose: [0.68657, -0.4074, 0.83936, 0.02432, 0.00505, 0.02105, 0.99947], engaged: true, gripper: open}
  - {t: 2.64, pose: [0.69056, -0.41045, 0.84091, 0.01815, 0.01258, 0.02005, 0.99955], engaged: true, gripper: open}
  - {t: 2.68, pose: [0.68519, -0.40804, 0.84518, 0.00776, 0.00448, 0.0214, 0.99973], engaged: true, gripper: open}
  - {t: 2.72, pose: [0.68744, -0.41249, 0.84311, 0.00504, 0.009, 0.01565, 0.99982], engaged: true, gripper: open}
  - {t: 2.76, pose: [0.69289, -0.40948, 0.84745, -0.00679, 0.00903, 0.02456, 0.99963], engaged: true, gripper: open}
  - {t: 2.8, pose: [0.69278, -0.41244, 0.84466, -0.00074, -0.0051, 0.02124, 0.99976], engaged: true, gripper: open}
  - {t: 2.84, pose: [0.69021, -0.41108, 0.84388, -0.0034, 0.00183, 0.02028, 0.99979], engaged: true, gripper: open}
  - {t: 2.88, pose: [0.69248, -0.40994, 0.84376, 0.00083, -0.00073, 0.02528, 0.99968], engaged: true, gripper: open}
  - {t: 2.92, pose: [0.6869, -0.40788, 0.84205, -0.0074, 0.00287, 0.02885, 0.99955], engaged: true, gripper: open}
  - {t: 2.96, pose: [0.69123, -0.41217, 0.83937, -0.00545, 0.00471, 0.02566, 0.99964], engaged: true, gripper: open}
  - {t: 3.0, pose: [0.69209, -0.41142, 0.84123, -0.0066, 0.01162, 0.02726, 0.99954], engaged: true, gripper: open}
  - {t: 3.04, pose: [0.69042, -0.41021, 0.83811, -0.02249, 0.00303, 0.03123, 0.99925], engaged: true, gripper: open}
  - {t: 3.08, pose: [0.69147, -0.41407, 0.8406, -0.01002, -0.00144, 0.02336, 0.99968], engaged: true, gripper: closed}
  - {t: 3.12, pose: [0.68681, -0.41491, 0.84194, -0.01183, -0.00919, 0.02176, 0.99965], engaged: true, gripper: closed}
  - {t: 3.16, pose: [0.68609, -0.41265, 0.8419, -0.00948, -0.00203, 0.02645, 0.9996], engaged: true, gripper: closed}
  - {t: 3.2, pose: [0.68785, -0.41056, 0.84113, -0.0042, -0.00313, 0.02603, 0.99965], engaged: true, gripper: closed}
  - {t: 3.24, pose: [0.68615, -0.4112, 0.8476, -0.01267, -0.00793, 0.0257, 0.99956], engaged: true, gripper: closed}
  - {t: 3.28, pose: [0.68718, -0.41117, 0.85133, -0.00784, -0.00661, 0.02747, 0.99957], engaged: true, gripper: closed}
  - {t: 3.32, pose: [0.68952, -0.40939, 0.85305, -0.01476, 0.00733, 0.02922, 0.99944], engaged: true, gripper: closed}
  - {t: 3.36, pose: [0.68782, -0.41031, 0.85712, -0.0138, 0.00141, 0.03481, 0.9993], engaged: true, gripper: closed}
  - {t: 3.4, pose: [0.69252, -0.40926, 0.86367, -0.02053, 0.00023, 0.03153, 0.99929], engaged: true, gripper: closed}
  - {t: 3.44, pose: [0.69338, -0.40731, 0.86716, -0.02086, 0.00542, 0.02513, 0.99945], engaged: true, gripper: closed}
  - {t: 3.48, pose: [0.68742, -0.4108, 0.87207, -0.01943, 0.01302, 0.02937, 0.99929], engaged: true, gripper: closed}
  - {t: 3.52, pose: [0.69261, -0.41247, 0.87491, -0.02418, 0.00589, 0.0283, 0.99929], engaged: true, gripper: closed}
  - {t: 3.56, pose: [0.69411, -0.41189, 0.87896, -0.02069, 0.00856, 0.01953, 0.99956], engaged: true, gripper: closed}
  - {t: 3.6, pose: [0.69745, -0.41419, 0.87737, -0.02256, 0.01496, 0.01578, 0.99951], engaged: true, gripper: closed}
  - {t: 3.64, pose: [0.69626, -0.41174, 0.87389, -0.02026, 0.00331, 0.00365, 0.99978], engaged: true, gripper: closed}
  - {t: 3.68, pose: [0.69504, -0.41657, 0.87482, -0.00799, -0.01191, 0.00121, 0.9999], engaged: true, gripper: closed}
  - {t: 3.72, pose: [0.6983, -0.41651, 0.87656, -0.01446, -0.01353, -0.00661, 0.99978], engaged: true, gripper: closed}
  - {t: 3.76, pose: [0.69754, -0.41567, 0.87591, -0.00961, -0.01087, -0.00783, 0.99986], engaged: true, gripper: closed}
  - {t: 3.8, pose: [0.69308, -0.41372, 0.87906, -0.00846, -0.01623, -0.00923, 0.99979], engaged: true, gripper: closed}
  - {t: 3.84, pose: [0.69344, -0.4124, 0.87696, -0.00848, -0.01688, -0.0103, 0.99977], engaged: true, gripper: closed}
  - {t: 3.88, pose: [0.69194, -0.4048, 0.87583, -0.00594, -0.01345, -0.00662, 0.99987], engaged: true, gripper: closed}
  - {t: 3.92, pose: [0.69092, -0.40444, 0.8798, -0.02125, -0.01349, 0.00102, 0.99968], engaged: true, gripper: closed}
  - {t: 3.96, pose: [0.6904, -0.39609, 0.87999, -0.00224, -0.01452, -0.00031, 0.99989], engaged: true, gripper: closed}
  - {t: 4.0, pose: [0.69126, -0.39549, 0.87966, -0.00696, -0.03064, 0.00035, 0.99951], engaged: true, gripper: closed}
  - {t: 4.04, pose: [0.68973, -0.39368, 0.88227, -0.00322, -0.02606, 0.01171, 0.99959], engaged: true, gripper: closed}
  - {t: 4.08, pose: [0.6922, -0.39096, 0.88239, -0.00274, -0.01082, 0.01026, 0.99989], engaged: true, gripper: closed}
  - {t: 4.12, pose: [0.68989, -0.38538, 0.88111, 0.00045, -0.01181, 0.01692, 0.99979], engaged: true, gripper: closed}
  - {t: 4.16, pose: [0.68762, -0.38146, 0.88094, -0.00186, -0.009, 0.01075, 0.9999], engaged: true, gripper: closed}
  - {t: 4.2, pose: [0.69291, -0.38223, 0.87863, -0.00217, -0.00225, 0.01541, 0.99988], engaged: true, gripper: closed}
  - {t: 4.24, pose: [0.68849, -0.37859, 0.87793, -0.00396, -0.00962, 0.02171, 0.99971], engaged: true, gripper: closed}
  - {t: 4.28, pose: [0.69053, -0.3744, 0.87761, -0.00753, -0.01626, 0.01335, 0.99975], engaged: true, gripper: closed}
  - {t: 4.32, pose: [0.68559, -0.36538, 0.87759, -0.00026, -0.01668, 0.01551, 0.99974], engaged: true, gripper: closed}
  - {t: 4.36, pose: [0.68643, -0.36147, 0.87944, -0.00139, -0.00904, 0.01173, 0.99989], engaged: true, gripper: closed}
  - {t: 4.4, pose: [0.68584, -0.35308, 0.87693, -0.00824, -0.00823, 0.0139, 0.99984], engaged: true, gripper: closed}
  - {t: 4.44, pose: [0.68666, -0.34917, 0.87465, -0.00297, -0.01373, 0.01312, 0.99982], engaged: true, gripper: closed}
  - {t: 4.48, pose: [0.68767, -0.33984, 0.87591, -0.00219, -0.01845, 0.01108, 0.99977], engaged: true, gripper: closed}
  - {t: 4.52, pose: [0.68987, -0.32737, 0.8799, -0.00316, -0.02213, 0.0007, 0.99975], engaged: true, gripper: closed}
  - {t: 4.56, pose: [0.68541, -0.3184, 0.87894, -0.0078, -0.02564, -0.00618, 0.99962], engaged: true, gripper: closed}
  - {t: 4.6, pose: [0.6855, -0.31188, 0.88034, 0.00065, -0.02213, -0.00873, 0.99972], engaged: true, gripper: closed}
  - {t: 4.64, pose: [0.68861, -0.2979, 0.87983, -0.00508, -0.02005, -0.00945, 0.99974], engaged: true, gripper: closed}
  - {t: 4.68, pose: [0.68365, -0.28608, 0.88364, -0.00119, -0.01605, -0.01601, 0.99974], engaged: true, gripper: closed}
  - {t: 4.72, pose: [0.68799, -0.27603, 0.88791, 0.00485, -0.01646, -0.01001, 0.9998], engaged: true, gripper: closed}
  - {t: 4.76, pose: [0.69103, -0.26062, 0.88263, 0.00631, -0.01669, -0.00453, 0.99983], engaged: true, gripper: closed}
  - {t: 4.8, pose: [0.68559, -0.24925, 0.88095, 0.00078, -0.01096, -0.00648, 0.99992], engaged: true, gripper: closed}
  - {t: 4.84, pose: [0.68929, -0.24033, 0.88268, -0.00012, -0.00501, -0.01131, 0.99992], engaged: true, gripper: closed}
  - {t: 4.88, pose: [0.68947, -0.23379, 0.87989, 0.00138, -0.00586, -0.01905, 0.9998], engaged: true, gripper: closed}
  - {t: 4.92, pose: [0.6856, -0.21947, 0.88194, -0.00898, -0.01515, -0.02606, 0.99951], engaged: true, gripper: closed}
  - {t: 4.96, pose: [0.6872, -0.2068, 0.88212, -0.00591, -0.01427, -0.01608, 0.99975], engaged: true, gripper: closed}
  - {t: 5.0, pose: [0.68436, -0.1931, 0.879, -0.0039, -0.00846, -0.01394, 0.99986], engaged: true, gripper: closed}
  - {t: 5.04, pose: [0.6825, -0.18544, 0.88148, -0.00392, -0.01766, -0.00946, 0.99979], engaged: true, gripper: closed}
  - {t: 5.08, pose: [0.68539, -0.1766, 0.8826, -0.0049, -0.01488, -0.01627, 0.99974], engaged: true, gripper: closed}
  - {t: 5.12, pose: [0.68413, -0.16682, 0.88322, -0.00785, -0.00098, -0.02357, 0.99969], engaged: true, gripper: closed}
  - {t: 5.16, pose: [0.68444, -0.15554, 0.88239, -0.0086, -0.00546, -0.02417, 0.99966], engaged: true, gripper: closed}
  - {t: 5.2, pose: [0.68329, -0.145, 0.88363, -0.00771, -0.00791, -0.01918, 0.99976], engaged: true, gripper: closed}
  - {t: 5.24, pose: [0.6855, -0.13403, 0.88221, -0.01417, -0.00955, -0.02127, 0.99963], engaged: true, gripper: closed}
  - {t: 5.28, pose: [0.68997, -0.1254, 0.88594, -0.01155, -0.00644, -0.01916, 0.99973], engaged: true, gripper: closed}
  - {t: 5.32, pose: [0.69009, -0.11565, 0.88756, -0.01292, -0.01263, -0.01529, 0.99972], engaged: true, gripper: closed}
  - {t: 5.36, pose: [0.6869, -0.1086, 0.88506, -0.00959, -0.0142, -0.01133, 0.99979], engaged: true, gripper: closed}
  - {t: 5.4, pose: [0.68943, -0.10117, 0.88917, -0.00899, -0.01764, -0.00736, 0.99978], engaged: true, gripper: closed}
  - {t: 5.44, pose: [0.68903, -0.08857, 0.88717, -0.01351, -0.01419, -0.00589, 0.99979], engaged: true, gripper: closed}
  - {t: 5.48, pose: [0.68831, -0.08015, 0.8873, 0.00294, -0.00525, 0.00093, 0.99998], engaged: true, gripper: closed}
  - {t: 5.52, pose: [0.68875, -0.07317, 0.88809, 0.0088, -0.00337, 0.00766, 0.99993], engaged: true, gripper: closed}
  - {t: 5.56, pose: [0.68778, -0.07239, 0.89029, -0.00599, 0.00097, 0.00334, 0.99998], engaged: true, gripper: closed}
  - {t: 5.6, pose: [0.68648, -0.06491, 0.89152, -0.0005, -0.00525, -0.00401, 0.99998], engaged: true, gripper: closed}
  - {t: 5.64, pose: [0.68419, -0.06114, 0.89584, 0.00517, -0.01751, -0.00936, 0.99979], engaged: true, gripper: closed}
  - {t: 5.68, pose: [0.68352, -0.05147, 0.8909, 0.00424, -0.0062, -0.01588, 0.99985], engaged: true, gripper: closed}
  - {t: 5.72, pose: [0.68835, -0.0453, 0.89158, 0.00518, -0.00518, -0.00839, 0.99994], engaged: true, gripper: closed}
  - {t: 5.76, pose: [0.68839, -0.04185, 0.89097, 0.01354, -0.00213, -0.00405, 0.9999], engaged: true, gripper: closed}
  - {t: 5.8, pose: [0.68887, -0.03829, 0.88695, 0.01619, 0.00264, -0.001, 0.99986], engaged: true, gripper: closed}
  - {t: 5.84, pose: [0.68884, -0.03376, 0.88708, 0.02101, -0.00923, -0.00289, 0.99973], engaged: true, gripper: closed}
  - {t: 5.88, pose: [0.68472, -0.03281, 0.88797, 0.02052, -0.01011, 0.00062, 0.99974], engaged: true, gripper: closed}
  - {t: 5.92, pose: [0.68369, -0.02971, 0.88569, 0.0221, -0.01163, -0.00751, 0.99966], engaged: true, gripper: closed}
  - {t: 5.96, pose: [0.69021, -0.02559, 0.88877, 0.01379, -0.00786, -0.01044, 0.99982], engaged: true, gripper: closed}
  - {t: 6.0, pose: [0.68669, -0.02113, 0.89211, 0.00752, -0.00446, -0.01016, 0.99991], engaged: true, gripper: closed}
  - {t: 6.04, pose: [0.68789, -0.01248, 0.89056, 0.01543, -0.00458, -0.01616, 0.99974], engaged: true, gripper: closed}
  - {t: 6.08, pose: [0.68706, -0.01135, 0.8881, 0.00928, -0.00788, -0.00431, 0.99992], engaged: true, gripper: closed}
  - {t: 6.12, pose: [0.68435, -0.00951, 0.88758, 0.00599, -0.0095, -0.0025, 0.99993], engaged: true, gripper: closed}
  - {t: 6.16, pose: [0.68814, -0.0116, 0.88496, -0.00179, -0.01281, 0.00602, 0.9999], engaged: true, gripper: closed}
  - {t: 6.2, pose: [0.68729, -0.01135, 0.88425, -0.00584, -0.01612, 0.00924, 0.99981], engaged: true, gripper: closed}
  - {t: 6.24, pose: [0.68523, -0.01333, 0.87946, -0.01023, -0.03028, 0.01032, 0.99944], engaged: true, gripper: closed}
  - {t: 6.28, pose: [0.68602, -0.01382, 0.88404, -0.00523, -0.02438, 0.01778, 0.99953], engaged: true, gripper: closed}
  - {t: 6.32, pose: [0.68608, -0.01528, 0.8856, -0.00168, -0.02322, 0.0252, 0.99941], engaged: true, gripper: closed}
  - {t: 6.36, pose: [0.68608, -0.01276, 0.88669, 0.00256, -0.0103, 0.01958, 0.99975], engaged: true, gripper: closed}
  - {t: 6.4, pose: [0.68852, -0.01687, 0.88757, -0.01136, -0.01524, 0.01903, 0.99964], engaged: true, gripper: closed}
  - {t: 6.44, pose: [0.69017, -0.01457, 0.88907, -0.0095, -0.02261, 0.01867, 0.99952], engaged: true, gripper: closed}
  - {t: 6.48, pose: [0.69055, -0.01648, 0.88449, -0.00438, -0.02373, 0.02185, 0.99947], engaged: true, gripper: closed}
  - {t: 6.52, pose: [0.69203, -0.01598, 0.87988, 0.00696, -0.02252, 0.02752, 0.99934], engaged: true, gripper: closed}
  - {t: 6.56, pose: [0.69073, -0.01556, 0.87083, 0.00165, -0.02343, 0.03453, 0.99913], engaged: true, gripper: closed}
  - {t: 6.6, pose: [0.69034, -0.01376, 0.8621, -0.00708, -0.02636, 0.03947, 0.99885], engaged: true, gripper: closed}
  - {t: 6.64, pose: [0.69219, -0.01029, 0.85994, -0.00948, -0.02545, 0.02725, 0.99926], engaged: true, gripper: closed}
  - {t: 6.68, pose: [0.69073, -0.01269, 0.85464, -0.00145, -0.01252, 0.01975, 0.99973], engaged: true, gripper: closed}
  - {t: 6.72, pose: [0.69291, -0.01022, 0.8484, -0.0048, -0.01104, 0.01484, 0.99982], engaged: true, gripper: closed}
  - {t: 6.76, pose: [0.69285, -0.01204, 0.84648, -0.00521, -0.00896, 0.01644, 0.99981], engaged: true, gripper: closed}
  - {t: 6.8, pose: [0.6961, -0.01304, 0.84686, -0.01134, -0.01099, 0.01232, 0.9998], engaged: true, gripper: closed}
  - {t: 6.84, pose: [0.70268, -0.0116, 0.84236, -0.00601, -0.0096, 0.00606, 0.99992], engaged: true, gripper: closed}
  - {t: 6.88, pose: [0.69686, -0.00784, 0.84191, -0.01091, -0.00429, 0.02121, 0.99971], engaged: true, gripper: closed}
  - {t: 6.92, pose: [0.69838, -0.01209, 0.83575, -0.0163, 0.00521, 0.01174, 0.99978], engaged: true, gripper: closed}
  - {t: 6.96, pose: [0.69607, -0.01522, 0.8371, -0.02268, 0.00797, 0.01878, 0.99953], engaged: true, gripper: closed}
  - {t: 7.0, pose: [0.69293, -0.0143, 0.84074, -0.02265, 0.00814, 0.01621, 0.99958], engaged: true, gripper: closed}
  - {t: 7.04, pose: [0.69707, -0.01094, 0.83921, -0.01729, 0.00352, 0.01426, 0.99974], engaged: true, gripper: closed}
  - {t: 7.08, pose: [0.68948, -0.01359, 0.83931, -0.00691, 0.00408, 0.01503, 0.99985], engaged: true, gripper: closed}
  - {t: 7.12, pose: [0.68643, -0.01214, 0.84367, -0.01158, -0.00929, 0.00884, 0.99985], engaged: true, gripper: closed}
  - {t: 7.16, pose: [0.68919, -0.0118, 0.84167, -0.00623, -0.00855, 0.00552, 0.99993], engaged: true, gripper: closed}
  - {t: 7.2, pose: [0.69193, -0.01187, 0.84134, -0.0073, -0.00443, -0.00111, 0.99996], engaged: true, gripper: closed}
  - {t: 7.24, pose: [0.6937, -0.01331, 0.84144, -0.00773, 0.0123, 0.00463, 0.99988], engaged: true, gripper: closed}
  - {t: 7.28, pose: [0.6935, -0.01091, 0.84016, -0.00867, 0.00325, -0.00462, 0.99995], engaged: true, gripper: closed}
  - {t: 7.32, pose: [0.69357, -0.01249, 0.8398, -0.00409, 0.00701, -0.00286, 0.99996], engaged: true, gripper: open}
  - {t: 7.36, pose: [0.6941, -0.0182, 0.84253, -0.00478, 0.01752, -0.00998, 0.99979], engaged: true, gripper: open}
  - {t: 7.4, pose: [0.69693, -0.01628, 0.83618, -0.00917, 0.01829, -0.01139, 0.99973], engaged: true, gripper: open}
  - {t: 7.44, pose: [0.69381, -0.01779, 0.84102, -0.01259, 0.02811, -0.01562, 0.9994], engaged: true, gripper: open}
  - {t: 7.48, pose: [0.69259, -0.01075, 0.84337, -0.00381, 0.02421, -0.01033, 0.99965], engaged: true, gripper: open}
  - {t: 7.52, pose: [0.68587, -0.01561, 0.84577, 0.00244, 0.01715, -0.01114, 0.99979], engaged: true, gripper: open}
  - {t: 7.56, pose: [0.68239, -0.01258, 0.85217, 0.0003, 0.00331, -0.00592, 0.99998], engaged: true, gripper: open}
  - {t: 7.6, pose: [0.67424, -0.01051, 0.85421, 0.00211, -0.0056, 0.01339, 0.99989], engaged: true, gripper: open}
  - {t: 7.64, pose: [0.66308, -0.00698, 0.85824, -0.00064, -0.0011, 0.00326, 0.99999], engaged: true, gripper: open}
  - {t: 7.68, pose: [0.65689, -0.00686, 0.85794, -0.0079, -0.01069, 0.00525, 0.9999], engaged: true, gripper: open}
  - {t: 7.72, pose: [0.64944, -0.00497, 0.85839, -0.01133, -0.01304, -0.00594, 0.99983], engaged: true, gripper: open}
  - {t: 7.76, pose: [0.63845, -0.00679, 0.85972, -0.01355, -0.00614, -0.00111, 0.99989], engaged: true, gripper: open}
  - {t: 7.8, pose: [0.6302, -0.00979, 0.87083, -0.01173, -0.0136, 0.002, 0.99984], engaged: true, gripper: open}
  - {t: 7.84, pose: [0.62339, -0.01102, 0.87061, -0.01369, -0.01231, -0.00523, 0.99982], engaged: true, gripper: open}
  - {t: 7.88, pose: [0.61159, -0.01337, 0.87318, -0.01865, -0.01084, -0.00743, 0.99974], engaged: true, gripper: open}
  - {t: 7.92, pose: [0.60492, -0.01145, 0.87889, -0.02316, -0.00589, -0.00614, 0.9997], engaged: true, gripper: open}
  - {t: 7.96, pose: [0.59839, -0.01025, 0.87701, -0.02604, -0.00303, -0.00189, 0.99965], engaged: true, gripper: open}
  - {t: 8.0, pose: [0.58751, -0.00761, 0.88015, -0.01966, -0.00274, 0.00263, 0.9998], engaged: true, gripper: open}
  - {t: 8.04, pose: [0.5826, -0.00969, 0.88398, -0.00642, 0.00504, 0.00452, 0.99996], engaged: true, gripper: open}
  - {t: 8.08, pose: [0.57944, -0.00793, 0.88498, 0.00024, 0.00711, -0.00472, 0.99996], engaged: true, gripper: open}
  - {t: 8.12, pose: [0.57184, -0.0126, 0.88769, -0.01317, 0.00689, -0.00415, 0.99988], engaged: true, gripper: open}
  - {t: 8.16, pose: [0.56616, -0.01262, 0.89167, -0.0149, 0.01006, 0.00417, 0.99983], engaged: true, gripper: open}
  - {t: 8.2, pose: [0.56528, -0.01601, 0.88931, -0.01388, 0.01016, 0.01043, 0.9998], engaged: true, gripper: open}
  - {t: 8.24, pose: [0.56488, -0.0166, 0.88984, -0.01439, -0.00165, 0.00765, 0.99987], engaged: true, gripper: open}
  - {t: 8.28, pose: [0.56691, -0.01691, 0.89094, -0.0105, 0.00278, 0.00864, 0.9999], engaged: true, gripper: open}
  - {t: 8.32, pose: [0.56467, -0.01456, 0.88964, -0.01159, -0.00305, 0.0193, 0.99974], engaged: true, gripper: open}
  - {t: 8.36, pose: [0.56507, -0.01303, 0.88925, -0.00612, -0.00381, 0.02333, 0.9997], engaged: true, gripper: open}
  - {t: 8.4, pose: [0.56676, -0.0153, 0.88714, -0.01191, -0.00529, 0.0156, 0.99979], engaged: true, gripper: open}
  - {t: 8.44, pose: [0.56611, -0.01322, 0.88395, -0.01807, -0.01231, 0.00873, 0.99972], engaged: true, gripper: open}
  - {t: 8.48, pose: [0.56735, -0.0126, 0.88528, -0.01687, -0.01208, 0.01359, 0.99969], engaged: true, gripper: open}
  - {t: 8.52, pose: [0.56831, -0.00949, 0.88736, -0.00736, -0.01033, 0.01221, 0.99984], engaged: true, gripper: open}
  - {t: 8.56, pose: [0.567, -0.00987, 0.89004, -0.01777, 0.00072, 0.01415, 0.99974], engaged: true, gripper: open}
  - {t: 8.6, pose: [0.57331, -0.00719, 0.8928, -0.01179, 0.01085, 0.00938, 0.99983], engaged: true, gripper: open}
  - {t: 8.64, pose: [0.57384, -0.01173, 0.89133, -0.00357, 0.00673, 0.02187, 0.99973], engaged: true, gripper: open}
  - {t: 8.68, pose: [0.57433, -0.01377, 0.8907, -0.01106, -0.00495, 0.01667, 0.99979], engaged: true, gripper: open}
  - {t: 8.72, pose: [0.57765, -0.01833, 0.89229, -0.01639, -0.0039, 0.00025, 0.99986], engaged: true, gripper: open}
  - {t: 8.76, pose: [0.57306, -0.02036, 0.89449, -0.02021, -0.01083, 0.01084, 0.99968], engaged: true, gripper: open}
  - {t: 8.8, pose: [0.57084, -0.02477, 0.89571, -0.01104, -0.01209, 0.01012, 0.99981], engaged: true, gripper: open}
  - {t: 8.84, pose: [0.56869, -0.02644, 0.89739, -0.01672, -0.01004, 0.01656, 0.99967], engaged: true, gripper: open}
  - {t: 8.88, pose: [0.56867, -0.02986, 0.8972, -0.01875, 0.00011, 0.0069, 0.9998], engaged: true, gripper: open}
  - {t: 8.92, pose: [0.57152, -0.03277, 0.89984, -0.00102, -0.01739, 0.01369, 0.99975], engaged: true, gripper: open}
  - {t: 8.96, pose: [0.57277, -0.03696, 0.90207, 0.00387, -0.01546, 0.00659, 0.99985], engaged: true, gripper: open}
  - {t: 9.0, pose: [0.56975, -0.04341, 0.90149, -0.00077, -0.02205, -0.0043, 0.99975], engaged: true, gripper: open}
  - {t: 9.04, pose: [0.56771, -0.04946, 0.90172, 0.00053, -0.02338, 0.00613, 0.99971], engaged: true, gripper: open}
  - {t: 9.08, pose: [0.56456, -0.05863, 0.90443, -0.00628, -0.02418, 0.01107, 0.99963], engaged: true, gripper: open}
  - {t: 9.12, pose: [0.56427, -0.06303, 0.90644, 0.00145, -0.0172, 0.01332, 0.99976], engaged: true, gripper: open}
  - {t: 9.16, pose: [0.56172, -0.07401, 0.90982, 0.00581, -0.02251, 0.00481, 0.99972], engaged: true, gripper: open}
  - {t: 9.2, pose: [0.55958, -0.07688, 0.91055, -0.00164, -0.01467, 0.00031, 0.99989], engaged: true, gripper: open}
  - {t: 9.24, pose: [0.55877, -0.08671, 0.90985, -0.0058, -0.02278, -0.00167, 0.99972], engaged: true, gripper: open}
  - {t: 9.28, pose: [0.55802, -0.09613, 0.91613, -0.00011, -0.0142, -0.00762, 0.99987], engaged: true, gripper: open}
  - {t: 9.32, pose: [0.55217, -0.10146, 0.91605, -0.00536, -0.01532, -0.00877, 0.99983], engaged: true, gripper: open}
  - {t: 9.36, pose: [0.54913, -0.10569, 0.91715, -0.00336, -0.01232, -0.01051, 0.99986], engaged: true, gripper: open}
  - {t: 9.4, pose: [0.54403, -0.11521, 0.92224, -0.00722, -0.01336, -0.00312, 0.99988], engaged: true, gripper: open}
  - {t: 9.44, pose: [0.54158, -0.12297, 0.92638, -0.00747, -0.02083, 0.00229, 0.99975], engaged: true, gripper: open}
  - {t: 9.48, pose: [0.53957, -0.12843, 0.9304, -0.02195, -0.01131, 0.00929, 0.99965], engaged: true, gripper: open}
  - {t: 9.52, pose: [0.53404, -0.13625, 0.93309, -0.01087, -0.00642, 0.0131, 0.99983], engaged: true, gripper: open}
  - {t: 9.56, pose: [0.53502, -0.14412, 0.93714, 0.00353, -0.00357, 0.00557, 0.99997], engaged: true, gripper: open}
  - {t: 9.6, pose: [0.53543, -0.15157, 0.9425, 0.01335, -0.00581, 0.00519, 0.99988], engaged: true, gripper: open}
  - {t: 9.64, pose: [0.52804, -0.16046, 0.94405, 0.00478, -0.01525, 0.00788, 0.99984], engaged: true, gripper: open}
  - {t: 9.68, pose: [0.52469, -0.17287, 0.94447, -0.00566, -0.01327, 0.00826, 0.99986], engaged: true, gripper: open}
  - {t: 9.72, pose: [0.52525, -0.17909, 0.95088, -0.01264, -0.00274, 0.00897, 0.99988], engaged: true, gripper: open}
  - {t: 9.76, pose: [0.51855, -0.18978, 0.95254, -0.01517, -0.00156, 0.0119, 0.99981], engaged: true, gripper: open}
  - {t: 9.8, pose: [0.51935, -0.19285, 0.95465, -0.01077, 0.00785, 0.01803, 0.99975], engaged: true, gripper: open}
  - {t: 9.84, pose: [0.51687, -0.20505, 0.96158, -0.00463, 0.0015, 0.0212, 0.99976], engaged: true, gripper: open}
  - {t: 9.88, pose: [0.51419, -0.21162, 0.96202, -0.00524, -0.00238, 0.01324, 0.9999], engaged: true, gripper: open}
  - {t: 9.92, pose: [0.51338, -0.21636, 0.96463, 0.00554, -0.00372, 0.0015, 0.99998], engaged: true, gripper: open}
  - {t: 9.96, pose: [0.51288, -0.22506, 0.96632, 0.004, 0.0004, 0.00512, 0.99998], engaged: true, gripper: open}
  - {t: 10.0, pose: [0.51121, -0.24024, 0.96461, 0.00199, -0.00414, 0.00878, 0.99995], engaged: true, gripper: open}
  - {t: 10.04, pose: [0.51114, -0.24641, 0.97146, 0.00178, -0.01293, 0.01787, 0.99976], engaged: true, gripper: open}
  - {t: 10.08, pose: [0.51609, -0.24766, 0.97119, 0.00348, -0.01112, 0.01572, 0.99981], engaged: true, gripper: open}
  - {t: 10.12, pose: [0.51308, -0.25611, 0.96978, 0.00979, -0.00427, 0.00342, 0.99994], engaged: true, gripper: open}
  - {t: 10.16, pose: [0.50942, -0.26195, 0.96919, -0.00012, 0.00093, 0.00883, 0.99996], engaged: true, gripper: open}
  - {t: 10.2, pose: [0.50679, -0.26487, 0.96855, -0.00137, -0.00765, 0.00856, 0.99993], engaged: true, gripper: open}
  - {t: 10.24, pose: [0.50465, -0.27096, 0.96853, -0.00874, -0.00921, 0.00933, 0.99988], engaged: true, gripper: open}
  - {t: 10.28, pose: [0.50569, -0.27751, 0.97202, -0.00679, -0.00432, 0.00879, 0.99993], engaged: true, gripper: open}
  - {t: 10.32, pose: [0.51008, -0.27934, 0.97715, -0.01094, 0.00976, 0.00725, 0.99987], engaged: true, gripper: open}
  - {t: 10.36, pose: [0.50872, -0.28777, 0.97496, -0.01256, 0.00086, 0.00727, 0.99989], engaged: true, gripper: open}
  - {t: 10.4, pose: [0.5078, -0.28715, 0.97979, -0.0186, 0.00171, 0.01009, 0.99977], engaged: true, gripper: open}
  - {t: 10.44, pose: [0.5054, -0.29062, 0.98117, -0.00439, 0.00678, 0.00877, 0.99993], engaged: true, gripper: open}
  - {t: 10.48, pose: [0.50479, -0.29174, 0.98179, -0.0026, 0.0006, 0.00885, 0.99996], engaged: true, gripper: open}
  - {t: 10.52, pose: [0.5025, -0.29397, 0.98229, -0.00189, -0.00298, 0.00176, 0.99999], engaged: true, gripper: open}
  - {t: 10.56, pose: [0.50355, -0.29578, 0.98398, 0.00111, -0.00794, 0.00184, 0.99997], engaged: true, gripper: open}
  - {t: 10.6, pose: [0.50186, -0.29664, 0.98258, 0.00083, -0.00666, -0.00435, 0.99997], engaged: true, gripper: open}
  - {t: 10.64, pose: [0.50244, -0.29727, 0.98289, 0.00253, -0.00742, 0.00056, 0.99997], engaged: true, gripper: open}
  - {t: 10.68, pose: [0.50184, -0.29851, 0.98215, 0.00156, -0.00582, -0.00137, 0.99998], engaged: true, gripper: open}
  - {t: 10.72, pose: [0.50069, -0.29982, 0.98239, -0.001, -0.00347, -0.0027, 0.99999], engaged: true, gripper: open}
  - {t: 10.76, pose: [0.50005, -0.29992, 0.9823, -2.0e-05, -0.00196, -0.00236, 1.0], engaged: true, gripper: open}
  - {t: 10.8, pose: [0.50018, -0.29997, 0.98152, 0.0005, -0.00182, -0.00088, 1.0], engaged: true, gripper: open}
  - {t: 10.84, pose: [0.5, -0.3, 0.981, 0.0, 0.0, 0.0, 1.0], engaged: true, gripper: open}
task: {arm: right, pick: orange, place: [0.688, -0.0171, 0.768]}
