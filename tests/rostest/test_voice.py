#!/usr/bin/env python3
"""rostest: espeak-ng audio published on /safe_teleop/audio while /safe_teleop/ptt is held
comes out as an ObstacleCommand; bad input keeps both nodes alive."""

import json
import sys
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
from std_msgs.msg import Bool, Int16MultiArray, String

from safe_teleop.speech import audio, espeak
from safe_teleop_msgs.msg import ObstacleCommand


class Collector:
    def __init__(self, topic, kind):
        self.items = []
        self.cond = threading.Condition()
        rospy.Subscriber(topic, kind, self._cb, queue_size=50)

    def _cb(self, msg):
        with self.cond:
            self.items.append((time.monotonic(), msg))
            self.cond.notify_all()

    def wait(self, count, timeout):
        deadline = time.monotonic() + timeout
        with self.cond:
            while len(self.items) < count and time.monotonic() < deadline:
                self.cond.wait(deadline - time.monotonic())
            return list(self.items)


class VoiceTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.audio = rospy.Publisher("/safe_teleop/audio", Int16MultiArray, queue_size=200)
        cls.ptt = rospy.Publisher("/safe_teleop/ptt", Bool, queue_size=10)
        cls.transcript_pub = rospy.Publisher("/safe_teleop/transcript", String, queue_size=10)
        cls.commands = Collector("/safe_teleop/obstacle_command", ObstacleCommand)
        cls.transcripts = Collector("/safe_teleop/transcript", String)
        for topic in ("/safe_teleop/audio", "/safe_teleop/ptt"):
            deadline = time.monotonic() + 60.0
            pub = cls.audio if topic.endswith("audio") else cls.ptt
            while pub.get_num_connections() == 0 and time.monotonic() < deadline:
                time.sleep(0.1)
        deadline = time.monotonic() + 60.0
        while cls.transcript_pub.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.1)
        status = rospy.wait_for_message("/speech_node/status", String, timeout=60.0)
        assert json.loads(status.data)["event"] in ("ready", "recording", "transcript")
        # command_node subscribes to the transcript only after loading its semantic resolver
        # (~2 s idle, 9.5 s at load 16); the test's own transcript subscriber already counts
        # as a connection, so wait for command_node's latched status (published after it
        # subscribed), else the first transcript is lost (the session-2 flake of test_1)
        rospy.wait_for_message("/command_node/status", String, timeout=90.0)

    def say(self, text):
        clip = espeak.synthesize(text)
        pcm = audio.to_pcm16(audio.resample(clip.samples, clip.rate_hz))
        self.ptt.publish(Bool(data=True))
        time.sleep(0.1)
        for k in range(0, pcm.size, 1600):        # 100 ms chunks, faster than real time
            self.audio.publish(Int16MultiArray(data=pcm[k:k + 1600].tolist()))
            time.sleep(0.01)
        time.sleep(0.2)
        self.ptt.publish(Bool(data=False))
        return time.monotonic()

    def test_1_spoken_command_becomes_an_obstacle_command(self):
        before = len(self.commands.items)
        released = self.say("avoid the ketchup and the yellow box")
        items = self.commands.wait(before + 1, 30.0)
        self.assertGreater(len(items), before, "no ObstacleCommand")
        when, cmd = items[before]
        self.assertEqual(sorted(cmd.enable), ["ketchup", "yellow box"])
        self.assertEqual(list(cmd.disable), [])
        self.assertEqual(cmd.backend, "lexicon")      # the LLM endpoint is unreachable
        self.assertEqual(json.loads(cmd.raw), {"enable": list(cmd.enable), "disable": []})
        self.assertIn("yellow box", cmd.transcript)      # ketchup may come out as "catsup"
        rospy.loginfo("release -> ObstacleCommand %.0f ms (LLM endpoint refused, lexicon "
                      "answered)", (when - released) * 1000.0)
        self.assertLess(when - released, 3.0)        # loose: CI machines are shared

    def test_2_dialogue_state_remove_it(self):
        before = len(self.commands.items)
        self.transcript_pub.publish(String(data="avoid the mustard"))
        self.commands.wait(before + 1, 10.0)
        self.transcript_pub.publish(String(data="remove it"))
        items = self.commands.wait(before + 2, 10.0)
        self.assertEqual(list(items[before + 1][1].disable), ["mustard"])

    def test_3_bad_input_keeps_the_nodes_alive(self):
        self.ptt.publish(Bool(data=False))                      # release without press
        self.ptt.publish(Bool(data=True))
        self.ptt.publish(Bool(data=False))                      # empty utterance
        self.transcript_pub.publish(String(data="\x00\x01 ###"))
        self.transcript_pub.publish(String(data=""))
        self.transcript_pub.publish(String(data="avoid " * 600))  # over the length limit
        noise = (np.random.default_rng(0).normal(0, 0.2, 8000) * 32767).astype(np.int16)
        self.ptt.publish(Bool(data=True))
        self.audio.publish(Int16MultiArray(data=noise.tolist()))
        self.ptt.publish(Bool(data=False))
        time.sleep(2.0)
        before = len(self.commands.items)
        self.transcript_pub.publish(String(data="stop avoiding the gray box"))
        items = self.commands.wait(before + 1, 10.0)
        self.assertEqual(list(items[-1][1].disable), ["gray box"])

    def test_4_uncertain_command_is_refused_not_published(self):
        """The confidence gate: "la caja" fits both boxes equally (neither avoided, so the
        dialogue state does not decide): no
        ObstacleCommand, a not_understood status with the please-repeat message, and the
        dialogue state unchanged (the next "remove it" has nothing new to refer to)."""
        statuses = Collector("/command_node/status", String)
        time.sleep(0.5)
        before = len(self.commands.items)
        self.transcript_pub.publish(String(data="remove everything"))   # nothing avoided now
        self.commands.wait(before + 1, 10.0)
        before = len(self.commands.items)
        self.transcript_pub.publish(String(data="evita la caja"))
        deadline = time.monotonic() + 10.0
        refused = None
        while refused is None and time.monotonic() < deadline:
            for _, msg in statuses.wait(1, 1.0):
                info = json.loads(msg.data)
                if info.get("event") == "not_understood" and info.get("transcript") == \
                        "evita la caja":
                    refused = info
        self.assertIsNotNone(refused, "no not_understood status")
        self.assertIn("please repeat", refused["message"])
        self.assertTrue(any("caja" in r for r in refused["reasons"]), refused)
        time.sleep(1.0)
        self.assertEqual(len(self.commands.items), before)     # nothing was published
        self.transcript_pub.publish(String(data="evita la caja amarilla"))
        items = self.commands.wait(before + 1, 10.0)
        self.assertEqual(list(items[before][1].enable), ["yellow box"])


if __name__ == "__main__":
    rospy.init_node("test_voice")
    rostest.rosrun("safe_teleop", "voice", VoiceTest, sys.argv)
