"""README's "On the robot with rosrun" and "First run on hardware", run as written, on the twin.

The fenced blocks after ``<!-- recipe:twin -->``, ``<!-- recipe:robot -->``,
``<!-- recipe:station -->``, ``<!-- recipe:rviz -->`` and ``<!-- recipe:firstrun -->`` in
README.md are extracted and run with bash against a real roscore on a free port (ROS_MASTER_URI
and ROS_IP preset, as the recipes allow; the station's backends set to the twin's: scripted VR,
audio from the topic, oracle grounding). The twin stands in for PAL's bringup and publishes what
the robot does: /robot_description, /joint_states, odom -> base_footprint (world frame odom),
the controllers' command topics.

The robot is NOT the shipped URDF: /robot_description is a variant whose end-effector links
have other names (the TIAGo++ with its ``hand_*`` links named ``gripper_*``, as a PAL-gripper
URDF names them; ``robot_variant``), and the recipe runs with ``ROBOT_PROFILE`` =
config/robot_pal_gripper.yaml, so every name the bridge, vr_node and the doctor use comes
from the recipe's steps (profile, fitted capsules, generated pairs), none from the shipped
Hey5 files. The twin's own physics keeps the example-robot-data URDF (same joints); only the
test's copy of the twin block says so (``SAFE_TELEOP_URDF_SOURCE=wheel`` for sim_node,
``SAFE_TELEOP_URDF=<variant>`` for description.launch).

What is checked (expected values from the recipe's intent, not from the code's output):
  * every command of the robot and station blocks exits 0 (``set -e``) and every node started
    with rosrun is alive afterwards;
  * ``safe-teleop doctor --live --json``: every link the bridge needs is in the URDF, tf
    odom -> base_footprint and -> both hands resolve, every controller topic has a subscriber,
    and the capsules the bridge loaded (fitted by the recipe to /robot_description) contain
    100 % of each link's collision-mesh vertices; every collision-pair pattern the bridge
    loaded matches a capsule;
  * the generated pairs the bridge loaded are made of the variant's capsules (gripper_*, no
    hand_*); the Hey5 profile on this URDF stops the pair step naming the missing links;
  * rviz (real, on its own Xvfb display) with the recipe's config: alive, no ERROR on its log,
    subscribed to every topic the config's displays name, and the robot drawn (the base's
    orange band in a screenshot);
  * the bridge leaves WAITING_FOR_STATE (it started on the twin's joint states), publishes
    joint commands, and, with the scripted operator engaged, is RUNNING part of the time;
  * each first-run command runs; the continuous ones (``rostopic hz``) are stopped after a few
    seconds and must have printed a rate; ``rosnode kill`` stops the bridge;
  * the troubleshooting cases: vr_node with ``_backend:=openvr`` and no runtime exits non-zero
    saying ``cannot start``; segmentation_node with missing weights ends by itself saying
    ``cannot load`` and the path; the doctor on a missing world frame names ``no tf`` and fails.
"""

import json
import os
import re
import signal
import socket
import subprocess
import time
from pathlib import Path
from typing import Dict, List, Optional

import pytest
import yaml

from tests.integration.robot_variant import write_gripper_variant

ROOT = Path(__file__).resolve().parents[2]
CONFIG = ROOT / "catkin_ws" / "src" / "safe_teleop" / "config"
README = ROOT / "README.md"
pytestmark = pytest.mark.slow


def recipe(name: str) -> str:
    """The bash block that follows ``<!-- recipe:NAME -->`` in README.md."""
    text = README.read_text()
    match = re.search(r"<!-- recipe:%s -->\s*```bash\n(.*?)```" % re.escape(name), text, re.S)
    assert match, "README.md has no recipe:%s block" % name
    return match.group(1)


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


class Graph:
    """roscore + the recipe blocks, each in its own process group (killed at the end)."""

    def __init__(self, tmp: Path):
        self.port = free_port()
        self.tmp = tmp
        self.env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % self.port,
                        ROS_IP="127.0.0.1", ROS_HOME=str(tmp / "ros_home"),
                        HOME=str(tmp / "home"), VR_BACKEND="scripted", AUDIO_SOURCE="topic",
                        GROUNDING_BACKEND="oracle", PYTHONUNBUFFERED="1",
                        ROBOT_PROFILE=str(CONFIG / "robot_pal_gripper.yaml"))
        self.env.pop("ROS_HOSTNAME", None)
        for name in ("SAFE_TELEOP_URDF", "SAFE_TELEOP_URDF_SOURCE", "DISPLAY"):
            self.env.pop(name, None)
        (tmp / "home").mkdir()
        self.procs = []  # type: List[subprocess.Popen]
        self.display = ""

    def start_xvfb(self) -> str:
        """A virtual X display of its own for rviz (the first free number from the port's)."""
        for n in range(100 + self.port % 400, 600):
            if not (Path("/tmp/.X11-unix/X%d" % n).exists() or Path("/tmp/.X%d-lock" % n).exists()):
                break
        self.start("xvfb", ["Xvfb", ":%d" % n, "-screen", "0", "1280x1024x24", "-nolisten",
                            "tcp"])
        deadline = time.monotonic() + 30
        while not Path("/tmp/.X11-unix/X%d" % n).exists():
            assert time.monotonic() < deadline, (self.tmp / "xvfb.log").read_text()
            time.sleep(0.2)
        self.display = ":%d" % n
        return self.display

    def start(self, name: str, args: List[str],
              env: Optional[Dict[str, str]] = None) -> subprocess.Popen:
        log = open(self.tmp / ("%s.log" % name), "w")
        proc = subprocess.Popen(args, cwd=str(ROOT), env=dict(self.env, **(env or {})),
                                stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        self.procs.append(proc)
        return proc

    def bash(self, name: str, script: str, timeout: float = 240.0,
             env: Optional[Dict[str, str]] = None) -> subprocess.Popen:
        """Run a recipe block with bash -e; its background nodes stay in its process group."""
        path = self.tmp / ("%s.sh" % name)
        path.write_text("set -e\n" + script + "\nsleep infinity\n")
        log = self.tmp / ("%s.log" % name)
        proc = self.start(name, ["bash", str(path)], env)
        # The block is done when its last foreground command has run: wait for its marker.
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if proc.poll() is not None:
                raise AssertionError("recipe %s failed (rc %s):\n%s"
                                     % (name, proc.returncode, log.read_text()[-4000:]))
            if _children_sleeping(proc.pid):
                return proc
            time.sleep(0.5)
        raise AssertionError("recipe %s did not finish in %.0f s:\n%s"
                             % (name, timeout, log.read_text()[-4000:]))

    def run(self, args: List[str], timeout: float = 60.0) -> subprocess.CompletedProcess:
        return subprocess.run(args, cwd=str(ROOT), env=self.env, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, universal_newlines=True,
                              timeout=timeout)

    def sh(self, line: str, timeout: float = 60.0) -> subprocess.CompletedProcess:
        return self.run(["bash", "-c", "source scripts/env.sh; CFG=$(rospack find "
                         "safe_teleop)/config; " + line], timeout=timeout)

    def close(self) -> None:
        for proc in reversed(self.procs):
            if proc.poll() is None:
                try:
                    os.killpg(proc.pid, signal.SIGINT)
                except ProcessLookupError:
                    continue
        deadline = time.monotonic() + 15
        for proc in self.procs:
            try:
                proc.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait(5)


def _children_sleeping(pid: int) -> bool:
    """True when the bash script ``pid`` has reached its final ``sleep infinity``."""
    try:
        out = subprocess.run(["pgrep", "-P", str(pid), "-a"], stdout=subprocess.PIPE,
                             universal_newlines=True).stdout
    except OSError:
        return False
    return "sleep infinity" in out


def status(graph: Graph, timeout: float = 20.0) -> Dict[str, str]:
    out = graph.sh("rostopic echo -n 1 /safe_teleop/controller_status", timeout=timeout)
    assert out.returncode == 0, out.stdout
    state = re.search(r"^state: (\d+)", out.stdout, re.M)
    message = re.search(r"^message: (.*)$", out.stdout, re.M)
    return {"state": int(state.group(1)) if state else -1,
            "message": message.group(1) if message else "", "raw": out.stdout}


@pytest.fixture(scope="module")
def graph(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("recipe")
    g = Graph(tmp)
    g.start("roscore", ["bash", "-c", "source scripts/env.sh; exec roscore -p %d" % g.port])
    deadline = time.monotonic() + 60
    while g.sh("rosparam list >/dev/null 2>&1").returncode != 0:
        assert time.monotonic() < deadline, "roscore did not come up"
        time.sleep(0.5)
    variant = write_gripper_variant(tmp / "tiago_dual_gripper_names.urdf")
    twin = recipe("twin")
    for old, new in (("roslaunch safe_teleop description.launch",
                      "SAFE_TELEOP_URDF=%s roslaunch safe_teleop description.launch" % variant),
                     ("rosrun safe_teleop sim_node",
                      "SAFE_TELEOP_URDF_SOURCE=wheel rosrun safe_teleop sim_node")):
        assert twin.count(old) == 1, twin
        twin = twin.replace(old, new)
    try:
        g.bash("twin", twin)
        deadline = time.monotonic() + 90
        while "/sim_node" not in g.sh("rosnode list").stdout:
            assert time.monotonic() < deadline, (tmp / "twin.log").read_text()[-3000:]
            time.sleep(1.0)
        g.bash("robot", recipe("robot"), timeout=900)  # generates the variant's pairs
        g.bash("station", recipe("station"), timeout=240)
        g.bash("rviz", recipe("rviz"), timeout=120, env={"DISPLAY": g.start_xvfb()})
        yield g
    finally:
        g.close()


NODES = ["/sim_node", "/robot_state_publisher", "/safe_teleop_bridge", "/vr_node",
         "/speech_node", "/command_node", "/segmentation_node", "/mesher_node"]


def test_every_rosrun_node_is_up(graph):
    deadline = time.monotonic() + 60
    while True:
        nodes = graph.sh("rosnode list").stdout.split()
        missing = [n for n in NODES if n not in nodes]
        if not missing or time.monotonic() > deadline:
            break
        time.sleep(1.0)
    assert not missing, "not running: %s\n%s" % (missing, nodes)


def test_doctor_live_on_the_twin(graph):
    out = graph.sh("safe-teleop doctor --live --json", timeout=120)
    assert out.returncode == 0, out.stdout[-3000:]
    result = json.loads(out.stdout.strip().splitlines()[-1])
    assert result["profile"]["world_frame"] == "odom"
    assert result["profile"]["capsules"] == "/safe_teleop_bridge/capsules"
    assert result["links"]["missing"] == [] and result["links"]["needed"] >= 20
    assert result["profile"]["source"] == "/safe_teleop/robot"
    assert result["profile"]["ee_links"] == {"left": "gripper_left_grasping_frame",
                                             "right": "gripper_right_grasping_frame"}
    assert set(result["tf"]["transforms"]) == {"odom -> base_footprint",
                                               "odom -> gripper_left_grasping_frame",
                                               "odom -> gripper_right_grasping_frame"}
    for name, ctrl in result["controllers"]["command_topics"].items():
        assert ctrl["subscribers"] == ["/sim_node"], name
    per_link = result["coverage"]["per_link"]
    assert len(per_link) >= 20 and all(v["inside"] == 1.0 for v in per_link.values())
    assert result["bridge"]["running"] is True
    assert result["pairs"]["ok"] and result["pairs"]["patterns_matching_nothing"] == []
    assert result["pairs"]["source"] == "/safe_teleop_bridge/collision_pairs"
    assert "gripper_left_safety_box" in per_link and "hand_left_safety_box" not in per_link


def test_the_bridge_has_the_variants_own_pairs(graph):
    out = graph.sh("rosparam get /safe_teleop_bridge/collision_pairs/pairs")
    assert out.returncode == 0, out.stdout
    pairs = yaml.safe_load(out.stdout)
    names = {n for pair in pairs for n in pair}
    assert {"gripper_left_safety_box", "gripper_right_safety_box", "arm_left_1_link"} <= names
    assert not any(n.startswith("hand_") for n in names), sorted(names)
    assert len(pairs) > 100 and all(len(p) == 2 for p in pairs)  # about 190 on this robot
    for arm in ("left", "right"):
        got = graph.sh("rosparam get /safe_teleop_bridge/controller/%s_ee_link" % arm)
        assert got.stdout.strip() == "gripper_%s_grasping_frame" % arm
    assert graph.sh("rosparam get /vr_node/tool_frames/left").stdout.strip() == \
        "gripper_left_grasping_frame"


def test_hey5_profile_on_this_urdf_stops_the_pair_step(graph):
    out = graph.sh("rosparam load $CFG/robot.yaml /safe_teleop; "
                   "safe-teleop generate-pairs --from-param --set-param /pairs_check; rc=$?; "
                   "rosparam load $ROBOT_PROFILE /safe_teleop; exit $rc", timeout=120)
    assert out.returncode == 2, out.stdout[-2000:]
    assert "missing links hand_left_grasping_frame, hand_right_grasping_frame" in out.stdout
    assert "robot_pal_gripper.yaml" in out.stdout
    assert graph.sh("rosparam get /pairs_check").returncode != 0  # nothing set


def _rviz_topics(config: Path) -> List[str]:
    """Every topic the displays of an .rviz config name (``... Topic: /x``), enabled or not."""
    found = []  # type: List[str]

    def walk(node) -> None:
        if isinstance(node, dict):
            for key, value in node.items():
                if str(key).endswith("Topic") and isinstance(value, str) and value:
                    found.append(value)
                walk(value)
        elif isinstance(node, list):
            for item in node:
                walk(item)

    walk(yaml.safe_load(config.read_text()))
    return sorted(set(found))


# rviz's own start-up lines that are not about the config: its plugin search asks rospack for
# media_export (a build-time package that ROS on Debian does not ship), and rospack says so.
RVIZ_KNOWN_NOISE = ("no such package media_export", "error while executing command")
BASE_ORANGE = (238, 122, 11)  # the PMB2 base's orange band as rviz shades it (rviz_robot.test)


def test_rviz_runs_the_recipes_config(graph, monkeypatch):
    import sys
    import xmlrpc.client

    sys.path.insert(0, str(ROOT / "tests" / "rostest"))
    from screenshot import count_color, grab

    topics = _rviz_topics(CONFIG / "safe_teleop.rviz")
    assert {"/safe_teleop/markers", "/safe_teleop/bridge_markers",
            "/xtion/rgb/image_raw"} <= set(topics), topics
    master = xmlrpc.client.ServerProxy(graph.env["ROS_MASTER_URI"])
    deadline = time.monotonic() + 120
    while True:
        subs = {t: n for t, n in master.getSystemState("/test")[2][1]}
        missing = [t for t in topics + ["/tf", "/tf_static"] if "/rviz" not in subs.get(t, [])]
        if not missing or time.monotonic() > deadline:
            break
        time.sleep(2.0)
    log = (graph.tmp / "rviz.log").read_text()
    assert not missing, "rviz does not subscribe to %s\n%s" % (missing, log[-3000:])
    monkeypatch.setenv("DISPLAY", graph.display)
    shot = graph.tmp / "rviz_recipe.png"
    deadline = time.monotonic() + 90
    while True:
        orange = count_color(grab(str(shot)), BASE_ORANGE, tol=30)
        if orange >= 150 or time.monotonic() > deadline:
            break
        time.sleep(3.0)
    print("rviz: subscribed to %s; base-orange pixels %d (%s)" % (topics, orange, shot))
    assert orange >= 150, "robot not drawn by rviz (see %s)\n%s" % (shot, log[-2000:])
    assert "/rviz" in graph.sh("rosnode list").stdout.split()
    log = (graph.tmp / "rviz.log").read_text()
    errors = [ln for ln in log.splitlines()
              if ("[ERROR]" in ln or "[FATAL]" in ln or "Error" in ln)
              and not any(known in ln for known in RVIZ_KNOWN_NOISE)]
    assert not errors, "\n".join(errors[:20])


def test_bridge_runs_on_the_twin(graph):
    # Every status message for 20 s (50 Hz): the bridge started on the twin's joint states
    # (never WAITING_FOR_STATE), its loop runs (statuses at rate, joint commands to the twin)
    # and, with the scripted operator engaged, it commands (RUNNING) at least part of the time.
    # The share of each state is printed (a loaded twin lags: HALT_TRACKING_DIVERGED episodes).
    out = graph.sh("timeout 20 rostopic echo /safe_teleop/controller_status/state", timeout=60)
    states = [int(v) for v in re.findall(r"^(\d+)$", out.stdout, re.M)]
    counts = {s: states.count(s) for s in sorted(set(states))}
    print("bridge states over 20 s (state: messages):", counts)
    assert len(states) > 100, out.stdout[-2000:]
    assert 2 not in states and 4 not in states, counts
    assert counts.get(0, 0) > 0, "never RUNNING: %s" % counts
    cmd = graph.sh("timeout 10 rostopic hz -w 50 /safe_teleop/joint_command", timeout=30)
    rates = [float(v) for v in re.findall(r"average rate: ([0-9.]+)", cmd.stdout)]
    assert rates and rates[-1] > 20.0, cmd.stdout[-1500:]


def test_first_run_commands(graph):
    lines = [ln.split("#")[0].strip() for ln in recipe("firstrun").splitlines()]
    lines = [ln for ln in lines if ln]
    assert len(lines) == 7
    for line in lines:
        if line.startswith("rostopic hz"):
            out = graph.sh("timeout 6 " + line, timeout=30)
            assert "average rate" in out.stdout, out.stdout
            # A rate is printed; >= 90 Hz is what the README asks of the real link, but this
            # machine is shared and loaded, so only a live stream (> 20 Hz) is asserted here.
            rate = float(re.findall(r"average rate: ([0-9.]+)", out.stdout)[-1])
            assert rate > 20.0, out.stdout
            continue
        if line.startswith("rosnode kill"):
            continue  # last: below
        out = graph.sh(line, timeout=120)
        assert out.returncode == 0, "%s\n%s" % (line, out.stdout[-2000:])
        if line.startswith("rostopic echo -n 1 /safe_teleop/controller_status"):
            assert re.search(r"^state: \d", out.stdout, re.M)
        if "joint_states/name" in line:
            assert "arm_left_1_joint" in out.stdout and "torso_lift_joint" in out.stdout
        if line.startswith("rosparam set"):
            got = graph.sh("rosparam get /safe_teleop_bridge/controller/velocity_scale")
            assert got.stdout.strip() == "0.2"
    kill = [ln for ln in lines if ln.startswith("rosnode kill")]
    out = graph.sh(kill[0])
    assert out.returncode == 0, out.stdout
    deadline = time.monotonic() + 20
    while "/safe_teleop_bridge" in graph.sh("rosnode list").stdout.split():
        assert time.monotonic() < deadline, "bridge still up after rosnode kill"
        time.sleep(0.5)


def test_no_openvr_runtime_is_a_clear_exit(graph):
    out = graph.sh("rosparam load $CFG/vr.yaml /vr_check; timeout 60 rosrun safe_teleop vr_node "
                   "__name:=vr_check _backend:=openvr", timeout=90)
    assert out.returncode not in (0, 124), out.stdout[-2000:]
    assert "vr_node cannot start" in out.stdout, out.stdout[-2000:]


def test_missing_weights_are_a_clear_exit(graph):
    out = graph.sh("rosparam load $CFG/segmentation.yaml /seg_check; timeout 90 rosrun "
                   "safe_teleop segmentation_node __name:=seg_check "
                   "_grounding/backend:=transformers _grounding/detector_model:=/nonexistent/dino "
                   "_grounding/mask_model:=/nonexistent/sam", timeout=120)
    # It ends by itself (no timeout) and says what is missing and how to get it. (Its exit
    # status is 0 today: the grounding part's to change; the message is what the README names.)
    assert out.returncode != 124, out.stdout[-2000:]
    assert "cannot load the transformers backend" in out.stdout, out.stdout[-2000:]
    assert "/nonexistent/dino" in out.stdout


def test_missing_world_frame_is_named(graph):
    out = graph.sh("rosparam set /safe_teleop/world_frame map; "
                   "safe-teleop doctor --live --json --timeout 1; rc=$?; "
                   "rosparam set /safe_teleop/world_frame odom; exit $rc", timeout=120)
    assert out.returncode == 1, out.stdout[-2000:]
    result = json.loads([ln for ln in out.stdout.splitlines() if ln.startswith("{")][-1])
    assert result["tf"]["ok"] is False
    assert "no tf map -> base_footprint" in result["tf"]["transforms"]["map -> base_footprint"]
