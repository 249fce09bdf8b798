# The voice demo's objects (voice.test, the README quick start):
#   roslaunch safe_teleop voice.launch objects_file:=$(rospack find safe_teleop)/config/demo_objects.yaml
# Format: config/objects.yaml.
objects:
  - {name: ketchup, description: red sauce bottle, color: red}
  - {name: mustard, description: yellow sauce bottle, color: yellow}
  - {name: yellow box, description: "", color: yellow}
  - {name: gray box, description: "", color: gray}
