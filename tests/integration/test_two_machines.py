"""Two machines, as on the real robot: the operator's workstation and the robot's computer.

Network namespaces joined by a veth pair (tests/integration/netns.py), the ROS master on the
robot. Robot side: roscore, sim.launch (the twin: sim_node, robot_description,
robot_state_publisher), bridge.launch, and a probe that records what the bridge does.
Station side: vr.launch backend:=scripted (vr_node: the synthetic operator's
CartesianReferences, from the station) and mesher.launch (one obstacle, a crate cloud in the
world frame, meshed on the station, sent to the bridge on the robot).

Asserted: the references cross and the robot moves; with the link cut the bridge stops the
robot within its watchdog time (ControllerStatus HALT_STALE_REFERENCE, zero joint velocity,
joint commands no longer change); with the link back it runs again, the obstacle set intact.
"""

import json
import time
from typing import Any, Dict, List

import pytest

from tests.integration import netns
from tests.integration.test_restart import (
    CRATE_CENTRE_M,
    CRATE_EDGE_M,
    SCENE,
    Events,
    bridge_running,
    write_scripts,
)

pytestmark = [pytest.mark.skipif(netns.available() is not None, reason=str(netns.available())),
              pytest.mark.slow]

RUNNING, HALT_STALE_REFERENCE = 0, 3
WATCHDOG_S = 0.25        # config/bridge.yaml node/command_timeout_s
HALT_MARGIN_S = 0.75     # + status period, scheduling on a loaded 2-core machine


def roslaunch(*args: str) -> List[str]:
    return ["roslaunch", "--wait", "safe_teleop"] + list(args)


def _spread(joints: List[Dict[str, Any]]) -> float:
    """Largest change of any joint command position over these samples (rad or m)."""
    if len(joints) < 2:
        return 0.0
    cols = list(zip(*[j["pos"] for j in joints]))
    return max(max(c) - min(c) for c in cols)


def _wait_param(hosts: netns.TwoHosts, host: str, name: str, timeout_s: float) -> None:
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        if hosts.run(host, ["rosparam", "get", name], timeout=20).returncode == 0:
            return
        time.sleep(0.5)
    raise TimeoutError("parameter %s never appeared" % name)


def _py(hosts: netns.TwoHosts, host: str, script, *args: str) -> str:
    import sys
    res = hosts.run(host, [sys.executable, str(script)] + list(args), timeout=45)
    assert res.returncode == 0, "%s on %s failed: %s" % (script.name, host, res.stderr[-2000:])
    return res.stdout.strip()


def test_station_drives_robot_and_link_cut_stops_it(tmp_path):
    import sys
    scripts = write_scripts(tmp_path)
    events = Events(tmp_path / "probe.jsonl")
    with netns.TwoHosts() as hosts:
        hosts.start("robot", ["roscore", "-p", str(netns.MASTER_PORT)], str(tmp_path / "core.log"))
        hosts.wait_for_master()
        hosts.start("robot", roslaunch("sim.launch", "scene:=%s" % SCENE, "camera_rate_hz:=2.0"),
                    str(tmp_path / "sim.log"))
        _wait_param(hosts, "robot", "/robot_description", 60.0)
        hosts.start("robot", roslaunch("bridge.launch"), str(tmp_path / "bridge.log"))
        hosts.start("robot", [sys.executable, str(scripts["probe"]), str(events.path)],
                    str(tmp_path / "probe.log"))
        # The test counts the mesher's obstacles: the support-surface node that mesher.launch also
        # starts would add its own (it has its own tests), so it is left out here.
        hosts.start("station", roslaunch("mesher.launch", "support_surface:=false"),
                    str(tmp_path / "mesher.log"))
        assert events.wait(lambda: bridge_running(events), 90.0), \
            (tmp_path / "bridge.log").read_text()[-3000:]
        # the obstacle: meshed on the station, held by the bridge on the robot
        _py(hosts, "station", scripts["pub_cloud"], "crate",
            *[str(v) for v in CRATE_CENTRE_M], str(CRATE_EDGE_M))
        assert events.wait(lambda: (events.last_status() or {}).get("count") == 1, 20.0), \
            "the bridge never held the station's obstacle: %s" % events.of("mesher")
        # the operator, on the station
        hosts.start("station", roslaunch("vr.launch", "backend:=scripted"),
                    str(tmp_path / "vr.log"))
        t_op = time.time()
        moving = events.wait(lambda: [s for s in events.of("status", t_op)
                                      if s["state"] == RUNNING], 60.0)
        assert moving, "the bridge never ran on the station's references: %s; vr log:\n%s" % (
            events.last_status(), (tmp_path / "vr.log").read_text()[-2000:])
        time.sleep(3.0)
        t_run = time.time()
        time.sleep(2.0)
        refs = events.of("ref", t_run)
        assert len(refs) >= 10, "references do not cross the link (%d in 2 s)" % len(refs)
        assert _spread(events.of("joint", t_run)) > 1e-3, "the robot does not move"

        # cut the link: the watchdog stops the robot
        hosts.cut()
        t_cut = time.time()
        halted = events.wait(lambda: [s for s in events.of("status", t_cut)
                                      if s["state"] == HALT_STALE_REFERENCE], 5.0, poll_s=0.05)
        assert halted, "no HALT_STALE_REFERENCE after the cut: %s" % events.last_status()
        t_halt = halted[0]["t"] - t_cut
        assert t_halt < WATCHDOG_S + HALT_MARGIN_S, "halted %.3f s after the cut" % t_halt
        time.sleep(2.0)
        late = events.of("joint", halted[0]["t"] + 0.2)
        late = [j for j in late if j["t"] < time.time() - 0.1]
        assert all(j["vel"] < 1e-9 for j in late), max(j["vel"] for j in late)
        assert _spread(late) < 1e-6, "joint commands still change after the halt"
        states = {s["state"] for s in events.of("status", halted[0]["t"] + 0.1)}
        assert states == {HALT_STALE_REFERENCE}, states
        assert events.last_status()["count"] == 1

        # the link comes back: running again, obstacle set intact
        hosts.restore()
        t_back = time.time()
        resumed = events.wait(lambda: [s for s in events.of("status", t_back)
                                       if s["state"] == RUNNING], 45.0, poll_s=0.2)
        assert resumed, "the bridge did not resume: %s" % events.last_status()
        time.sleep(2.0)
        t_r = time.time()
        time.sleep(2.0)
        assert len(events.of("ref", t_r)) >= 10
        assert _spread(events.of("joint", t_r)) > 1e-3, "the robot does not move again"
        assert {s["count"] for s in events.of("status", t_back)} == {1}
        held = json.loads(_py(hosts, "station", scripts["get_objects"]))
        assert held == ["crate"], held
        ages = [r["age"] for r in events.of("ref", t_back)]
        print("two machines: halted %.3f s after the cut, resumed %.3f s after the link came "
              "back; reference age at arrival after it: max %.2f s (first %.2f s)"
              % (t_halt, resumed[0]["t"] - t_back, max(ages), ages[0]))
