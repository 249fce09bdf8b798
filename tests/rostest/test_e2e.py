#!/usr/bin/env python3
"""rostest (e2e.test): voice -> parser -> pixels grounding -> mesher -> bridge -> twin.

The test says exactly what the scene's speech says (scene pick_place_000: its ``speech``
entries, which name the objects the generator placed on the operator's path, ``meta.named``),
nothing more. Spoken commands are espeak-ng wavs made here, streamed as push-to-talk audio
(std_msgs/Int16MultiArray, 16 kHz mono) to speech_node. Asserted:
  * the named objects and the support surface (the table plane, support_surface_node) reach
    the bridge (ControllerStatus.obstacle_count, the bridge's ``bridge_obstacles`` markers)
    before the replayed operator starts moving;
  * the robot never touches the named objects nor the table while the operator drives its
    path through them (/sim/contacts; contacts with the unnamed distractors are logged and
    reported, not asserted: nobody asked to avoid them);
  * the status topic reports them (obstacle_count, a finite min_obstacle_distance_m);
  * "stop avoiding the <first named object>" (by voice) removes it: CollisionObject REMOVE, the
    bridge's obstacle_count and markers drop by one.
"""

import json
import os
import subprocess
import sys
import tempfile
import threading
import time
import unittest
from typing import Any, Dict, List

import rospy
import rostest
from moveit_msgs.msg import CollisionObject
from std_msgs.msg import Bool, Int16MultiArray, String
from visualization_msgs.msg import MarkerArray

from safe_teleop.speech import audio as audio_utils
from safe_teleop_msgs.msg import ControllerStatus, ObstacleCommand

SCENE_FILE = "pick_place_000.yaml"
SUPPORT_ID = "support_surface"
TABLE = ("table", "shelf", "shelf_top", "shelf_back")
CHUNK = 1600                  # audio samples per message (0.1 s at 16 kHz)


def scene_speech() -> List[Any]:
    """(utterance, object) for each speech entry of the scene: what it says, what it names."""
    import rospkg
    import yaml

    path = os.path.join(rospkg.RosPack().get_path("safe_teleop"), "scenes", SCENE_FILE)
    scene = yaml.safe_load(open(path))
    texts = [e["text"] for e in scene["speech"]]
    named = scene["meta"]["named"]
    assert len(texts) == len(named), (texts, named)
    return list(zip(texts, named))


SAY = tuple(scene_speech())
NAMED = tuple(name for _, name in SAY)


def espeak_pcm16(text: str) -> List[int]:
    """``text`` spoken by espeak-ng into a wav file, as 16 kHz 16-bit PCM samples."""
    with tempfile.TemporaryDirectory() as tmp:
        wav = os.path.join(tmp, "utterance.wav")
        subprocess.run(["espeak-ng", "-v", "en-us", "-s", "140", "-w", wav, text],
                       check=True, capture_output=True, timeout=30)
        sound = audio_utils.load_wav(wav)
    pcm = audio_utils.to_pcm16(audio_utils.resample(sound.samples, sound.rate_hz))
    return [int(v) for v in pcm]


def hull_containment(co: Any, name: str) -> Any:
    """How much of the scene's true object lies inside the mesher's hull (diagnostics):
    (fraction of surface sample points inside, largest distance outside, m)."""
    import numpy as np
    import rospkg
    import yaml

    if co is None or not co.meshes:
        return None
    scene = yaml.safe_load(open(os.path.join(rospkg.RosPack().get_path("safe_teleop"),
                                             "scenes", SCENE_FILE)))
    obj = [o for o in scene["objects"] if o["name"] == name][0]
    V = np.array([[p.x, p.y, p.z] for p in co.meshes[0].vertices])
    T = np.array([t.vertex_indices for t in co.meshes[0].triangles])
    n = np.cross(V[T[:, 1]] - V[T[:, 0]], V[T[:, 2]] - V[T[:, 0]])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    d = np.einsum("ij,ij->i", n, V[T[:, 0]])
    u = np.linspace(0, 1, 24)
    if obj["shape"] == "cylinder":
        r, h = obj["size"]
        a, z = np.meshgrid(2 * np.pi * u, (u - 0.5) * h)
        local = np.stack([r * np.cos(a).ravel(), r * np.sin(a).ravel(), z.ravel()], axis=1)
    elif obj["shape"] == "box":
        a, b = np.meshgrid(u - 0.5, u - 0.5)
        faces = []
        for axis in range(3):
            for side in (-0.5, 0.5):
                p = np.zeros((a.size, 3))
                p[:, axis] = side
                p[:, (axis + 1) % 3], p[:, (axis + 2) % 3] = a.ravel(), b.ravel()
                faces.append(p)
        local = np.vstack(faces) * np.asarray(obj["size"])
    else:
        return "shape %s not checked" % obj["shape"]
    x, y, z, qx, qy, qz, qw = obj["pose"]
    R = np.array([[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
                  [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
                  [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)]])
    pts = local @ R.T + [x, y, z]
    out = (pts @ n.T - d).max(axis=1)
    return round(float((out <= 1e-4).mean()), 3), round(float(max(out.max(), 0.0)), 4)


class Recorder:
    """Everything the test looks at, with arrival times (time.monotonic(), s)."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.status: List[Any] = []          # (t, ControllerStatus)
        self.objects: List[Any] = []         # (t, operation, id)
        self.meshes: Dict[str, Any] = {}     # id -> last ADD CollisionObject
        self.bridge_obstacles: List[Any] = []  # (t, number of bridge_obstacles markers)
        self.contacts: List[Any] = []        # (t, contact dict) for the named objects
        self.other_contacts: List[Any] = []  # (t, contact dict) with anything else
        self.contact_msgs = 0
        self.transcripts: List[Any] = []     # (t, text)
        self.commands: List[Any] = []        # (t, enable, disable)
        self.operator: Dict[str, Any] = {}   # state -> (t, data)
        self.speech_status: List[Dict[str, Any]] = []
        rospy.Subscriber("/safe_teleop/controller_status", ControllerStatus, self._on_status)
        rospy.Subscriber("/collision_object", CollisionObject, self._on_object, queue_size=50)
        rospy.Subscriber("/safe_teleop/bridge_markers", MarkerArray, self._on_markers)
        rospy.Subscriber("/sim/contacts", String, self._on_contacts)
        rospy.Subscriber("/safe_teleop/transcript", String, self._on_transcript)
        rospy.Subscriber("/safe_teleop/obstacle_command", ObstacleCommand, self._on_command)
        rospy.Subscriber("/sim/operator", String, self._on_operator)
        rospy.Subscriber("/speech_node/status", String, self._on_speech_status)

    def _on_status(self, msg: ControllerStatus) -> None:
        with self.lock:
            self.status.append((time.monotonic(), msg))

    def _on_object(self, msg: CollisionObject) -> None:
        with self.lock:
            self.objects.append((time.monotonic(), msg.operation, msg.id))
            if msg.operation == CollisionObject.ADD:
                self.meshes[msg.id] = msg

    def _on_markers(self, msg: MarkerArray) -> None:
        n = sum(1 for m in msg.markers if m.ns == "bridge_obstacles" and m.action == m.ADD)
        with self.lock:
            self.bridge_obstacles.append((time.monotonic(), n))

    def _on_contacts(self, msg: String) -> None:
        data = json.loads(msg.data)
        with self.lock:
            self.contact_msgs += 1
            for c in data["contacts"]:
                (self.contacts if c["object"] in NAMED + TABLE else self.other_contacts).append(
                    (time.monotonic(), c))

    def _on_transcript(self, msg: String) -> None:
        with self.lock:
            self.transcripts.append((time.monotonic(), msg.data))

    def _on_command(self, msg: ObstacleCommand) -> None:
        with self.lock:
            self.commands.append((time.monotonic(), list(msg.enable), list(msg.disable)))

    def _on_operator(self, msg: String) -> None:
        data = json.loads(msg.data)
        with self.lock:
            self.operator.setdefault(data["state"], (time.monotonic(), data))

    def _on_speech_status(self, msg: String) -> None:
        with self.lock:
            self.speech_status.append(json.loads(msg.data))

    def wait(self, predicate, timeout_s: float, poll_s: float = 0.1) -> bool:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with self.lock:
                if predicate():
                    return True
            time.sleep(poll_s)
        with self.lock:
            return bool(predicate())

    def count(self) -> int:
        return self.status[-1][1].obstacle_count if self.status else -1


class E2ETest(unittest.TestCase):
    def setUp(self) -> None:
        self.rec = Recorder()
        self.ptt = rospy.Publisher("/safe_teleop/ptt", Bool, queue_size=5)
        self.audio = rospy.Publisher("/safe_teleop/audio", Int16MultiArray, queue_size=200)

    def say(self, text: str) -> None:
        """Hold push-to-talk, stream the espeak-ng wav of ``text``, release."""
        pcm = espeak_pcm16(text)
        self.ptt.publish(Bool(data=True))
        rospy.sleep(0.2)
        for k in range(0, len(pcm), CHUNK):
            self.audio.publish(Int16MultiArray(data=pcm[k:k + CHUNK]))
            rospy.sleep(0.05)
        rospy.sleep(0.2)
        self.ptt.publish(Bool(data=False))

    def say_until_command(self, text: str, check, tries: int = 2) -> None:
        """Say ``text`` until command_node publishes a command that satisfies ``check``."""
        rec = self.rec
        for _ in range(tries):
            with rec.lock:
                n = len(rec.commands)
            self.say(text)
            if rec.wait(lambda n=n: any(check(e, d) for _, e, d in rec.commands[n:]), 15.0):
                return
        with rec.lock:
            self.fail("%r never became the expected command; transcripts %s, commands %s, "
                      "speech_node status %s" % (text, rec.transcripts, rec.commands,
                                                 rec.speech_status[-4:]))

    def test_voice_to_avoidance_and_back(self) -> None:
        rec = self.rec
        t0 = time.monotonic()
        ready = rec.wait(lambda: any(s.get("event") == "ready" for s in rec.speech_status)
                         and self.audio.get_num_connections() > 0
                         and self.ptt.get_num_connections() > 0 and rec.status, 90.0)
        self.assertTrue(ready, "speech_node or the bridge never came up")
        rospy.sleep(1.0)  # subscriber connections settle
        rospy.loginfo("e2e: graph up after %.1f s", time.monotonic() - t0)

        # 1. voice commands -> obstacles in the bridge, before the operator moves; the support
        # surface is there without being named
        n = len(NAMED) + 1
        for text, name in SAY:
            self.say_until_command(text, lambda e, d, name=name: name in e)
        held = rec.wait(lambda: rec.count() >= n, 20.0)
        with rec.lock:
            self.assertTrue(held, "the bridge never held %d obstacles (count %d); collision "
                            "objects seen: %s" % (n, rec.count(), rec.objects))
            t_held = time.monotonic()
            started = rec.operator.get("started")
            self.assertTrue(started is None or started[0] > t_held - 0.5,
                            "the operator started moving before the obstacles were held "
                            "(machine too loaded for replay_delay_s?)")
            adds = {i for _, op, i in rec.objects if op == CollisionObject.ADD}
            self.assertTrue(set(NAMED) | {SUPPORT_ID} <= adds, adds)
        self.assertTrue(rec.wait(lambda: rec.bridge_obstacles and
                                 rec.bridge_obstacles[-1][1] >= n, 5.0),
                        "the bridge's markers never showed %d obstacle hulls" % n)
        rospy.loginfo("e2e: %d obstacles held %.1f s after start", n, t_held - t0)

        # 2. the operator's careless path: the robot never touches them
        done = rec.wait(lambda: "done" in rec.operator, 90.0, poll_s=0.3)
        with rec.lock:
            self.assertTrue(done, "the replayed operator never finished")
            summary = rec.operator["done"][1]
            t_start = rec.operator["started"][0]
            contained = {name: hull_containment(rec.meshes.get(name), name) for name in NAMED}
            rospy.loginfo("e2e: true object surface inside the mesher's hull (fraction, largest "
                          "distance outside m): %s", contained)
            if rec.contacts:
                t_c = rec.contacts[0][0]
                near = [(round(t - t_c, 2), round(st.min_obstacle_distance_m, 4),
                         [p for p in st.active_pairs if "obstacle" in p][:3])
                        for t, st in rec.status if abs(t - t_c) < 0.3][::5]
                self.fail("the robot touched a named obstacle or the table: %s; the bridge's "
                          "status around "
                          "it (dt, min obstacle distance, obstacle pairs): %s; hull containment "
                          "of the true objects: %s" % (rec.contacts[:3], near, contained))
            others = sorted({c["object"] for _, c in rec.other_contacts})
            self.assertGreater(rec.contact_msgs, 20, "too few /sim/contacts messages")
            during = [s for t, s in rec.status if t_start <= t <= rec.operator["done"][0]]
            self.assertGreater(len(during), 50)
            self.assertTrue(all(s.obstacle_count == n for s in during),
                            sorted({s.obstacle_count for s in during}))
            dists = [s.min_obstacle_distance_m for s in during]
            self.assertTrue(all(d == d and d < float("inf") for d in dists[len(dists) // 2:]),
                            "min_obstacle_distance_m not reported")
            self.assertGreater(min(dists), 0.0, "a link reached an obstacle (bridge's view)")
            self.assertTrue(any(s.state == ControllerStatus.RUNNING for s in during))
        rospy.loginfo("e2e: operator done, no contact with %s nor the table; bridge min "
                      "obstacle distance %.3f m; sim_node summary %s; contacts with objects "
                      "nobody named (the picked one, distractors: not obstacles, not "
                      "asserted): %s", NAMED, min(dists), summary, others or "none")

        # 3. "stop avoiding the <first named>" removes it everywhere
        first = NAMED[0]
        with rec.lock:
            n_objects = len(rec.objects)
        self.say_until_command("stop avoiding the %s" % first, lambda e, d: first in d)
        removed = rec.wait(lambda: rec.count() == n - 1, 15.0)
        with rec.lock:
            self.assertTrue(removed, "obstacle_count did not drop to %d (now %d)"
                            % (n - 1, rec.count()))
            self.assertIn((CollisionObject.REMOVE, first),
                          [(op, i) for _, op, i in rec.objects[n_objects:]])
        self.assertTrue(rec.wait(lambda: rec.bridge_obstacles[-1][1] == n - 1, 5.0),
                        "the bridge's markers still show the removed hull")
        # and it stays removed (the mesher re-sends only what it holds)
        rospy.sleep(3.0)
        with rec.lock:
            self.assertEqual(rec.count(), n - 1)
        rospy.loginfo("e2e: passed in %.1f s", time.monotonic() - t0)


if __name__ == "__main__":
    rospy.init_node("test_e2e")
    rostest.rosrun("safe_teleop", "e2e", E2ETest, sys.argv)
