#!/usr/bin/env python3
"""rostest: command_node's OpenAI-compatible backend through ROS, against a local chat server
(stdlib http.server) speaking the OpenAI protocol: a schema-valid answer is used, garbage and
off-schema answers are logged and the lexicon answers instead."""

import http.server
import json
import sys
import threading
import time
import unittest

import rospy
import rostest
from std_msgs.msg import String

from safe_teleop_msgs.msg import ObstacleCommand

PORT = 18765


class Chat(http.server.BaseHTTPRequestHandler):
    answers: list = []
    seen: list = []

    def log_message(self, *args):
        pass

    def do_POST(self):
        body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        Chat.seen.append(body)
        content = Chat.answers.pop(0) if Chat.answers else "{}"
        payload = json.dumps({"choices": [{"message": {"role": "assistant",
                                                       "content": content}}]}).encode()
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(payload)))
        self.end_headers()
        self.wfile.write(payload)


class VoiceLlmTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = http.server.ThreadingHTTPServer(("127.0.0.1", PORT), Chat)
        threading.Thread(target=cls.server.serve_forever, daemon=True).start()
        cls.commands = []
        cls.cond = threading.Condition()
        cls.sub = rospy.Subscriber("/safe_teleop/obstacle_command", ObstacleCommand, cls._cb)
        cls.pub = rospy.Publisher("/safe_teleop/transcript", String, queue_size=10)
        deadline = time.monotonic() + 30.0
        # both directions connected, else the first command can be lost in the handshake
        while (cls.pub.get_num_connections() == 0 or cls.sub.get_num_connections() == 0) \
                and time.monotonic() < deadline:
            time.sleep(0.1)
        time.sleep(0.5)

    @classmethod
    def _cb(cls, msg):
        with cls.cond:
            cls.commands.append(msg)
            cls.cond.notify_all()

    def say(self, text, answer):
        Chat.answers.append(answer)
        n = len(self.commands)
        self.pub.publish(String(data=text))
        deadline = time.monotonic() + 10.0
        with self.cond:
            while len(self.commands) <= n and time.monotonic() < deadline:
                self.cond.wait(0.2)
        self.assertGreater(len(self.commands), n, "no ObstacleCommand for %r" % text)
        return self.commands[n]

    def test_valid_then_garbage_then_off_schema(self):
        cmd = self.say("avoid the red sauce", json.dumps({"enable": ["Ketchup"],
                                                          "disable": []}))
        self.assertEqual(cmd.backend, "openai")
        self.assertEqual(list(cmd.enable), ["ketchup"])
        request = json.loads(Chat.seen[-1]["messages"][-1]["content"])
        self.assertEqual(request["command"], "avoid the red sauce")
        cmd = self.say("remove it", "sorry, I cannot do JSON today")
        self.assertEqual(cmd.backend, "lexicon")
        self.assertEqual(list(cmd.disable), ["ketchup"])       # dialogue state kept
        request = json.loads(Chat.seen[-1]["messages"][-1]["content"])
        self.assertEqual(request["active"], ["ketchup"])
        cmd = self.say("avoid the monster", json.dumps({"enable": "mustard"}))
        self.assertEqual(cmd.backend, "lexicon")
        self.assertEqual(list(cmd.enable), ["mustard"])
        self.assertEqual(json.loads(cmd.raw), {"enable": ["mustard"], "disable": []})


if __name__ == "__main__":
    rospy.init_node("test_voice_llm")
    rostest.rosrun("safe_teleop", "voice_llm", VoiceLlmTest, sys.argv)
