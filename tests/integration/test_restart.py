"""Node restarts on a live graph (real roscore, twin, bridge, mesher): is any obstacle lost?

The graph: roscore on a free port, sim.launch (the twin: /joint_states, /tf), bridge.launch,
mesher.launch, each its own roslaunch process so it can be killed (SIGKILL: a crash) and
started again. One obstacle ("crate", a 10 cm box away from the robot) goes in as a segmented
cloud in the world frame, through the real mesher, into the bridge.

What is checked:
  * killing and restarting the bridge: the new bridge gets the obstacle back (it asks the
    mesher's /safe_teleop/get_collision_objects at start, and the mesher re-sends);
  * killing and restarting the mesher: the bridge keeps its set;
  * a restarted mesher holds what it held before (its set is kept on the parameter server,
    ~held): "stop avoiding" an object meshed before the restart removes it from the bridge, and
    a bridge restarted after the mesher recovers every obstacle.

The helpers (free port, JSON-lines probe of the graph, cloud publisher) are also used by
test_two_machines.py.
"""

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional

import pytest

from tests.integration.netns import stop_group

SCENE = (Path(__file__).resolve().parents[2] / "catkin_ws" / "src" / "safe_teleop" / "scenes"
         / "pick_place_000.yaml")
CRATE_CENTRE_M = (1.3, 0.0, 1.0)   # world frame: in front of the robot, beyond its reach
CRATE_EDGE_M = 0.10

# A rospy node that writes what the graph does as JSON lines (wall time t, s) to argv[1].
PROBE = r'''
import json, sys, threading, time
import rospy
from moveit_msgs.msg import CollisionObject
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from safe_teleop_msgs.msg import CartesianReference, ControllerStatus
out = open(sys.argv[1], "a", buffering=1)
lock = threading.Lock()
last = {}
def emit(kind, min_dt=0.0, **fields):
    now = time.time()
    with lock:
        if now - last.get(kind, 0.0) < min_dt:
            return
        last[kind] = now
        fields.update(k=kind, t=now)
        out.write(json.dumps(fields) + "\n")
rospy.init_node("graph_probe", anonymous=True, disable_signals=True)
rospy.Subscriber("/safe_teleop/controller_status", ControllerStatus, lambda m: emit(
    "status", state=m.state, count=m.obstacle_count, message=m.message,
    min_obs=m.min_obstacle_distance_m if m.min_obstacle_distance_m < 1e300 else None))
rospy.Subscriber("/safe_teleop/joint_command", JointState, lambda m: emit(
    "joint", 0.02, pos=list(m.position), vel=max([abs(v) for v in m.velocity] or [0.0])),
    queue_size=1)
rospy.Subscriber("/safe_teleop/left/reference", CartesianReference, lambda m: emit(
    "ref", 0.05, x=m.pose.position.x, y=m.pose.position.y, z=m.pose.position.z,
    engaged=m.engaged, age=time.time() - m.header.stamp.to_sec()), queue_size=1)
rospy.Subscriber("/collision_object", CollisionObject, lambda m: emit(
    "co", op=m.operation, id=m.id), queue_size=50)
rospy.Subscriber("/safe_teleop/mesher_status", String, lambda m: emit(
    "mesher", **json.loads(m.data)))
from rosgraph_msgs.msg import Log
rospy.Subscriber("/rosout", Log, lambda m: emit("log", node=m.name, msg=m.msg)
                 if "bridge" in m.name or "mesher" in m.name else None, queue_size=100)
emit("probe_up")
while not rospy.is_shutdown():
    time.sleep(0.2)
'''

# Publishes one SegmentedObjectArray: a box cloud (argv: id, cx, cy, cz, edge), world frame.
PUB_CLOUD = r'''
import sys, time
import numpy as np
import rospy
from safe_teleop.ros_codecs.pointcloud2 import xyz_to_cloud
from safe_teleop_msgs.msg import SegmentedObject, SegmentedObjectArray
oid, cx, cy, cz, edge = sys.argv[1], *map(float, sys.argv[2:6])
g = np.linspace(-edge / 2, edge / 2, 21)
a, b = [v.ravel() for v in np.meshgrid(g, g)]
faces = []
for axis in range(3):
    for side in (-edge / 2, edge / 2):
        p = np.zeros((a.size, 3)); p[:, axis] = side
        p[:, (axis + 1) % 3], p[:, (axis + 2) % 3] = a, b
        faces.append(p)
pts = np.vstack(faces) + [cx, cy, cz]
rospy.init_node("cloud_pub", anonymous=True)
pub = rospy.Publisher("/safe_teleop/segmented_objects", SegmentedObjectArray, queue_size=1,
                      latch=True)
deadline = time.time() + 20
while pub.get_num_connections() == 0 and time.time() < deadline:
    time.sleep(0.1)
msg = SegmentedObjectArray()
msg.header.frame_id = "world"
msg.header.stamp = rospy.Time.now()
msg.objects = [SegmentedObject(header=msg.header, id=oid, phrase=oid, score=1.0,
                               cloud=xyz_to_cloud(pts, msg.header))]
pub.publish(msg)
time.sleep(1.5)
print("published", oid, len(pts), "points", pub.get_num_connections(), "subscribers")
'''

# Calls /safe_teleop/get_collision_objects once and prints the ids as JSON.
GET_OBJECTS = r'''
import json, time, rospy
from safe_teleop_msgs.srv import GetCollisionObjects
deadline = time.time() + 30  # a crashed server stays registered until its successor registers
while True:
    try:
        rospy.wait_for_service("/safe_teleop/get_collision_objects", timeout=5)
        res = rospy.ServiceProxy("/safe_teleop/get_collision_objects", GetCollisionObjects)()
        break
    except (rospy.ROSException, rospy.ServiceException, OSError):
        if time.time() > deadline:
            raise
        time.sleep(0.5)
print(json.dumps(sorted(o.id for o in res.objects)))
'''

# Publishes an ObstacleCommand disabling argv[1] (as command_node would).
DISABLE = r'''
import sys, time, rospy
from safe_teleop_msgs.msg import ObstacleCommand
rospy.init_node("disable_pub", anonymous=True)
pub = rospy.Publisher("/safe_teleop/obstacle_command", ObstacleCommand, queue_size=1, latch=True)
deadline = time.time() + 15
while pub.get_num_connections() == 0 and time.time() < deadline:
    time.sleep(0.1)
pub.publish(ObstacleCommand(transcript="stop avoiding the " + sys.argv[1], disable=[sys.argv[1]]))
time.sleep(1.0)
'''


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def write_scripts(directory: Path) -> Dict[str, Path]:
    """The helper scripts above as files in ``directory``."""
    out = {}
    for name, text in (("probe", PROBE), ("pub_cloud", PUB_CLOUD),
                       ("get_objects", GET_OBJECTS), ("disable", DISABLE)):
        path = directory / ("%s.py" % name)
        path.write_text(text)
        out[name] = path
    return out


class Events:
    """The probe's JSON lines, read incrementally from its file."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.items: List[Dict[str, Any]] = []
        self._offset = 0

    def refresh(self) -> List[Dict[str, Any]]:
        if self.path.exists():
            with open(self.path) as f:
                f.seek(self._offset)
                chunk = f.read()
            end = chunk.rfind("\n") + 1
            self._offset += len(chunk[:end].encode())
            self.items.extend(json.loads(line) for line in chunk[:end].splitlines() if line)
        return self.items

    def of(self, kind: str, since: float = 0.0) -> List[Dict[str, Any]]:
        return [e for e in self.refresh() if e["k"] == kind and e["t"] >= since]

    def wait(self, predicate: Callable[[], Any], timeout_s: float, poll_s: float = 0.2) -> Any:
        deadline = time.time() + timeout_s
        while time.time() < deadline:
            value = predicate()
            if value:
                return value
            time.sleep(poll_s)
        return predicate()

    def last_status(self, since: float = 0.0) -> Optional[Dict[str, Any]]:
        st = self.of("status", since)
        return st[-1] if st else None


class LocalGraph:
    """Processes on one machine against one roscore on a free port."""

    def __init__(self, directory: Path) -> None:
        self.dir = directory
        self.port = free_port()
        self.env = dict(os.environ)
        self.env.update({"ROS_MASTER_URI": "http://127.0.0.1:%d" % self.port,
                         "ROS_IP": "127.0.0.1", "ROS_LOG_DIR": str(directory / "ros_log")})
        self.env.pop("ROS_HOSTNAME", None)
        self.procs: Dict[str, subprocess.Popen] = {}
        self.scripts = write_scripts(directory)
        self.events = Events(directory / "probe.jsonl")

    def start(self, name: str, cmd: List[str]) -> subprocess.Popen:
        log = open(self.dir / ("%s.log" % name), "a")
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=self.env,
                                start_new_session=True)
        self.procs[name] = proc
        return proc

    def node_pid(self, node: str) -> int:
        """Process id of a running ROS node, asked over XML-RPC (its getPid)."""
        import xmlrpc.client

        import rosgraph

        master = rosgraph.Master("/restart_test", master_uri=self.env["ROS_MASTER_URI"])
        code, _, pid = xmlrpc.client.ServerProxy(master.lookupNode(node)).getPid(
            "/restart_test")
        assert code == 1, "getPid of %s failed" % node
        return int(pid)

    def kill(self, name: str, node: str) -> None:
        """A crash: SIGKILL the node (roslaunch runs each node in its own session, so killing
        the launch's group alone would leave it running), then its roslaunch."""
        pid = self.node_pid(node)
        os.kill(pid, signal.SIGKILL)
        deadline = time.time() + 10
        while time.time() < deadline and os.path.exists("/proc/%d" % pid):
            if open("/proc/%d/stat" % pid).read().split()[2] == "Z":
                break  # a zombie until roslaunch reaps it: dead
            time.sleep(0.05)
        stop_group(self.procs.pop(name), signal.SIGKILL)

    def run(self, script: str, *args: str, timeout_s: float = 40.0) -> str:
        res = subprocess.run([sys.executable, str(self.scripts[script])] + list(args),
                             env=self.env, capture_output=True, text=True, timeout=timeout_s)
        assert res.returncode == 0, "%s failed: %s" % (script, res.stderr[-2000:])
        return res.stdout.strip()

    def wait_param(self, name: str, timeout_s: float) -> None:
        deadline = time.time() + timeout_s
        while time.time() < deadline:
            res = subprocess.run(["rosparam", "get", name], env=self.env, capture_output=True,
                                 timeout=20)
            if res.returncode == 0:
                return
            time.sleep(0.5)
        raise TimeoutError("parameter %s never appeared" % name)

    def log(self, name: str) -> str:
        path = self.dir / ("%s.log" % name)
        return path.read_text(errors="replace") if path.exists() else ""

    def close(self) -> None:
        for name in reversed(list(self.procs)):
            stop_group(self.procs.pop(name))


def bridge_running(events: Events, since: float = 0.0) -> bool:
    """The bridge publishes status and has its joint state (not WAITING / STALE_JOINT_STATE)."""
    return any(s["state"] not in (2, 4) for s in events.of("status", since))


def roslaunch(*args: str) -> List[str]:
    return ["roslaunch", "--wait", "safe_teleop"] + list(args)


# The mesher's held set is what these tests count: the support-surface node that mesher.launch
# also starts adds its own obstacle every 2 s, so it is left out here (it has its own tests).
MESHER_LAUNCH = ("mesher.launch", "support_surface:=false")


@pytest.fixture(scope="module")
def graph(tmp_path_factory):
    g = LocalGraph(tmp_path_factory.mktemp("restart"))
    try:
        g.start("roscore", ["roscore", "-p", str(g.port)])
        g.start("sim", roslaunch("sim.launch", "scene:=%s" % SCENE, "camera_rate_hz:=2.0"))
        g.wait_param("/robot_description", 60.0)  # the bridge needs it at start
        g.start("bridge", roslaunch("bridge.launch"))
        g.start("mesher", roslaunch(*MESHER_LAUNCH))
        g.start("probe", [sys.executable, str(g.scripts["probe"]), str(g.events.path)])
        up = g.events.wait(lambda: bridge_running(g.events), 90.0)
        assert up, "the bridge did not come up:\n%s" % g.log("bridge")[-3000:]
        assert json.loads(g.run("get_objects")) == []  # the mesher is up, holding nothing
        g.run("pub_cloud", "crate", *[str(v) for v in CRATE_CENTRE_M], str(CRATE_EDGE_M))
        held = g.events.wait(lambda: (g.events.last_status() or {}).get("count") == 1, 20.0)
        assert held, ("the bridge never held the crate; mesher: %s\n%s"
                      % (g.events.of("mesher"), g.log("mesher")[-2000:]))
        yield g
    finally:
        g.close()


NODES = {"bridge": "/safe_teleop_bridge", "mesher": "/mesher_node"}


def restart(g: LocalGraph, name: str, launch: str) -> float:
    """Kill ``name``'s node (SIGKILL) and start it again; returns the restart time (wall, s)."""
    g.kill(name, NODES[name])
    time.sleep(1.0)
    t = time.time()
    g.start(name, roslaunch(*((launch,) if launch != "mesher.launch" else MESHER_LAUNCH)))
    return t


@pytest.mark.slow
def test_bridge_restart_recovers_the_obstacle(graph):
    assert json.loads(graph.run("get_objects")) == ["crate"]
    t = restart(graph, "bridge", "bridge.launch")
    back = graph.events.wait(lambda: [s for s in graph.events.of("status", t)
                                      if s["count"] == 1 and s["state"] not in (2, 4)], 40.0)
    assert back, "restarted bridge lost the obstacle: %s" % graph.events.last_status(t)
    asked = graph.events.wait(lambda: [e for e in graph.events.of("log", t)
                                       if "recovered 1 obstacles" in e["msg"]], 10.0)
    assert asked, "restarted bridge did not recover from the mesher: %s" % [
        e["msg"] for e in graph.events.of("log", t)]


@pytest.mark.slow
def test_mesher_restart_bridge_keeps_its_set(graph):
    t = restart(graph, "mesher", "mesher.launch")
    graph.run("get_objects")  # waits for the new mesher's service
    time.sleep(3.0)           # longer than the mesher's re-send period (2 s)
    st = graph.events.of("status", t)
    assert st and all(s["count"] == 1 for s in st), sorted({s["count"] for s in st})


@pytest.mark.slow
def test_disable_after_mesher_restart_removes_it_from_the_bridge(graph):
    # depends on the previous test: the mesher has been restarted, the bridge holds the crate
    t = time.time()
    graph.run("disable", "crate")
    gone = graph.events.wait(lambda: (graph.events.last_status(t) or {}).get("count") == 0, 5.0)
    assert gone, "bridge still avoids the crate; mesher said %s" % [
        e.get("event") for e in graph.events.of("mesher", t)]


@pytest.mark.slow
def test_mesher_then_bridge_restart_loses_no_obstacle(graph):
    t = time.time()
    before = graph.events.last_status()["count"]
    graph.run("pub_cloud", "bin", "1.3", "0.5", "1.0", str(CRATE_EDGE_M))
    assert graph.events.wait(lambda: (graph.events.last_status(t) or {}).get("count")
                             == before + 1, 20.0), "the bridge never held the bin"
    restart(graph, "mesher", "mesher.launch")
    held = json.loads(graph.run("get_objects"))
    t = restart(graph, "bridge", "bridge.launch")
    graph.events.wait(lambda: bridge_running(graph.events, t), 40.0)
    time.sleep(3.0)  # longer than the mesher's re-send period (2 s)
    last = graph.events.last_status(t)
    assert "bin" in held, "restarted mesher holds %s" % held
    assert last is not None and last["count"] == before + 1, "restarted bridge holds %s" % last
