# Self-collision pairs of the bridge. Each entry of `pairs` is [pattern A, pattern B]: glob
# patterns (fnmatch) on the capsule names of capsules.yaml; every capsule matching A is paired
# with every capsule matching B (capsules on the same link never are). `exclude` removes pairs
# the same way (either order). Distances are in metres; d_i, d_s live in bridge.yaml.
pairs:
  # hands against each other and against the other arm's elbow, forearm and wrist
  - [hand_left_safety_box, hand_right_safety_box]
  - [hand_left_safety_box, "arm_right_[3456]_link"]
  - [hand_right_safety_box, "arm_left_[3456]_link"]
  # forearms and wrists of the two arms against each other
  - ["arm_left_[456]_link", "arm_right_[456]_link"]
  # hands, wrists and forearms against torso, base and head
  - ["hand_*_safety_box", "torso_*"]
  - ["hand_*_safety_box", base_link]
  - ["hand_*_safety_box", "head_*"]
  - ["arm_*_[456]_link", "torso_*"]
  - ["arm_*_[456]_link", base_link]
  - ["arm_*_[456]_link", "head_*"]
exclude: []
