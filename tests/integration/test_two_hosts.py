"""Two ROS hosts (network namespaces): topics cross the link, stop when it is cut, resume after.

The robot-side nodes of the real system are tested on this harness in the end-to-end suite;
this test proves the harness itself with plain ROS tools.
"""

import time

import pytest

from tests.integration import netns

pytestmark = pytest.mark.skipif(netns.available() is not None,
                                reason=str(netns.available()))


def _echo_once(hosts, topic, timeout=8.0):
    res = hosts.run("robot", ["timeout", str(timeout), "rostopic", "echo", "-n", "1", topic],
                    timeout=timeout + 5)
    return res.returncode == 0 and "data:" in res.stdout


def test_topic_crosses_and_survives_a_cut(tmp_path):
    with netns.TwoHosts() as hosts:
        hosts.start("robot", ["roscore", "-p", str(netns.MASTER_PORT)], str(tmp_path / "core.log"))
        hosts.wait_for_master()
        hosts.start("station", ["rostopic", "pub", "-r", "20", "/station/heartbeat",
                                "std_msgs/String", "data: alive"], str(tmp_path / "pub.log"))
        deadline = time.time() + 30
        while time.time() < deadline and not _echo_once(hosts, "/station/heartbeat"):
            time.sleep(0.5)
        assert _echo_once(hosts, "/station/heartbeat"), "no message crossed the link"

        hosts.cut()
        time.sleep(1.0)
        res = hosts.run("robot", ["timeout", "4", "rostopic", "echo", "-n", "1",
                                  "/station/heartbeat"], timeout=15)
        assert res.returncode != 0 and "data:" not in res.stdout, "a message crossed a cut link"
        hosts.restore()
        deadline = time.time() + 40
        ok = False
        while time.time() < deadline and not ok:
            ok = _echo_once(hosts, "/station/heartbeat")
        assert ok, "messages did not resume after the link came back"
