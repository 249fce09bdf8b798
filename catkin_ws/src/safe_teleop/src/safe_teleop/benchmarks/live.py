"""``safe-teleop bench live``: the live bridge's control-loop period error under load.

Starts a roscore (``--port``), then for each rate the bridge (``roslaunch safe_teleop
bridge.launch description:=true``), a kinematic robot (/joint_states at 100 Hz echoing
/safe_teleop/joint_command), both arms engaged at 50 Hz, and after 2 s a burst of ``--objects``
CollisionObjects, each a convex mesh of ``--triangles`` triangles (a sphere's hull), with
set_avoidance / clear_obstacles service calls in between. The figures are the bridge's own
wake-up lateness of its control thread over its last 2500 cycles (ControllerStatus
loop_period_error_p50/p99/max_us), read 1 s after the burst, and beside them who made it late
over the burst (the node's own overruns, preempted cycles, late wake-ups, catch-up cycles, CPU
time per cycle, the host's steal: docs/controller.md, "Real time"). Needs a built catkin
workspace.

``--baseline-binary PATH`` (e.g. a copy of an older build's safe_teleop_bridge_node) runs the
same sequence with that binary before this build's, per rate, in the same run (same roscore,
same load): rows carry ``bridge: baseline`` or ``bridge: this build``.
"""

import argparse
import os
import subprocess
import tempfile
import threading
import time
from typing import Any, Dict

import numpy as np

NAME = "live"
HELP = "control-loop period error of the live bridge at 500 Hz / 1 kHz under an obstacle burst"


def _timing(before: Any, after: Any) -> Dict[str, Any]:
    """The loop's overrun counts between two ControllerStatus messages (a binary built before
    they existed publishes another message type and is not heard at all), its CPU time per
    cycle and the host's steal time over the last 2500 cycles (us, ms)."""
    counts = ("loop_overruns", "loop_preempted_cycles", "loop_late_wakeups",
              "loop_catchup_cycles", "loop_cycles")
    out: Dict[str, Any] = {k[len("loop_"):]: int(getattr(after, k) - getattr(before, k))
                           for k in counts}
    out["node_overruns"] = out.pop("overruns")
    out["cycle_cpu_p99_us"] = after.loop_cycle_cpu_p99_us
    out["cycle_cpu_max_us"] = after.loop_cycle_cpu_max_us
    out["host_steal_ms"] = after.host_steal_ms
    return out


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--rates", type=float, nargs="+", default=[500.0, 1000.0])
    parser.add_argument("--objects", type=int, default=50)
    parser.add_argument("--triangles", type=int, default=5000)
    parser.add_argument("--port", type=int, default=11391)
    parser.add_argument("--realtime-priority", type=int, default=50,
                        help="SCHED_FIFO priority of the control thread (0: off)")
    parser.add_argument("--baseline-binary", default=None,
                        help="another safe_teleop_bridge_node to measure side by side")


def _sphere_mesh(triangles: int):
    from scipy.spatial import ConvexHull

    n = triangles // 2 + 2  # a convex hull of n points on a sphere has 2n - 4 triangles
    k = np.arange(n) + 0.5
    phi, theta = np.arccos(1 - 2 * k / n), np.pi * (1 + 5 ** 0.5) * k
    pts = 0.05 * np.c_[np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi), np.cos(phi)]
    return pts, ConvexHull(pts).simplices


def run(args: argparse.Namespace) -> Dict[str, Any]:
    os.environ["ROS_MASTER_URI"] = "http://localhost:%d" % args.port
    core = subprocess.Popen(["roscore", "-p", str(args.port)], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        time.sleep(3.0)
        return _measure(args)
    finally:
        core.terminate()
        core.wait(10)


def _measure(args: argparse.Namespace) -> Dict[str, Any]:
    import rospy
    import tf2_ros
    from geometry_msgs.msg import Point, Pose, TransformStamped
    from moveit_msgs.msg import CollisionObject
    from sensor_msgs.msg import JointState
    from shape_msgs.msg import Mesh, MeshTriangle
    from std_srvs.srv import SetBool, Trigger

    from safe_teleop import controller as C
    from safe_teleop import rotations
    from safe_teleop_msgs.msg import CartesianReference, ControllerStatus

    rospy.init_node("bench_live", disable_signals=True)
    tfb = tf2_ros.StaticTransformBroadcaster()
    world = TransformStamped()
    world.header.stamp = rospy.Time.now()
    world.header.frame_id, world.child_frame_id = "world", "base_footprint"
    world.transform.rotation.w = 1.0
    tfb.sendTransform(world)
    ctl = C.make_controller()
    q0 = C.nominal_q(ctl)
    names = ctl.joint_names()[3:]
    state = {"q": dict(zip(names, q0[3:])), "status": None, "on": True}
    js_pub = rospy.Publisher("/joint_states", JointState, queue_size=5)
    rospy.Subscriber("/safe_teleop/joint_command", JointState, lambda m: state["q"].update(
        {n: v for n, v in zip(m.name, m.position) if n in state["q"]}), queue_size=5)
    rospy.Subscriber("/safe_teleop/controller_status", ControllerStatus,
                     lambda m: state.__setitem__("status", m))
    obj_pub = rospy.Publisher("/collision_object", CollisionObject, queue_size=200)
    ref_pub = {a: rospy.Publisher("/safe_teleop/%s/reference" % a, CartesianReference,
                                  queue_size=10) for a in ("left", "right")}
    poses = {}
    for arm in ("left", "right"):
        T = ctl.link_pose(q0, "hand_%s_grasping_frame" % arm)
        p = Pose()
        p.position.x, p.position.y, p.position.z = T[:3, 3]
        (p.orientation.x, p.orientation.y, p.orientation.z,
         p.orientation.w) = rotations.from_matrix(T[:3, :3])
        poses[arm] = p

    def feed():
        k = 0
        while state["on"] and not rospy.is_shutdown():
            js = JointState(name=names, position=[state["q"][n] for n in names])
            js.header.stamp = rospy.Time.now()
            js_pub.publish(js)
            if k % 2 == 0:
                for arm in ("left", "right"):
                    m = CartesianReference(arm=arm, engaged=True, pose=poses[arm])
                    m.header.frame_id = "world"
                    m.header.stamp = rospy.Time.now()
                    ref_pub[arm].publish(m)
            k += 1
            time.sleep(0.01)

    threading.Thread(target=feed, daemon=True).start()
    V, F = _sphere_mesh(args.triangles)
    mesh = Mesh(vertices=[Point(*v) for v in V],
                triangles=[MeshTriangle(vertex_indices=[int(i) for i in f]) for f in F])
    results = []
    variants = [("this build", "")]
    if args.baseline_binary:
        binary = os.path.abspath(args.baseline_binary)
        if not os.access(binary, os.X_OK):
            from safe_teleop.errors import BadInput

            raise BadInput("--baseline-binary %s is not an executable" % binary)
        # roslaunch runs "<launch_prefix> <the package's node> <args>": the wrapper drops the
        # package's node and runs the baseline with the same arguments
        wrapper = os.path.join(tempfile.mkdtemp(prefix="bench_live_"), "baseline.sh")
        with open(wrapper, "w") as f:
            f.write('#!/bin/sh\nshift\nexec "%s" "$@"\n' % binary)
        os.chmod(wrapper, 0o755)
        variants.insert(0, ("baseline", wrapper))
    runs = [(rate, label, prefix) for rate in args.rates for label, prefix in variants]
    for rate, label, prefix in runs:
        state["status"] = None
        launch = subprocess.Popen(
            ["roslaunch", "safe_teleop", "bridge.launch", "description:=true",
             "rate_hz:=%g" % rate, "output:=log",
             "realtime_priority:=%d" % args.realtime_priority, "launch_prefix:=%s" % prefix],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            deadline = time.time() + 60
            while time.time() < deadline and not (
                    state["status"] is not None and state["status"].state == 0):
                time.sleep(0.1)
            running = state["status"] is not None and state["status"].state == 0
            time.sleep(2.0)
            before = state["status"]
            t0 = time.time()
            avoid = rospy.ServiceProxy("/safe_teleop/set_avoidance", SetBool)
            clear = rospy.ServiceProxy("/safe_teleop/clear_obstacles", Trigger)
            for k in range(args.objects):
                o = CollisionObject(id="burst_%d" % k, operation=CollisionObject.ADD)
                o.header.frame_id = "world"
                o.pose.orientation.w = 1.0
                o.pose.position.x, o.pose.position.y, o.pose.position.z = 3.0 + 0.2 * k, 0, 1
                o.meshes = [mesh]
                obj_pub.publish(o)
                if k % 10 == 9:
                    avoid(True)
            peak = 0
            while time.time() - t0 < 10.0:
                peak = max(peak, state["status"].obstacle_count)
                if peak >= args.objects:
                    break
                time.sleep(0.05)
            held_s = time.time() - t0
            time.sleep(1.0)
            after = state["status"]
            clear()
            results.append({
                "rate_hz": rate, "bridge": label, "running": running, "objects_held": int(peak),
                "burst_held_s": round(held_s, 3), "state_after": int(after.state),
                "before_p50_us": before.loop_period_error_p50_us,
                "before_p99_us": before.loop_period_error_p99_us,
                "before_max_us": before.loop_period_error_max_us,
                "period_error_p50_us": after.loop_period_error_p50_us,
                "period_error_p99_us": after.loop_period_error_p99_us,
                "period_error_max_us": after.loop_period_error_max_us,
                "goal_p99_us": 200.0,
                # who made the loop late over the burst (docs/controller.md, "Real time")
                **_timing(before, after),
            })
        finally:
            launch.terminate()
            launch.wait(20)
            time.sleep(1.0)
    state["on"] = False
    return {"objects": args.objects, "triangles_each": int(len(F)),
            "realtime_priority": args.realtime_priority, "window_cycles": 2500,
            "baseline_binary": args.baseline_binary,
            "results": results}
