#!/usr/bin/env python3
"""rostest: a transcript sent as soon as command_node subscribes, before its ``ready`` status
(the semantic resolver takes seconds to load), still becomes an ObstacleCommand."""

import json
import sys
import threading
import unittest

import rospy
import rostest
from std_msgs.msg import String

from safe_teleop_msgs.msg import ObstacleCommand


class CommandStartupTest(unittest.TestCase):
    def test_transcript_during_load_is_parsed(self):
        commands, ready = [], threading.Event()
        got = threading.Event()

        def on_command(msg):
            commands.append(msg)
            got.set()

        def on_status(msg):
            if json.loads(msg.data).get("event") == "ready":
                ready.set()

        rospy.Subscriber("/safe_teleop/obstacle_command", ObstacleCommand, on_command)
        rospy.Subscriber("/command_node/status", String, on_status)
        pub = rospy.Publisher("/safe_teleop/transcript", String, queue_size=10)
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        while pub.get_num_connections() == 0 and rospy.Time.now() < deadline:
            rospy.sleep(0.01)
        self.assertGreater(pub.get_num_connections(), 0, "command_node never subscribed")
        # a counted connection is an established link: publish at once, while it still loads
        sent_before_ready = not ready.is_set()
        pub.publish(String(data="avoid the ketchup"))
        rospy.loginfo("transcript sent %s command_node's ready status",
                      "before" if sent_before_ready else "after")
        # what this test is about: the node subscribes before it loads
        self.assertTrue(sent_before_ready, "command_node was ready before the test could "
                        "publish: the loading path was not exercised")
        self.assertTrue(got.wait(90.0), "the transcript sent during loading was lost")
        self.assertEqual(list(commands[0].enable), ["ketchup"])


if __name__ == "__main__":
    rospy.init_node("test_command_startup")
    rostest.rosrun("safe_teleop", "command_startup", CommandStartupTest, sys.argv)
