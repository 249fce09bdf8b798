#!/usr/bin/env python3
"""rostest: references from vr_node's replay backend are followed by the bridge on the twin.

While an arm is engaged and nothing limits it, the tracked frame (hand_<side>_grasping_frame on
/tf, from the twin's joint states) must follow the reference: small median error allowing
LATENCY_S of end-to-end delay, and the hand must really move with the operator's sweep.

"Limited" is what the bridge reports, in the last LATENCY_S: a joint of the arm in
ControllerStatus.limiting_joints (held at its position limit at the QP solution), a self pair
of the arm in limiting_pairs (its damping row tight: the approach speed capped at
eps (d - d_s) / (d_i - d_s)), or a certified command scaled down (command_scale < 1). There the
hand lags the reference by design. Velocity and acceleration limits do not count: they bound how
fast the hand follows, which is what this test measures. The recorded sweep takes the right hand
to y = -0.17 m, past the right arm's reach: arm_right_1, _4, _5 and _6 and the torso lift reach
their position limits there and the hand stops about 10 cm short. The right arm is free for
about one sample in ten, so the stream is replayed in a loop until each arm has
FREE_SAMPLES_WANTED free samples (or the deadline).

Earlier definitions, and why they were replaced:
- "a pair of the arm is in the QP" (active_pairs, closer than d_i = 0.15 m): arm_*_2_link sits
  4.4 cm from the torso lift core, so with the generated pair list it never sampled;
- "a pair closer than d_s + 1 cm" (measured here on the bridge's capsules): with the 193-pair
  list (arm_*_2 vs the core dropped on a mesh certificate) the right hand's median error was
  32 mm > 20 mm. The hand was at its joint limits (no limiting pair), which the old list's
  arm_2|core pair, tight at those postures, had hidden by chance.

The bridge's claims are cross-checked on /joint_states: a joint it reports held at a position
limit must be within 2 v_max H (+ JOINT_LIMIT_SLACK_RAD) of it, and a sample limited by a pair
only must have a self pair of that arm within d_i (on the bridge's own capsules and pair
list). Each arm keeps MIN_FREE_SAMPLES samples that are not limited; the limiting joints are
logged.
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
from safe_teleop_msgs.msg import CartesianReference, ControllerStatus

ARMS = ("left", "right")
FRAME = "hand_%s_grasping_frame"
MEDIAN_ERROR_M = 0.02     # tracking error while engaged, median over the run
MIN_TRAVEL_M = 0.05       # the hand must move at least this far with the sweep
LATENCY_S = 0.5           # allowed end-to-end delay: bridge -> twin -> /joint_states -> /tf
MIN_FREE_SAMPLES = 40     # engaged samples per arm with no limiting constraint
JOINT_LIMIT_SLACK_RAD = 0.05  # slack (rad) when checking a "held at its limit" on /joint_states
FREE_SAMPLES_WANTED = 60  # stop once each arm has this many samples with nothing limiting it


class SelfPairs:
    """The bridge's self-collision pairs (config/capsules.yaml, config/collision_pairs.yaml)
    measured at a joint state: the smallest capsule distance (m) per arm."""

    def __init__(self):
        self.ctl = C.make_controller()
        self.core = C._core()
        self.names = list(self.ctl.joint_names())
        self.d_s = float(self.ctl.params.d_safety_m)
        self.d_i = float(self.ctl.params.d_influence_m)
        self.lower = np.asarray(self.ctl.lower_limits(), dtype=float)
        self.upper = np.asarray(self.ctl.upper_limits(), dtype=float)
        # The limit row lets a joint approach at most (limit - q) / H, so a joint is "held" from
        # v_max H away from its limit (H: the rows' horizon, s); the twin reaches a command one
        # H later (the trajectory point's time_from_start), so /joint_states lags by up to
        # another v_max H.
        self.limit_reach = (2.0 * np.asarray(self.ctl.velocity_limits(), dtype=float)
                            * float(self.ctl.params.command_horizon_s) + JOINT_LIMIT_SLACK_RAD)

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
        # (receive time s, limited by a self pair only) per arm, over the last LATENCY_S
        limited_at = {arm: [] for arm in ARMS}
        limiting_joints = {arm: {} for arm in ARMS}  # joint -> statuses it limited
        far_from_limit = []  # "joint at q" the bridge said was held at a limit, and was not

        def on_status(msg):
            now = rospy.get_time()
            with lock:
                state = joints.get("msg")
                for arm in ARMS:
                    tag = "_%s_" % arm
                    joints_ = [j for j in msg.limiting_joints if tag in j]
                    by_pair = any(tag in p for p in msg.limiting_pairs if "obstacle:" not in p)
                    for j in joints_:
                        limiting_joints[arm][j] = limiting_joints[arm].get(j, 0) + 1
                        if state is not None and j in state.name and j in pairs.names:
                            q = state.position[list(state.name).index(j)]
                            i = pairs.names.index(j)
                            if min(q - pairs.lower[i], pairs.upper[i] - q) > pairs.limit_reach[i]:
                                far_from_limit.append("%s at %.3f" % (j, q))
                    if joints_ or msg.command_scale < 1.0 or by_pair:
                        limited_at[arm].append(
                            (now, by_pair and not joints_ and msg.command_scale >= 1.0))
                    while limited_at[arm] and limited_at[arm][0][0] < now - LATENCY_S:
                        limited_at[arm].pop(0)

        rospy.Subscriber("/safe_teleop/controller_status", ControllerStatus, on_status)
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
                now = rospy.get_time()
                recent_limits = {arm: [pair_only for t, pair_only in limited_at[arm]
                                       if t > now - LATENCY_S] for arm in ARMS}
            if state is None:
                continue
            closest = pairs.closest(state.name, state.position)
            for arm, ref in refs.items():
                if not ref.engaged:
                    continue
                # Where a collision row of this arm limits it, the bridge rightly does not
                # follow (the arm near the head/torso): track only where nothing limits it.
                closest_seen[arm].append(closest[arm][0])
                if recent_limits[arm]:
                    held[arm] += 1
                    if not all(recent_limits[arm]):
                        continue
                    self.assertLess(closest[arm][0], pairs.d_i,
                                    "%s limited by the bridge with no self pair within d_i "
                                    "(closest %s at %.3f m)" % (arm, closest[arm][1],
                                                                closest[arm][0]))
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
            if all(len(errors[a]) >= FREE_SAMPLES_WANTED for a in ARMS):
                break
        self.assertEqual(engaged_seen, set(ARMS), "no engaged reference with a hand pose on tf")
        self.assertEqual(far_from_limit, [], "joints reported held at a position limit while "
                         "farther than 2 v_max H + %.2f rad from it on /joint_states"
                         % JOINT_LIMIT_SLACK_RAD)
        for arm in ARMS:
            med = float(np.median(errors[arm]))
            travel = float(np.max(np.linalg.norm(np.array(positions[arm]) - positions[arm][0],
                                                 axis=1)))
            rospy.loginfo("%s: %d free-space samples (%d limited), median "
                          "error %.4f m, max %.4f m, travel %.3f m, closest self pair "
                          "min/median %.4f/%.4f m; limiting joints (statuses) %s", arm,
                          len(errors[arm]), held[arm], med, max(errors[arm]), travel,
                          min(closest_seen[arm]), float(np.median(closest_seen[arm])),
                          limiting_joints[arm])
            self.assertGreaterEqual(len(errors[arm]), MIN_FREE_SAMPLES,
                                    "%s: too few samples where nothing limits the arm" % arm)
            self.assertLess(med, MEDIAN_ERROR_M, "%s hand does not follow its reference" % arm)
            self.assertGreater(travel, MIN_TRAVEL_M, "%s hand did not move with the sweep" % arm)


if __name__ == "__main__":
    rospy.init_node("test_vr_bridge_client")
    rostest.rosrun("safe_teleop", "vr_bridge", VrBridgeTest, sys.argv)
