#!/usr/bin/env python3
"""rostest: command_node re-reads the known objects per command and survives a bad set."""

import json
import sys
import threading
import unittest

import rospy
import rostest
from std_msgs.msg import String

from safe_teleop_msgs.msg import ObstacleCommand


class CommandObjectsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.commands = []
        cls.statuses = []
        cls.event = threading.Event()

        def on_command(msg):
            cls.commands.append(msg)
            cls.event.set()

        cls.sub = rospy.Subscriber("/safe_teleop/obstacle_command", ObstacleCommand, on_command)
        rospy.Subscriber("/command_node/status", String,
                         lambda m: cls.statuses.append(json.loads(m.data)))
        cls.pub = rospy.Publisher("/safe_teleop/transcript", String, queue_size=10)
        deadline = rospy.Time.now() + rospy.Duration(30.0)
        # both directions connected, else the first command can be lost in the handshake
        while (cls.pub.get_num_connections() == 0 or cls.sub.get_num_connections() == 0) \
                and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        rospy.sleep(0.5)

    def say(self, text):
        self.event.clear()
        before = len(self.commands)
        self.pub.publish(String(data=text))
        self.event.wait(10.0)
        self.assertGreater(len(self.commands), before, "no ObstacleCommand for %r" % text)
        return self.commands[-1]

    def test_1_known_objects(self):
        self.assertEqual(list(self.say("avoid the ketchup").enable), ["ketchup"])

    def test_2_bad_parameter_keeps_the_set(self):
        rospy.set_param("/safe_teleop/objects", "tea")  # a string, not a list
        self.assertEqual(list(self.say("avoid the mustard").enable), ["mustard"])
        kept = [s for s in self.statuses if s.get("event") == "objects_kept"]
        self.assertTrue(kept, "no objects_kept status for a bad object list")
        self.assertEqual(sorted(kept[-1]["objects"]), ["ketchup", "mustard"])

    def test_3_new_valid_set_is_used(self):
        rospy.set_param("/safe_teleop/objects", [{"name": "tea", "description": "brown tea box"}])
        self.assertEqual(list(self.say("avoid the brown tea box").enable), ["tea"])


if __name__ == "__main__":
    rospy.init_node("test_command_objects_client")
    rostest.rosrun("safe_teleop", "command_objects", CommandObjectsTest, sys.argv)
