"""safe_teleop: safe bimanual teleoperation of a TIAGo++ with language-guided collision avoidance.

The modules of this package are the functional core: none of them imports rospy. The rospy
nodes live in ``safe_teleop.nodes`` and the executables in the catkin package's ``scripts/``.
"""

__version__ = "0.1.0"
