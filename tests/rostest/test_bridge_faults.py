#!/usr/bin/env python3
"""rostest: faults injected into the live bridge; the status says so, the robot holds.

Each fault is injected while both arms stream engaged references (the left one moving), and
the test measures the reaction time: from the injection to the first ControllerStatus (50 Hz)
in the expected state. While halted the bridge commands zero velocity. Faults: stale joint
states, a blocked arm (tracking divergence) and its recovery, NaN in the joint states, a stale
reference stream, a NaN reference, a jumped reference, a rejected obstacle (non-convex mesh,
unknown frame), an obstacle placed on the hand (deeper than max_recovery_depth_m: only motions
that do not approach), a burst of 50 obstacles (the loop keeps its rate), a QP that the solver
cannot solve (an obstacle of absurd but finite size makes the level-1 problem non-finite:
HALT_QP_FAILURE, zero velocity, resumes when it is removed), and the node killed and restarted
by roslaunch (respawn) while the left hand is held at d_s from a wall: the restarted node
recovers the obstacle set from /safe_teleop/get_collision_objects (served here, as the mesher
does) before it moves, starts from the measured state, and no commanded point comes closer
to the wall than d_s - 1 mm (distances of the commanded points computed here with the pybind
controller on the same wall).
"""

import json
import os
import sys
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import Point, Pose
from moveit_msgs.msg import CollisionObject
from sensor_msgs.msg import JointState
from shape_msgs.msg import Mesh, MeshTriangle, SolidPrimitive

from safe_teleop import controller as C
from safe_teleop_msgs.msg import CartesianReference, ControllerStatus
from safe_teleop_msgs.srv import GetCollisionObjects, GetCollisionObjectsResponse

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from bridge_robot import EchoRobot, publish_world_base  # noqa: E402
from bridge_robot import pose_msg as _pose  # noqa: E402

LEFT = ["arm_left_%d_joint" % i for i in range(1, 8)]
S = ControllerStatus
D_SAFETY = 0.03  # config/bridge.yaml controller/d_safety_m (m)
LEAD = 0.1       # config/bridge.yaml node/trajectory_lead_s (s)
DT = 0.002       # 1 / node/rate_hz (s)


def _box_vertices(center, size):
    """The 8 corners (m, world) of an axis-aligned box, and its hull's triangles."""
    from scipy.spatial import ConvexHull

    h = 0.5 * np.asarray(size, float)
    V = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * h + center
    return V, ConvexHull(V).simplices



class BridgeFaultsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_bridge_faults")
        cls.tf_broadcaster = publish_world_base()
        cls.ctl = C.make_controller()
        cls.q = C.nominal_q(cls.ctl)
        cls.names = cls.ctl.joint_names()
        cls.statuses = []
        cls.commands = []
        cls.positions = []  # (t, q, qdot) of /safe_teleop/joint_command
        cls.command_count = 0
        cls.lock = threading.Lock()
        rospy.Subscriber("/safe_teleop/controller_status", ControllerStatus, cls._on_status)
        rospy.Subscriber("/safe_teleop/joint_command", JointState, cls._on_command)
        cls.obj_pub = rospy.Publisher("/collision_object", CollisionObject, queue_size=100)
        cls.held = {}  # id -> the ADD message: what a mesher would return after a restart
        cls.ref_pub = {arm: rospy.Publisher("/safe_teleop/%s/reference" % arm,
                                            CartesianReference, queue_size=10)
                       for arm in ("left", "right")}
        cls.robot = EchoRobot(cls.names, cls.q)
        cls.reactions = {}
        # reference streamer (50 Hz): the left hand circles 4 cm around its start, right holds
        cls.stream_on = True
        cls.left_override = None
        cls.T0 = {arm: cls.ctl.link_pose(cls.q, "hand_%s_grasping_frame" % arm)
                  for arm in ("left", "right")}
        cls.stream_thread = threading.Thread(target=cls._stream, daemon=True)
        cls.stream_thread.start()

    @classmethod
    def _on_status(cls, msg):
        with cls.lock:
            cls.statuses.append((time.time(), msg))

    @classmethod
    def _on_command(cls, msg):
        with cls.lock:
            cls.commands.append((time.time(), np.array(msg.velocity)))
            cls.positions.append((time.time(), np.array(msg.position), np.array(msg.velocity)))
            cls.command_count += 1
            del cls.commands[:-2000]
            del cls.positions[:-2000]

    @classmethod
    def _stream(cls):
        t0 = time.time()
        while not rospy.is_shutdown():
            if cls.stream_on:
                t = time.time() - t0
                for arm in ("left", "right"):
                    T = cls.T0[arm].copy()
                    if arm == "left":
                        T[:3, 3] += 0.04 * np.array([0.0, np.cos(t) - 1.0, np.sin(t)])
                    msg = CartesianReference(arm=arm, engaged=True)
                    msg.header.frame_id = "world"
                    msg.header.stamp = rospy.Time.now()
                    msg.pose = _pose(T)
                    if arm == "left" and cls.left_override is not None:
                        msg.pose = cls.left_override
                    cls.ref_pub[arm].publish(msg)
            time.sleep(0.02)

    def _last(self):
        with self.lock:
            return self.statuses[-1][1] if self.statuses else None

    def _wait_state(self, state, since, timeout, what, message=None):
        deadline = time.time() + timeout
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                hits = [t for t, m in self.statuses if t >= since and m.state == state and
                        (message is None or message in m.message)]
            if hits:
                return hits[0] - since
            time.sleep(0.01)
        self.fail("timed out waiting for %s (last status: %s)" % (what, self._last()))

    def _zero_velocity_since(self, t, until=None):
        with self.lock:
            cmds = [v for tc, v in self.commands if tc >= t and (until is None or tc <= until)]
        self.assertGreater(len(cmds), 10)
        return all(np.all(v == 0.0) for v in cmds)

    def _running(self, what):
        return self._wait_state(S.RUNNING, time.time(), 20.0, what)

    def test_faults(self):
        self._wait_state(S.RUNNING, 0.0, 60.0, "RUNNING with the reference stream")
        time.sleep(1.0)

        # 1. stale joint states
        t = time.time()
        self.robot.pause(True)
        self.reactions["stale_joint_states"] = self._wait_state(
            S.HALT_STALE_JOINT_STATE, t, 5.0, "HALT_STALE_JOINT_STATE")
        time.sleep(0.3)
        self.assertTrue(self._zero_velocity_since(time.time() - 0.2))
        t = time.time()
        self.robot.pause(False)
        self.reactions["joint_states_back"] = self._wait_state(S.RUNNING, t, 5.0, "resume")

        # 2. the left arm pushed away and held (a person, an obstacle): divergence, hold, resume
        time.sleep(0.5)
        t = time.time()
        self.robot.block(LEFT)  # the left arm is pushed 0.6 rad away and held there
        self.robot.push(LEFT[3], 0.6)
        self.reactions["arm_blocked_diverged"] = self._wait_state(
            S.HALT_TRACKING_DIVERGED, t, 15.0, "HALT_TRACKING_DIVERGED")
        halted = t + self.reactions["arm_blocked_diverged"]
        time.sleep(0.3)
        # held (zero velocity) from the halt until the earliest resume (divergence_resume_s);
        # a still-blocked arm then retries and halts again (docs/controller.md)
        self.assertTrue(self._zero_velocity_since(halted + 0.03, halted + 0.2))
        t = time.time()
        self.robot.block([])  # released: it goes to the hold point (the blocked pose)
        self.reactions["arm_released_resumed"] = self._wait_state(S.RUNNING, t, 5.0, "resume")

        # 3. NaN in the joint states: dropped; the stream is stale for the bridge
        time.sleep(0.5)
        t = time.time()
        self.robot.nan(LEFT[3])
        self.reactions["nan_joint_state"] = self._wait_state(
            S.HALT_STALE_JOINT_STATE, t, 5.0, "NaN joint state -> stale")
        self.robot.nan(None)
        self._running("resume after NaN joint states")

        # 4. a stale reference stream
        time.sleep(0.5)
        t = time.time()
        type(self).stream_on = False
        self.reactions["stale_reference"] = self._wait_state(
            S.HALT_STALE_REFERENCE, t, 5.0, "HALT_STALE_REFERENCE")
        time.sleep(0.2)
        self.assertTrue(self._zero_velocity_since(time.time() - 0.1))
        type(self).stream_on = True
        self._running("resume after a stale reference")

        # 5. a NaN reference and a jumped one: dropped, reported, the arm holds
        nan_pose = Pose()
        nan_pose.position.x = float("nan")
        nan_pose.orientation.w = 1.0
        t = time.time()
        type(self).left_override = nan_pose
        self.reactions["nan_reference"] = self._wait_state(
            S.RUNNING, t, 5.0, "NaN reference reported", message="not finite")
        type(self).left_override = None
        time.sleep(1.2)
        far = self.T0["left"].copy()
        far[:3, 3] += [0.6, 0.0, 0.0]
        t = time.time()
        type(self).left_override = _pose(far)
        self.reactions["jumped_reference"] = self._wait_state(
            S.RUNNING, t, 5.0, "jump reported", message="jumped")
        type(self).left_override = None
        time.sleep(1.2)

        # 6. rejected obstacles: reported with their ids, the rest of the set is kept
        good = CollisionObject(id="good_box", operation=CollisionObject.ADD)
        good.header.frame_id = "world"
        good.pose.orientation.w = 1.0
        good.primitives = [SolidPrimitive(type=SolidPrimitive.BOX, dimensions=[0.1, 0.1, 0.1])]
        gp = Pose()
        gp.position.x, gp.position.y, gp.position.z = self.T0["right"][:3, 3] + [0.4, -0.2, 0]
        gp.orientation.w = 1.0
        good.primitive_poses = [gp]
        self._publish(good)
        bad = CollisionObject(id="concave", operation=CollisionObject.ADD)
        bad.header.frame_id = "world"
        bad.pose.orientation.w = 1.0
        bad.meshes = [Mesh(vertices=[Point(0, 0, 0)] * 4,
                           triangles=[MeshTriangle(vertex_indices=[0, 1, 9])] * 4)]
        lost = CollisionObject(id="lost_frame", operation=CollisionObject.ADD)
        lost.header.frame_id = "no_such_frame"
        lost.pose.orientation.w = 1.0
        lost.primitives = good.primitives
        t = time.time()
        self.obj_pub.publish(bad)
        self.obj_pub.publish(lost)
        deadline = time.time() + 5.0
        while time.time() < deadline:
            s = self._last()
            ids = {r.split(":")[0] for r in s.rejected_obstacles}
            if {"concave", "lost_frame"} <= ids and s.obstacle_count == 1:
                break
            time.sleep(0.02)
        self.reactions["rejected_obstacle_reported"] = time.time() - t
        s = self._last()
        self.assertLessEqual({"concave", "lost_frame"},
                             {r.split(":")[0] for r in s.rejected_obstacles}, s)
        self.assertEqual(s.obstacle_count, 1)
        self.assertIn(s.state, (S.RUNNING, S.HALT_BAD_INPUT))
        time.sleep(1.1)  # past the 1 s bad-input window

        # 7. a burst of 50 obstacles (away from the robot): the loop keeps running at rate
        with self.lock:
            n0 = self.command_count
        s0 = self._last()  # the loop's counters before the burst
        t = time.time()
        for k in range(50):
            o = CollisionObject(id="burst_%d" % k, operation=CollisionObject.ADD)
            o.header.frame_id = "world"
            o.pose.orientation.w = 1.0
            o.primitives = [SolidPrimitive(type=SolidPrimitive.SPHERE, dimensions=[0.05])]
            op = Pose()
            op.position.x, op.position.y, op.position.z = 3.0 + 0.2 * k, 0.0, 1.0
            op.orientation.w = 1.0
            o.primitive_poses = [op]
            self._publish(o)
        deadline = time.time() + 10.0
        while time.time() < deadline and self._last().obstacle_count < 51:
            time.sleep(0.02)
        self.reactions["burst_50_held"] = time.time() - t
        self.assertEqual(self._last().obstacle_count, 51)
        time.sleep(0.5)
        with self.lock:
            halted = [m for tm, m in self.statuses if tm >= t and
                      m.state == S.HALT_STALE_JOINT_STATE]
        self.assertEqual(halted, [], "the burst starved /joint_states")
        with self.lock:
            rate = (self.command_count - n0) / (time.time() - t)
        self.reactions["burst_command_rate_hz"] = rate  # as received by this (Python) test
        s = self._last()  # the control thread's own wake-up lateness, last 5 s (the burst)
        self._burst_timing(s0, s, time.time() - t)

        # 8. an obstacle placed on the hand, deeper than max_recovery_depth_m: the bridge keeps
        #    running and allows only motions that do not approach (it used to freeze)
        onhand = CollisionObject(id="on_hand", operation=CollisionObject.ADD)
        onhand.header.frame_id = "world"
        onhand.pose.orientation.w = 1.0
        onhand.primitives = [SolidPrimitive(type=SolidPrimitive.BOX, dimensions=[0.5, 0.5, 0.5])]
        hp = Pose()
        TL = self.ctl.link_pose(self.q, "hand_left_grasping_frame")
        hp.position.x, hp.position.y, hp.position.z = TL[:3, 3]
        hp.orientation.w = 1.0
        onhand.primitive_poses = [hp]
        held_before = self._last().obstacle_count
        t = time.time()
        self._publish(onhand)
        self.reactions["obstacle_on_hand_reported"] = self._wait_state(
            S.RUNNING, t, 5.0, "deep obstacle reported", message="deeper than max_recovery")
        t_deep = time.time()
        time.sleep(1.0)
        with self.lock:
            d = [m.min_obstacle_distance_m for tm, m in self.statuses
                 if tm >= t_deep and m.obstacle_count == held_before + 1]
        self.assertGreater(len(d), 20)
        self.assertLess(d[0], -0.1)
        self.assertGreaterEqual(min(np.diff(d)), -2e-3, "a link approached the deep obstacle")
        self._publish(CollisionObject(id="on_hand", operation=CollisionObject.REMOVE))
        self._running("running after the obstacle was removed")

        self._qp_failure()
        self._kill_and_restart()

        s = self._last()
        self.reactions["loop_period_error_p99_us"] = s.loop_period_error_p99_us
        self.reactions["loop_period_error_max_us"] = s.loop_period_error_max_us
        print("REACTIONS " + json.dumps({k: round(v, 3) for k, v in self.reactions.items()}))

    def _burst_timing(self, s0, s, elapsed_s):
        """The loop under the burst: what the node did, apart from what the host did.

        Asserted (since session 4): the node's own overruns during the burst are 0 (cycles
        longer than the period that used more CPU time than the period or blocked), the
        control thread's CPU time per cycle is p99 < half the period over the last 2500 cycles,
        and the loop ran (at least half its cycles). Printed beside it, not asserted: the
        wall-clock wake-up lateness p99/max (asserted < 2 ms until session 3; it also counts
        the host pausing this VM: 20-40 ms pauses, each followed by ~15 catch-up cycles),
        the late wake-ups, catch-up cycles and preempted cycles, and the host's steal time.
        docs/controller.md, "Real time", states the rule.
        """
        period_us = DT * 1e6
        burst = {
            "loop_period_error_p99_us": s.loop_period_error_p99_us,  # the old figure
            "loop_period_error_max_us": s.loop_period_error_max_us,
            "node_overruns": s.loop_overruns - s0.loop_overruns,
            "preempted_cycles": s.loop_preempted_cycles - s0.loop_preempted_cycles,
            "late_wakeups": s.loop_late_wakeups - s0.loop_late_wakeups,
            "catchup_cycles": s.loop_catchup_cycles - s0.loop_catchup_cycles,
            "cycles": s.loop_cycles - s0.loop_cycles,
            "cycle_cpu_p99_us": s.loop_cycle_cpu_p99_us,
            "cycle_cpu_max_us": s.loop_cycle_cpu_max_us,
            "host_steal_ms": s.host_steal_ms,  # over the last 2500 cycles' time (5 s)
        }
        for key, value in burst.items():
            self.reactions["burst_" + key] = value
        print("BURST TIMING " + json.dumps({k: round(v, 3) for k, v in burst.items()}))
        self.assertEqual(burst["node_overruns"], 0,
                         "the node's own cycles overran the period under the burst: %s" % burst)
        self.assertLess(s.loop_cycle_cpu_p99_us, 0.5 * period_us, burst)
        self.assertGreater(burst["cycles"], 0.5 * elapsed_s / DT, burst)

    def _publish(self, obj):
        """Publishes a CollisionObject and keeps the set a mesher would hold."""
        if obj.operation == CollisionObject.ADD:
            type(self).held[obj.id] = obj
        elif obj.operation == CollisionObject.REMOVE:
            type(self).held.pop(obj.id, None)
        self.obj_pub.publish(obj)

    def _qp_failure(self):
        """9. An obstacle 1e200 m across around the left hand: finite, convex, accepted, but its
        distances overflow (-inf), the level-1 QP is not finite and the solver refuses it:
        HALT_QP_FAILURE with zero velocity and a constant commanded point; removed: RUNNING."""
        time.sleep(1.1)  # past the bad-input window of the step before
        TL = self.ctl.link_pose(self.q, "hand_left_grasping_frame")
        c = TL[:3, 3]
        huge = CollisionObject(id="huge", operation=CollisionObject.ADD)
        huge.header.frame_id = "world"
        huge.pose.orientation.w = 1.0
        s = 1e200
        V = [c + [s, 0, 0], c + [-s, s, 0], c + [-s, -s, 0], c + [0, 0, s]]
        huge.meshes = [Mesh(vertices=[Point(*v) for v in V],
                            triangles=[MeshTriangle(vertex_indices=t) for t in
                                       ([0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2])])]
        t = time.time()
        self.obj_pub.publish(huge)  # not kept for the restart
        self.reactions["qp_failure_halted"] = self._wait_state(
            S.HALT_QP_FAILURE, t, 5.0, "HALT_QP_FAILURE")
        halted = t + self.reactions["qp_failure_halted"]
        self.assertIn("level 1 QP", self._last().message)
        time.sleep(0.5)
        with self.lock:
            held = [(q, v) for tc, q, v in self.positions if tc >= halted + 0.03]
        self.assertGreater(len(held), 50)
        self.assertTrue(all(np.all(v == 0.0) for _, v in held), "moved during a QP failure")
        spread = max(float(np.max(np.abs(q - held[0][0]))) for q, _ in held)
        self.assertLess(spread, 1e-9, "the commanded point moved during a QP failure")
        t = time.time()
        self.obj_pub.publish(CollisionObject(id="huge", operation=CollisionObject.REMOVE))
        self.reactions["qp_failure_resumed"] = self._wait_state(
            S.RUNNING, t, 5.0, "RUNNING after the unsolvable obstacle was removed")

    def _kill_and_restart(self):
        """10. The node killed (rosnode kill) and restarted by roslaunch (respawn) while the
        left hand is pushed against a wall and held at d_s by the constraints."""
        # the left hand stops circling and is driven 12 cm forward, into a wall 5 cm ahead
        type(self).left_override = _pose(self.T0["left"])
        time.sleep(1.0)
        pos = self.robot.positions()
        q = self.q.copy()
        for i, n in enumerate(self.names):
            if n in pos:
                q[i] = pos[n]
        TL = self.ctl.link_pose(q, "hand_left_grasping_frame")[:3, 3]
        size = (0.1, 0.3, 0.3)
        lo, hi = 0.0, 0.5  # bisection on the wall's x offset: distance 5 cm from the robot at q
        for _ in range(30):
            x = 0.5 * (lo + hi)
            d = self._distance(q, _box_vertices(TL + [x, 0, 0], size))
            lo, hi = (x, hi) if d < 0.05 else (lo, x)
        center = TL + [hi, 0, 0]
        wall_mesh = _box_vertices(center, size)
        wall = CollisionObject(id="wall", operation=CollisionObject.ADD)
        wall.header.frame_id = "world"
        wall.pose.orientation.w = 1.0
        wall.primitives = [SolidPrimitive(type=SolidPrimitive.BOX, dimensions=list(size))]
        wp = Pose()
        wp.position.x, wp.position.y, wp.position.z = center
        wp.orientation.w = 1.0
        wall.primitive_poses = [wp]
        self._publish(wall)
        into = self.T0["left"].copy()
        into[:3, 3] += [0.12, 0.0, 0.0]
        type(self).left_override = _pose(into)
        time.sleep(2.0)
        with self.lock:
            before = [m for tm, m in self.statuses if tm > time.time() - 0.5]
            count_before = before[-1].obstacle_count
            pushed = [(q, v) for tc, q, v in self.positions if tc > time.time() - 0.5]
        self.assertEqual(count_before, len(self.held))
        d_before = min(self._distance(self._commanded(q, v), wall_mesh) for q, v in pushed[::25])
        self.assertGreater(d_before, D_SAFETY - 1e-3, "pushed through the wall before the kill")
        self.assertLess(d_before, 0.045, "the hand did not reach the wall")
        # the mesher's service, as a restarted node finds it
        srv = rospy.Service("/safe_teleop/get_collision_objects", GetCollisionObjects,
                            lambda _req: GetCollisionObjectsResponse(
                                objects=list(type(self).held.values())))
        import rosnode

        t = time.time()
        rosnode.kill_nodes(["/safe_teleop_bridge"])
        deadline = time.time() + 5.0
        while time.time() < deadline:  # the stream stops
            with self.lock:
                last_cmd = self.positions[-1][0]
            if time.time() - last_cmd > 0.2:
                break
            time.sleep(0.02)
        self.reactions["killed_commands_stopped"] = last_cmd - t
        self.reactions["restart_waiting"] = self._wait_state(
            S.WAITING_FOR_STATE, t, 20.0, "the restarted node's first status")
        self.reactions["restart_running"] = self._wait_state(
            S.RUNNING, t + self.reactions["restart_waiting"], 20.0, "RUNNING after the restart") + \
            self.reactions["restart_waiting"]
        restarted = t + self.reactions["restart_running"]
        time.sleep(1.5)
        srv.shutdown()
        with self.lock:
            after = [m for tm, m in self.statuses if tm >= restarted]
            first_status = [m for tm, m in self.statuses if tm >= t + 0.5]
            cmds = [(tc, q, v) for tc, q, v in self.positions if tc >= t + 0.5]
        self.assertEqual(after[0].obstacle_count, count_before, "obstacles not recovered")
        self.assertTrue(all(m.state != S.RUNNING or m.obstacle_count == count_before
                            for m in first_status), "ran before the obstacles were recovered")
        self.assertGreater(len(cmds), 100)
        # it starts from the measured state: the first command is one step from where it stood
        q_stood = pushed[-1][0]
        jump = float(np.max(np.abs(cmds[0][1][3:] - q_stood[3:])))
        self.reactions["restart_first_command_jump_rad"] = jump
        self.assertLess(jump, 0.01)
        d_after = [self._distance(self._commanded(q, v), wall_mesh) for _, q, v in cmds[::10]]
        self.reactions["restart_min_commanded_distance_m"] = min(d_after)
        self.reactions["before_kill_min_commanded_distance_m"] = d_before
        self.assertGreater(min(d_after), D_SAFETY - 1e-3, "a commanded point entered d_s")
        self.assertGreater(min(d_after), d_before - 2e-3, "moved toward the wall after the restart")
        type(self).left_override = None

    @staticmethod
    def _commanded(q, qdot):
        """The published trajectory point q + qdot * lead from /safe_teleop/joint_command
        (which carries q after this cycle's step: q_before + qdot * dt)."""
        return q + qdot * (LEAD - DT)

    def _distance(self, q, mesh):
        """Smallest capsule distance (m) of the robot at q to one convex mesh (the pybind core)."""
        V, F = mesh
        self.ctl.clear_obstacles()
        self.ctl.set_obstacle("probe", np.asarray(V, float), np.asarray(F))
        d = self.ctl.step(np.asarray(q, float), DT).min_obstacle_distance_m
        self.ctl.clear_obstacles()
        return d


if __name__ == "__main__":
    rostest.rosrun("safe_teleop", "bridge_faults", BridgeFaultsTest, sys.argv)
