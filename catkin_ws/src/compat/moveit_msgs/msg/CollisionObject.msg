# A collision object for a planning scene (compat copy of moveit_msgs 0.11.x, ROS Noetic).
# The md5sum depends on field types, names, order and constants: keep them exactly as upstream.
# Comments are ours and do not change the md5sum.

# Frame and stamp in which `pose` is expressed.
Header header

# Pose of the object in the header frame; shape and subframe poses are relative to it.
geometry_msgs/Pose pose

# Object name.
string id

# Optional database reference of the object.
object_recognition_msgs/ObjectType type

# Geometry: primitives, meshes and planes, each with a pose relative to `pose`.
shape_msgs/SolidPrimitive[] primitives
geometry_msgs/Pose[] primitive_poses

shape_msgs/Mesh[] meshes
geometry_msgs/Pose[] mesh_poses

shape_msgs/Plane[] planes
geometry_msgs/Pose[] plane_poses

# Named frames attached to the object (same length for names and poses).
string[] subframe_names
geometry_msgs/Pose[] subframe_poses

# Add (replace if present), remove, append geometry, or move an existing object.
byte ADD=0
byte REMOVE=1
byte APPEND=2
byte MOVE=3

# One of the constants above.
byte operation
