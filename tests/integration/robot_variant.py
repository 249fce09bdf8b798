"""A TIAGo++ URDF variant for the robot-integration tests: the Hey5 hands' links named as a
PAL-gripper URDF names its end effector (``hand_*`` links renamed ``gripper_*``).

Only link names change (``<link name>`` and the joints' ``parent``/``child`` links); joint
names and meshes stay, so the twin's /joint_states (the Hey5 URDF's joints) still drive every
link through robot_state_publisher. It stands in for a robot whose end-effector links are not
the shipped capsules' and pairs' names; it is not PAL's gripper geometry.
"""

import re
from pathlib import Path

from safe_teleop import robot_model

OLD, NEW = "hand_", "gripper_"


def gripper_variant(uri_style: str = "file") -> str:
    """The example-robot-data TIAGo++ URDF, mesh URIs in ``uri_style``, hand links renamed."""
    text = robot_model.resolve_uris(robot_model.wheel_urdf_path().read_text(), uri_style)
    out, n = re.subn(r'(<link\s+name="|link="|reference=")%s' % OLD,
                     r"\g<1>%s" % NEW, text)
    assert n > 40 and 'name="%sleft_grasping_frame"' % NEW in out
    return out


def write_gripper_variant(path: Path, uri_style: str = "file") -> Path:
    path = Path(path)
    path.write_text(gripper_variant(uri_style))
    return path
