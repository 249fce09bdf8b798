#!/usr/bin/env python3
"""rostest: references from vr_node's replay backend are followed by the bridge on the twin.

While an arm is engaged and no collision constraint on it is active, the tracked frame
(hand_<side>_grasping_frame on /tf, from the twin's joint states) must follow the reference:
small median error allowing LATENCY_S of end-to-end delay, and the hand must really move with
the operator's sweep.
"""

import sys
import threading
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros

from safe_teleop_msgs.msg import CartesianReference, ControllerStatus

ARMS = ("left", "right")
FRAME = "hand_%s_grasping_frame"
MEDIAN_ERROR_M = 0.02     # tracking error while engaged, median over the run
MIN_TRAVEL_M = 0.05       # the hand must move at least this far with the sweep
LATENCY_S = 0.5           # allowed end-to-end delay: bridge -> twin -> /joint_states -> /tf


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
        status = {}

        def on_status(msg):
            with lock:
                status["active_pairs"] = list(msg.active_pairs)

        rospy.Subscriber("/safe_teleop/controller_status", ControllerStatus, on_status)
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        errors = {arm: [] for arm in ARMS}
        positions = {arm: [] for arm in ARMS}
        deadline = rospy.Time.now() + rospy.Duration(100.0)
        rate = rospy.Rate(20)
        engaged_seen = set()
        held = {arm: 0 for arm in ARMS}
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            rate.sleep()
            with lock:
                refs = dict(latest)
                recent = {arm: [p for _, p in history[arm]] for arm in ARMS}
                active = list(status.get("active_pairs", []))
            for arm, ref in refs.items():
                if not ref.engaged:
                    continue
                # Where a collision constraint on this arm is active, the bridge rightly does
                # not follow (self-collision with the head/torso): track only in free space.
                if any(("_%s_" % arm) in pair for pair in active):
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
            rospy.loginfo("%s: %d free-space samples (%d held by a constraint), median error "
                          "%.4f m, max %.4f m, travel %.3f m", arm, len(errors[arm]), held[arm],
                          med, max(errors[arm]), travel)
            self.assertLess(med, MEDIAN_ERROR_M, "%s hand does not follow its reference" % arm)
            self.assertGreater(travel, MIN_TRAVEL_M, "%s hand did not move with the sweep" % arm)


if __name__ == "__main__":
    rospy.init_node("test_vr_bridge_client")
    rostest.rosrun("safe_teleop", "vr_bridge", VrBridgeTest, sys.argv)
