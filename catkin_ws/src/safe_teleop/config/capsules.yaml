# Capsules of the robot links for the bridge's collision avoidance, written by
# `safe-teleop fit-capsules` from tiago_dual.urdf. Each: name, link (URDF frame), p0/p1 segment ends
# (m, link frame), radius (m). Fitted to contain the link's collision mesh.
capsules:
- name: arm_left_1_link
  link: arm_left_1_link
  p0: [0.129084, -0.044012, 0.029173]
  p1: [0.0027, 0.008779, -0.005998]
  radius: 0.062518
- name: arm_left_2_link
  link: arm_left_2_link
  p0: [0.045581, -0.002223, -0.003023]
  p1: [0.008901, 0.00406, -0.025047]
  radius: 0.066953
- name: arm_left_3_link
  link: arm_left_3_link
  p0: [-0.014084, 0.00933, 0.2238]
  p1: [-0.001573, -0.001774, 0.037756]
  radius: 0.069533
- name: arm_left_4_link
  link: arm_left_4_link
  p0: [0.145477, -0.017756, -0.029206]
  p1: [0.002005, -0.003963, -0.018893]
  radius: 0.069012
- name: arm_left_5_link
  link: arm_left_5_link
  p0: [0.000772, 3.3e-05, -0.128571]
  p1: [0.000772, 3.3e-05, -0.043105]
  radius: 0.069706
- name: arm_left_6_link
  link: arm_left_6_link
  p0: [-0.013145, 0.0, 0.0]
  p1: [0.002689, 0.0, 0.0]
  radius: 0.041971
- name: arm_right_1_link
  link: arm_right_1_link
  p0: [0.129084, -0.044012, -0.029173]
  p1: [0.0027, 0.008779, 0.005998]
  radius: 0.062518
- name: arm_right_2_link
  link: arm_right_2_link
  p0: [0.045581, -0.002223, 0.003023]
  p1: [0.008901, 0.00406, 0.025047]
  radius: 0.066953
- name: arm_right_3_link
  link: arm_right_3_link
  p0: [-0.014084, 0.00933, -0.2238]
  p1: [-0.001573, -0.001774, -0.037756]
  radius: 0.069533
- name: arm_right_4_link
  link: arm_right_4_link
  p0: [-0.145477, 0.017756, 0.029206]
  p1: [-0.002005, 0.003963, 0.018893]
  radius: 0.069012
- name: arm_right_5_link
  link: arm_right_5_link
  p0: [-0.000772, -3.3e-05, 0.043105]
  p1: [-0.000772, -3.3e-05, 0.128571]
  radius: 0.069706
- name: arm_right_6_link
  link: arm_right_6_link
  p0: [-0.002689, 0.0, 0.0]
  p1: [0.013145, 0.0, 0.0]
  radius: 0.041971
- name: base_link
  link: base_link
  p0: [-1.1e-05, 0.0, 0.041466]
  p1: [-1.1e-05, 0.0, 0.085641]
  radius: 0.275554
- name: hand_left_safety_box
  link: hand_left_safety_box
  p0: [-0.065807, 0.0, 0.0]
  p1: [0.065807, 0.0, 0.0]
  radius: 0.112142
- name: hand_right_safety_box
  link: hand_right_safety_box
  p0: [-0.065807, 0.0, 0.0]
  p1: [0.065807, 0.0, 0.0]
  radius: 0.112142
- name: head_1_link
  link: head_1_link
  p0: [0.009988, 0.0, 0.046865]
  p1: [0.009988, 0.0, 0.100619]
  radius: 0.087263
- name: head_2_link
  link: head_2_link
  p0: [0.010467, 0.03844, 0.058268]
  p1: [0.013334, 0.038298, -0.049482]
  radius: 0.130416
- name: torso_fixed_column_link
  link: torso_fixed_column_link
  p0: [0.0, 0.0, 0.052068]
  p1: [0.0, 0.0, 0.497932]
  radius: 0.170768
- name: torso_fixed_link_0
  link: torso_fixed_link
  p0: [-0.074471, 0.0, 0.02]
  p1: [0.244471, 0.0, 0.02]
  radius: 0.132921
- name: torso_fixed_link_1
  link: torso_fixed_link
  p0: [-0.081898, 0.0, 0.05]
  p1: [0.081898, 0.0, 0.05]
  radius: 0.141362
- name: torso_lift_link_0_p0
  link: torso_lift_link
  p0: [0.000932, -0.06259, -0.424979]
  p1: [0.000932, -0.06259, -0.266983]
  radius: 0.13769
- name: torso_lift_link_0_p1
  link: torso_lift_link
  p0: [0.000932, 0.06259, -0.424979]
  p1: [0.000932, 0.06259, -0.266983]
  radius: 0.13769
- name: torso_lift_link_0_p2
  link: torso_lift_link
  p0: [-0.092661, -0.083516, -0.150188]
  p1: [-0.092661, -0.083516, -0.03479]
  radius: 0.114194
- name: torso_lift_link_0_p3
  link: torso_lift_link
  p0: [-0.092885, 0.083779, -0.149864]
  p1: [-0.092885, 0.083779, -0.034901]
  radius: 0.114556
- name: torso_lift_link_0_p4
  link: torso_lift_link
  p0: [0.047003, -0.083516, -0.166797]
  p1: [0.047003, -0.083516, -0.034861]
  radius: 0.114424
- name: torso_lift_link_0_p5
  link: torso_lift_link
  p0: [0.047003, 0.083779, -0.166758]
  p1: [0.047003, 0.083779, -0.034925]
  radius: 0.114636
- name: torso_lift_link_1
  link: torso_lift_link
  p0: [0.023139, 0.183577, -0.208937]
  p1: [0.023139, 0.185104, -0.265576]
  radius: 0.058061
- name: torso_lift_link_2
  link: torso_lift_link
  p0: [0.023139, -0.176423, -0.208937]
  p1: [0.023139, -0.174896, -0.265576]
  radius: 0.058061
- name: torso_lift_link_3
  link: torso_lift_link
  p0: [0.128948, 0.000275, -0.056298]
  p1: [0.18849, 0.001507, -0.040476]
  radius: 0.093463
