#!/usr/bin/env python3
"""rostest: the speech lines of all scenes (catkin_ws/src/safe_teleop/scenes/*.yaml) spoken
with espeak-ng into speech_node (push-to-talk audio on topics, the scene's objects on
/safe_teleop/objects, changed scene by scene) come out of command_node as the ObstacleCommand
the scene intends (suite.scene_intent: the scene object the line names, from the scene's YAML,
never the parser's output of the same text; command_node's dialogue state is reset between lines
by disabling what the previous line enabled)."""

import sys
import threading
import time
import unittest
from pathlib import Path

import rospy
import rostest
from std_msgs.msg import Bool, Int16MultiArray, String

from safe_teleop.sim.scenes.scene import load_scene
from safe_teleop.speech import audio, espeak
from safe_teleop_eval.parsing.suite import SCENE_VERBS, scene_intent
from safe_teleop_msgs.msg import ObstacleCommand

SCENES = sorted((Path(__file__).resolve().parents[2] / "catkin_ws" / "src" / "safe_teleop"
                 / "scenes").glob("*.yaml"))


class Collector:
    def __init__(self, topic, kind):
        self.items = []
        self.cond = threading.Condition()
        rospy.Subscriber(topic, kind, self._cb, queue_size=50)

    def _cb(self, msg):
        with self.cond:
            self.items.append(msg)
            self.cond.notify_all()

    def next_after(self, start, timeout):
        deadline = time.monotonic() + timeout
        with self.cond:
            while len(self.items) <= start and time.monotonic() < deadline:
                self.cond.wait(max(0.0, deadline - time.monotonic()))
            return self.items[start] if len(self.items) > start else None


class VoiceScenesTest(unittest.TestCase):
    def test_all_scene_lines(self):
        audio_pub = rospy.Publisher("/safe_teleop/audio", Int16MultiArray, queue_size=200)
        ptt = rospy.Publisher("/safe_teleop/ptt", Bool, queue_size=10)
        transcript_pub = rospy.Publisher("/safe_teleop/transcript", String, queue_size=10)
        commands = Collector("/safe_teleop/obstacle_command", ObstacleCommand)
        transcripts = Collector("/safe_teleop/transcript", String)
        for pub in (audio_pub, ptt, transcript_pub):
            deadline = time.monotonic() + 60.0
            while pub.get_num_connections() == 0 and time.monotonic() < deadline:
                time.sleep(0.1)
        rospy.wait_for_message("/speech_node/status", String, timeout=60.0)
        # command_node subscribes to the transcript after loading its resolver: wait for it
        rospy.wait_for_message("/command_node/status", String, timeout=90.0)
        report, wrong, total = [], 0, 0
        for path in SCENES:
            scene = load_scene(path)
            objects = [{"name": o.name, "description": o.description} for o in scene.objects]
            rospy.set_param("/safe_teleop/objects", objects)
            for entry in scene.speech:
                # English lines: pocketsphinx (voice.launch's default ASR) is English only
                if entry.text is None or not entry.text.lower().startswith(
                        tuple(p for p, _ in SCENE_VERBS)):
                    continue
                total += 1
                want = scene_intent(entry.text, objects)
                n_cmd, n_tr = len(commands.items), len(transcripts.items)
                clip = espeak.synthesize(entry.text)
                pcm = audio.to_pcm16(audio.resample(clip.samples, clip.rate_hz))
                ptt.publish(Bool(data=True))
                time.sleep(0.1)
                for k in range(0, pcm.size, 1600):
                    audio_pub.publish(Int16MultiArray(data=pcm[k:k + 1600].tolist()))
                    time.sleep(0.01)
                time.sleep(0.2)
                ptt.publish(Bool(data=False))
                heard = transcripts.next_after(n_tr, 30.0)
                cmd = commands.next_after(n_cmd, 10.0) if heard is not None else None
                got = (list(cmd.enable), list(cmd.disable)) if cmd is not None else None
                good = got == (want["enable"], want["disable"])
                wrong += not good
                report.append("%s %r -> %r -> %s %s" % (path.name, entry.text,
                                                        heard.data if heard else None, got,
                                                        "ok" if good else "WRONG"))
                if cmd is not None and cmd.enable:    # back to nothing avoided
                    n_cmd = len(commands.items)
                    transcript_pub.publish(String(data="remove all"))
                    commands.next_after(n_cmd, 10.0)
        rospy.loginfo("voice_scenes: %d/%d scene lines\n%s", total - wrong, total,
                      "\n".join(report))
        self.assertGreaterEqual(total, len(SCENES) // 2)
        self.assertEqual(wrong, 0, "\n".join(report))


if __name__ == "__main__":
    rospy.init_node("test_voice_scenes")
    rostest.rosrun("safe_teleop", "voice_scenes", VoiceScenesTest, sys.argv)
