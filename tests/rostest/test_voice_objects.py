#!/usr/bin/env python3
"""rostest: speech_node re-reads the known objects for every utterance. It starts with no
/safe_teleop/objects; the objects of scene pick_place_000 are set afterwards and "avoid the blue
soda can" (which the default grammar hears as "avoid the bottle ..." ) must come out as the
soda; then the objects change to pick_place_004's and "avoid the gray thermos" must come out as
the thermos. A non-list objects parameter is ignored (the previous objects are kept)."""

import json
import sys
import threading
import time
import unittest

import rospy
import rostest
from std_msgs.msg import Bool, Int16MultiArray, String

from safe_teleop.speech import audio, espeak
from safe_teleop_msgs.msg import ObstacleCommand

SCENE_000 = [("table", "wooden table"), ("apple", "green apple"), ("tea", "brown tea box"),
             ("mustard", "yellow mustard bottle"), ("soda", "blue soda can"),
             ("ball", "red ball"), ("sugar", "white sugar box")]
SCENE_004 = [("table", "wooden table"), ("thermos", "gray thermos"), ("apple", "green apple"),
             ("bowl", "blue bowl")]


class Collector:
    def __init__(self, topic, kind):
        self.items = []
        self.cond = threading.Condition()
        rospy.Subscriber(topic, kind, self._cb, queue_size=50)

    def _cb(self, msg):
        with self.cond:
            self.items.append(msg)
            self.cond.notify_all()

    def wait_for(self, start, accept, timeout):
        """The first item from index ``start`` on that ``accept`` takes, or None."""
        deadline = time.monotonic() + timeout
        with self.cond:
            while time.monotonic() < deadline:
                for item in self.items[start:]:
                    if accept(item):
                        return item
                self.cond.wait(max(0.0, deadline - time.monotonic()))
        return None


def objects_param(pairs):
    return [{"name": n, "description": d} for n, d in pairs]


class VoiceObjectsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.audio = rospy.Publisher("/safe_teleop/audio", Int16MultiArray, queue_size=200)
        cls.ptt = rospy.Publisher("/safe_teleop/ptt", Bool, queue_size=10)
        cls.commands = Collector("/safe_teleop/obstacle_command", ObstacleCommand)
        cls.transcripts = Collector("/safe_teleop/transcript", String)
        cls.status = Collector("/speech_node/status", String)
        for pub in (cls.audio, cls.ptt):
            deadline = time.monotonic() + 60.0
            while pub.get_num_connections() == 0 and time.monotonic() < deadline:
                time.sleep(0.1)
        rospy.wait_for_message("/speech_node/status", String, timeout=60.0)
        # command_node subscribes to the transcript after loading its resolver: wait for it
        rospy.wait_for_message("/command_node/status", String, timeout=90.0)
        assert not rospy.has_param("/safe_teleop/objects")

    def say(self, text):
        clip = espeak.synthesize(text)
        pcm = audio.to_pcm16(audio.resample(clip.samples, clip.rate_hz))
        self.ptt.publish(Bool(data=True))
        time.sleep(0.1)
        for k in range(0, pcm.size, 1600):
            self.audio.publish(Int16MultiArray(data=pcm[k:k + 1600].tolist()))
            time.sleep(0.01)
        time.sleep(0.2)
        self.ptt.publish(Bool(data=False))

    def command_after(self, text, before_cmd, before_tr, want_command=True):
        t0 = time.monotonic()
        self.say(text)
        transcript = self.transcripts.wait_for(before_tr, lambda m: True, 30.0)
        cmd = self.commands.wait_for(before_cmd, lambda m: True, 30.0) if want_command else None
        rospy.loginfo("%r -> %r in %.1f s", text, transcript.data if transcript else None,
                      time.monotonic() - t0)
        return (transcript.data if transcript else None), cmd

    def test_1_objects_set_after_start_are_used(self):
        rospy.set_param("/safe_teleop/objects", objects_param(SCENE_000))
        n_status = len(self.status.items)
        heard, cmd = self.command_after("avoid the blue soda can", len(self.commands.items),
                                        len(self.transcripts.items))
        self.assertEqual(heard, "avoid the blue soda can")
        self.assertIsNotNone(cmd, "no ObstacleCommand")
        self.assertEqual(list(cmd.enable), ["soda"])
        event = self.status.wait_for(n_status, lambda m: json.loads(m.data)["event"] == "objects",
                                     5.0)
        self.assertIsNotNone(event, "no 'objects' status event")
        self.assertIn("soda=blue soda can", json.loads(event.data)["objects"])

    def test_2_a_change_of_objects_is_picked_up(self):
        rospy.set_param("/safe_teleop/objects", objects_param(SCENE_004))
        heard, cmd = self.command_after("avoid the gray thermos", len(self.commands.items),
                                        len(self.transcripts.items))
        self.assertEqual(heard, "avoid the gray thermos")
        self.assertEqual(list(cmd.enable), ["thermos"])

    def test_3_a_bad_objects_parameter_keeps_the_previous_objects(self):
        rospy.set_param("/safe_teleop/objects", "not a list")
        heard, _ = self.command_after("avoid the green apple", len(self.commands.items),
                                      len(self.transcripts.items), want_command=False)
        self.assertEqual(heard, "avoid the green apple")
        rospy.set_param("/safe_teleop/objects", objects_param(SCENE_004))


if __name__ == "__main__":
    rospy.init_node("test_voice_objects")
    rostest.rosrun("safe_teleop", "voice_objects", VoiceObjectsTest, sys.argv)
