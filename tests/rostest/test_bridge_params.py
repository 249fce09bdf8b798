#!/usr/bin/env python3
"""rostest: the bridge refuses bad parameters at start with a clear reason, and a robot profile
with other controller names and topics is what it publishes (see bridge_params.test)."""

import os
import subprocess
import sys
import time
import unittest

import rosgraph
import rospy
import rostest
import yaml

CONFIG = os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "catkin_ws", "src",
                      "safe_teleop", "config")
ARMS = {arm: ["arm_%s_%d_joint" % (arm, i) for i in range(1, 8)] for arm in ("left", "right")}


def _binary() -> str:
    import roslib.packages

    found = roslib.packages.find_node("safe_teleop_bridge", "safe_teleop_bridge_node")
    if not found:
        raise RuntimeError("safe_teleop_bridge_node is not built")
    return found[0]


def _load(ns: str) -> None:
    """bridge.yaml, capsules.yaml and collision_pairs.yaml into ns, as bridge.launch does."""
    for name, sub in (("bridge.yaml", ""), ("capsules.yaml", ""),
                      ("collision_pairs.yaml", "collision_pairs")):
        with open(os.path.join(CONFIG, name)) as f:
            data = yaml.safe_load(f)
        rospy.set_param(ns + ("/" + sub if sub else ""), data)


class BridgeParamsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_bridge_params")
        deadline = time.time() + 30
        while not rospy.has_param("/robot_description") and time.time() < deadline:
            time.sleep(0.1)
        cls.binary = _binary()
        cls.case = 0

    def _start(self, settings):
        type(self).case += 1
        name = "bp_case_%d" % self.case
        ns = "/" + name
        _load(ns)
        for key, value in settings.items():
            rospy.set_param(key if key.startswith("/") else ns + "/" + key, value)
        proc = subprocess.Popen([self.binary, "__name:=" + name], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)
        return name, proc

    def _refused(self, settings, reason):
        name, proc = self._start(settings)
        try:
            out, _ = proc.communicate(timeout=60)
        finally:
            if proc.poll() is None:
                proc.kill()
        self.assertEqual(proc.returncode, 1, "%s: started with %s\n%s" % (name, settings, out))
        self.assertIn("bad configuration", out)
        self.assertIn(reason, out, out)

    def test_bad_profiles_and_values_are_refused(self):
        controllers = {"arm_left_controller": ARMS["left"], "arm_right_controller": ARMS["right"],
                       "torso_controller": ["torso_lift_joint"]}
        unknown = dict(controllers, arm_left_controller=ARMS["left"][:6] + ["no_such_joint"])
        self._refused({"robot/controllers": unknown},
                      "joint no_such_joint of arm_left_controller is not a joint of the controller")
        twice = dict(controllers, arm_right_controller=ARMS["right"] + ["torso_lift_joint"])
        self._refused({"robot/controllers": twice}, "torso_lift_joint is in both")
        no_torso = {k: v for k, v in controllers.items() if k != "torso_controller"}
        self._refused({"robot/controllers": no_torso},
                      "joint torso_lift_joint moves in the QP but no controller")
        self._refused({"robot/controllers": {"arm_left_controller": "arm_left_1_joint"}},
                      "robot/controllers/arm_left_controller must be a non-empty list of joints")
        self._refused({"robot/command_topic": "/command"}, "must contain {controller}")
        self._refused({"node/rate_hz": "fast"}, "~node/rate_hz must be a number")
        self._refused({"controller/velocity_scal": 0.5},
                      "unknown parameter ~controller/velocity_scal")
        self._refused({"node/trajectory_lead_s": 2.0}, "~node/trajectory_lead_s must be in (0, 1]")
        self._refused({"controller/max_pairs": 40.5}, "~controller/max_pairs must be an integer")

    def test_profile_names_the_controllers_and_topics(self):
        profile = {"controllers": {"left_arm": ARMS["left"], "right_arm": ARMS["right"],
                                   "torso": ["torso_lift_joint"]},
                   "command_topic": "/bp/{controller}/command"}
        rospy.set_param("/safe_teleop/robot", profile)  # the global profile (config/robot.yaml)
        name, proc = self._start({})
        try:
            wanted = {"/bp/left_arm/command", "/bp/right_arm/command", "/bp/torso/command"}
            master = rosgraph.Master("/test_bridge_params")
            deadline = time.time() + 60
            topics = set()
            while time.time() < deadline and proc.poll() is None:
                pubs = master.getSystemState()[0]
                topics = {t for t, nodes in pubs if "/" + name in nodes}
                if wanted <= topics:
                    break
                time.sleep(0.2)
            self.assertIsNone(proc.poll(), "the node exited with a good profile")
            self.assertLessEqual(wanted, topics)
            self.assertNotIn("/arm_left_controller/command", topics)
        finally:
            rospy.delete_param("/safe_teleop/robot")
            proc.terminate()
            try:
                proc.wait(20)
            except subprocess.TimeoutExpired:
                proc.kill()


if __name__ == "__main__":
    rostest.rosrun("safe_teleop", "bridge_params", BridgeParamsTest, sys.argv)
