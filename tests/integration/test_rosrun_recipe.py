"""README's "On the robot with rosrun" and "First run on hardware", run as written, on the twin.

The fenced blocks after ``<!-- recipe:twin -->``, ``<!-- recipe:robot -->``,
``<!-- recipe:station -->`` and ``<!-- recipe:firstrun -->`` in README.md are extracted and run
with bash against a real roscore on a free port (ROS_MASTER_URI and ROS_IP preset, as the
recipes allow; the station's backends set to the twin's: scripted VR, audio from the topic,
oracle grounding). The twin stands in for PAL's bringup and publishes what the robot does:
/robot_description, /joint_states, odom -> base_footprint (world frame odom), the controllers'
command topics.

What is checked (expected values from the recipe's intent, not from the code's output):
  * every command of the robot and station blocks exits 0 (``set -e``) and every node started
    with rosrun is alive afterwards;
  * ``safe-teleop doctor --live --json``: every link the bridge needs is in the URDF, tf
    odom -> base_footprint and -> both hands resolve, every controller topic has a subscriber,
    and the capsules the bridge loaded (fitted by the recipe to /robot_description) contain
    100 % of each link's collision-mesh vertices; every collision-pair pattern the bridge
    loaded matches a capsule;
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
from typing import Dict, List

import pytest

ROOT = Path(__file__).resolve().parents[2]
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
                        GROUNDING_BACKEND="oracle", PYTHONUNBUFFERED="1")
        self.env.pop("ROS_HOSTNAME", None)
        (tmp / "home").mkdir()
        self.procs = []  # type: List[subprocess.Popen]

    def start(self, name: str, args: List[str]) -> subprocess.Popen:
        log = open(self.tmp / ("%s.log" % name), "w")
        proc = subprocess.Popen(args, cwd=str(ROOT), env=self.env, stdout=log,
                                stderr=subprocess.STDOUT, start_new_session=True)
        self.procs.append(proc)
        return proc

    def bash(self, name: str, script: str, timeout: float = 240.0) -> subprocess.CompletedProcess:
        """Run a recipe block with bash -e; its background nodes stay in its process group."""
        path = self.tmp / ("%s.sh" % name)
        path.write_text("set -e\n" + script + "\nsleep infinity\n")
        log = self.tmp / ("%s.log" % name)
        proc = self.start(name, ["bash", str(path)])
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
    try:
        g.bash("twin", recipe("twin"))
        deadline = time.monotonic() + 90
        while "/sim_node" not in g.sh("rosnode list").stdout:
            assert time.monotonic() < deadline, (tmp / "twin.log").read_text()[-3000:]
            time.sleep(1.0)
        g.bash("robot", recipe("robot"), timeout=300)
        g.bash("station", recipe("station"), timeout=240)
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
    assert set(result["tf"]["transforms"]) == {"odom -> base_footprint",
                                               "odom -> hand_left_grasping_frame",
                                               "odom -> hand_right_grasping_frame"}
    for name, ctrl in result["controllers"]["command_topics"].items():
        assert ctrl["subscribers"] == ["/sim_node"], name
    per_link = result["coverage"]["per_link"]
    assert len(per_link) >= 20 and all(v["inside"] == 1.0 for v in per_link.values())
    assert result["bridge"]["running"] is True
    assert result["pairs"]["ok"] and result["pairs"]["patterns_matching_nothing"] == []
    assert result["pairs"]["source"] == "/safe_teleop_bridge/collision_pairs"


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
