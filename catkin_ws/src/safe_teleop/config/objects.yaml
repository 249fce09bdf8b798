# The lab's known objects: what the operator can name in a voice command. Loaded by
# command_node and speech_node (~objects_file; voice.launch passes this file by default) when
# neither ~objects nor /safe_teleop/objects is set (sim_node sets the latter to a scene's
# objects). Fields: name (canonical, what ObstacleCommand carries; required), description
# (free text the parser and the semantic resolver match), synonyms (other names), color
# (a colour name or [r, g, b] in 0..1). Replace the entries below with your lab's objects.
objects:
  # the support surface (pilot: obstacle id support_surface): "you may touch the table"
  # disables it, "don't touch the table" / "avoid the table" enables it
  - name: support_surface
    description: the table the objects stand on
    synonyms: [table, tabletop, work surface, bench]
    color: brown
