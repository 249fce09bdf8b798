#!/usr/bin/env python3
"""rostest: references from vr_node's replay backend are followed by the bridge on the twin.

While an arm is engaged and no self-collision pair of that arm is tight, the tracked frame
(hand_<side>_grasping_frame on /tf, from the twin's joint states) must follow the reference:
small median error allowing LATENCY_S of end-to-end delay, and the hand must really move with
the operator's sweep.

"Tight" is a pair closer than d_s + TIGHT_MARGIN_M, measured here on the bridge's own capsules
and pair list (the same config files bridge.launch loads) at the measured joint state. It used
to be "a pair of the arm is in the QP" (ControllerStatus.active_pairs: closer than d_i =
0.15 m). With the generated pair list, arm_*_2_link sits 4.4 cm from the torso lift core it is
mounted beside, so that pair is always in the QP and the old criterion never sampled; a row
that far from d_s only caps the approach speed (eps (d - d_s) / H), it does not hold the hand.
"""

import sys
import threading
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import JointState

from safe_teleop import controller as C
from safe_teleop_msgs.msg import CartesianReference

ARMS = ("left", "right")
FRAME = "hand_%s_grasping_frame"
MEDIAN_ERROR_M = 0.02     # tracking error while engaged, median over the run
MIN_TRAVEL_M = 0.05       # the hand must move at least this far with the sweep
LATENCY_S = 0.5           # allowed end-to-end delay: bridge -> twin -> /joint_states -> /tf
TIGHT_MARGIN_M = 0.01     # a self pair closer than d_s + this holds its arm (m)


class SelfPairs:
    """The bridge's self-collision pairs (config/capsules.yaml, config/collision_pairs.yaml)
    measured at a joint state: the smallest capsule distance (m) per arm."""

    def __init__(self):
        self.ctl = C.make_controller()
        self.core = C._core()
        self.names = list(self.ctl.joint_names())
        self.d_s = float(self.ctl.params.d_safety_m)

    def closest(self, names, positions):
        q = C.nominal_q(self.ctl).copy()
        for name, value in zip(names, positions):
            if name in self.names:
                q[self.names.index(name)] = value
        caps = {c["name"]: c for c in self.ctl.capsules_at(q)}
        out = {arm: (np.inf, "") for arm in ARMS}
        for a, b in self.ctl.self_pairs():
            A, B = caps[a], caps[b]
            d = self.core.capsule_capsule_distance(A["a"], A["b"], A["radius"], B["a"], B["b"],
                                                   B["radius"])["distance"]
            for arm in ARMS:
                if ("_%s_" % arm) in a + "|" + b and d < out[arm][0]:
                    out[arm] = (d, "%s|%s" % (a, b))
        return out


class VrBridgeTest(unittest.TestCase):
    def test_hands_follow_references(self):
        lock = threading.Lock()
        latest = {}

        history = {arm: [] for arm in ARMS}  # (receive time s, reference position)

        def on_ref(msg):
            now = rospy.get_time()
            with lock:
                latest[msg.arm] = msg
                hist = history[msg.arm]
                hist.append((now, np.array([msg.pose.position.x, msg.pose.position.y,
                                            msg.pose.position.z])))
                while hist and hist[0][0] < now - LATENCY_S:
                    hist.pop(0)

        for arm in ARMS:
            rospy.Subscriber("/safe_teleop/%s/reference" % arm, CartesianReference, on_ref)
        pairs = SelfPairs()
        joints = {}

        def on_joints(msg):
            with lock:
                joints["msg"] = msg

        rospy.Subscriber("/joint_states", JointState, on_joints)
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        errors = {arm: [] for arm in ARMS}
        positions = {arm: [] for arm in ARMS}
        deadline = rospy.Time.now() + rospy.Duration(100.0)
        rate = rospy.Rate(20)
        engaged_seen = set()
        held = {arm: 0 for arm in ARMS}
        closest_seen = {arm: [] for arm in ARMS}  # closest self pair per sample (m)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            rate.sleep()
            with lock:
                refs = dict(latest)
                recent = {arm: [p for _, p in history[arm]] for arm in ARMS}
                state = joints.get("msg")
            if state is None:
                continue
            closest = pairs.closest(state.name, state.position)
            for arm, ref in refs.items():
                if not ref.engaged:
                    continue
                # Where a self-collision pair of this arm is tight, the bridge rightly does not
                # follow (the hand against the head/torso): track only away from d_s.
                closest_seen[arm].append(closest[arm][0])
                if closest[arm][0] < pairs.d_s + TIGHT_MARGIN_M:
                    held[arm] += 1
                    continue
                try:
                    t = buf.lookup_transform("world", FRAME % arm, rospy.Time(0))
                except tf2_ros.TransformException:
                    continue
                engaged_seen.add(arm)
                hand = np.array([t.transform.translation.x, t.transform.translation.y,
                                 t.transform.translation.z])
                # distance to the closest reference of the last LATENCY_S seconds
                if not recent[arm]:
                    continue
                errors[arm].append(float(min(np.linalg.norm(hand - p) for p in recent[arm])))
                positions[arm].append(hand)
            if all(len(errors[a]) > 100 for a in ARMS):
                break
        self.assertEqual(engaged_seen, set(ARMS), "no engaged reference with a hand pose on tf")
        for arm in ARMS:
            med = float(np.median(errors[arm]))
            travel = float(np.max(np.linalg.norm(np.array(positions[arm]) - positions[arm][0],
                                                 axis=1)))
            rospy.loginfo("%s: %d free-space samples (%d held by a tight self pair), median "
                          "error %.4f m, max %.4f m, travel %.3f m, closest self pair "
                          "min/median %.4f/%.4f m", arm, len(errors[arm]), held[arm], med,
                          max(errors[arm]), travel, min(closest_seen[arm]),
                          float(np.median(closest_seen[arm])))
            self.assertLess(med, MEDIAN_ERROR_M, "%s hand does not follow its reference" % arm)
            self.assertGreater(travel, MIN_TRAVEL_M, "%s hand did not move with the sweep" % arm)


if __name__ == "__main__":
    rospy.init_node("test_vr_bridge_client")
    rostest.rosrun("safe_teleop", "vr_bridge", VrBridgeTest, sys.argv)
