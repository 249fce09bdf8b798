"""The compat moveit_msgs is wire-identical to moveit_msgs 0.11.x (ROS Noetic)."""

import subprocess

# `rosmsg md5 <type>` on ROS Noetic with moveit_msgs 0.11.x / object_recognition_msgs 0.4.x.
NOETIC_MD5 = {
    "moveit_msgs/CollisionObject": "dbba710596087da521c07564160dfccb",
    "object_recognition_msgs/ObjectType": "ac757ec5be1998b0167e7efcda79e3cf",
    # dependencies from the system; pinned so a drift there is seen too
    "shape_msgs/SolidPrimitive": "d8f8cbc74c5ff283fca29569ccefb45d",
    "shape_msgs/Mesh": "1ffdae9486cd3316a121c578b47a85cc",
    "shape_msgs/Plane": "2c1b92ed8f31492f8e73f6a4a44ca796",
    "geometry_msgs/Pose": "e45d45a5a1ce597b249e23fb30fc871f",
    "std_msgs/Header": "2176decaecbce78abc3b96ef049fabed",
}


def test_python_classes_carry_noetic_md5():
    from moveit_msgs.msg import CollisionObject
    from object_recognition_msgs.msg import ObjectType

    assert CollisionObject._md5sum == NOETIC_MD5["moveit_msgs/CollisionObject"]
    assert ObjectType._md5sum == NOETIC_MD5["object_recognition_msgs/ObjectType"]
    assert (CollisionObject.ADD, CollisionObject.REMOVE, CollisionObject.APPEND,
            CollisionObject.MOVE) == (0, 1, 2, 3)


def test_rosmsg_md5_matches_noetic():
    for msg_type, md5 in NOETIC_MD5.items():
        out = subprocess.run(["rosmsg", "md5", msg_type], capture_output=True, text=True,
                             check=True).stdout.strip()
        assert out == md5, msg_type


def test_our_messages_import_with_fields():
    from safe_teleop_msgs.msg import (
        CartesianReference,
        ControllerStatus,
        ObstacleCommand,
        SegmentedObject,
        SegmentedObjectArray,
    )
    from safe_teleop_msgs.srv import GetCollisionObjects

    assert CartesianReference.__slots__ == ["header", "arm", "pose", "feedforward", "engaged"]
    assert ObstacleCommand.__slots__ == ["header", "transcript", "enable", "disable", "backend",
                                         "raw"]
    assert SegmentedObject.__slots__ == ["header", "id", "phrase", "score", "cloud"]
    assert "objects" in SegmentedObjectArray.__slots__
    assert ControllerStatus.HALT_QP_FAILURE != ControllerStatus.RUNNING
    # the loop's overrun accounting (docs/controller.md, "Real time"), at the message's end
    timing = dict(zip(ControllerStatus.__slots__, ControllerStatus._slot_types))
    assert ControllerStatus.__slots__[-12:-9] == [
        "loop_period_error_p50_us", "loop_period_error_p99_us", "loop_period_error_max_us"]
    assert ControllerStatus.__slots__[-9:] == [
        "loop_cycles", "loop_overruns", "loop_preempted_cycles", "loop_late_wakeups",
        "loop_catchup_cycles", "loop_cycle_cpu_p99_us", "loop_cycle_cpu_max_us",
        "loop_cycle_wall_max_us", "host_steal_ms"]
    assert [timing[k] for k in ControllerStatus.__slots__[-9:]] == ["uint64"] * 5 + ["float64"] * 4
    assert GetCollisionObjects._response_class.__slots__ == ["objects"]
