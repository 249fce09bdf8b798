"""Two ROS hosts on one machine: network namespaces joined by a veth pair.

``TwoHosts`` makes namespaces ``station`` (the operator's workstation) and ``robot`` (the
robot's onboard computer), each with its own loopback and one end of a veth link, addresses
``STATION_IP`` and ``ROBOT_IP`` on a /30 that exists only between them. The ROS master runs on the
robot, as on a TIAGo++. ``cut()`` / ``restore()`` take the link down and up for fault tests.
Needs root (CI and the dev machines run as root) and iproute2.
"""

import os
import shutil
import signal
import subprocess
import time
import uuid
from typing import Dict, List, Optional

STATION_IP = "10.213.7.1"
ROBOT_IP = "10.213.7.2"
PREFIX_LEN = 30
MASTER_PORT = 11311


def available() -> Optional[str]:
    """None when namespaces can be made here, else the reason they cannot."""
    if os.geteuid() != 0:
        return "network namespaces need root"
    if shutil.which("ip") is None:
        return "iproute2 (ip) is not installed"
    return None


def _ip(*args: str) -> None:
    subprocess.run(["ip"] + list(args), check=True, capture_output=True, timeout=10)


class TwoHosts:
    """Context manager: the two namespaces, the link, and the processes started in them."""

    def __init__(self) -> None:
        tag = uuid.uuid4().hex[:6]
        self.ns = {"station": "st_station_" + tag, "robot": "st_robot_" + tag}
        self.ip = {"station": STATION_IP, "robot": ROBOT_IP}
        self._veth = {"station": "vst" + tag, "robot": "vrb" + tag}
        self._procs: List[subprocess.Popen] = []

    @property
    def master_uri(self) -> str:
        return "http://%s:%d" % (ROBOT_IP, MASTER_PORT)

    def __enter__(self) -> "TwoHosts":
        for ns in self.ns.values():
            _ip("netns", "add", ns)
            _ip("-n", ns, "link", "set", "lo", "up")
        _ip("link", "add", self._veth["station"], "type", "veth", "peer", "name",
            self._veth["robot"])
        for host, ns in self.ns.items():
            dev = self._veth[host]
            _ip("link", "set", dev, "netns", ns)
            _ip("-n", ns, "addr", "add", "%s/%d" % (self.ip[host], PREFIX_LEN), "dev", dev)
            _ip("-n", ns, "link", "set", dev, "up")
        return self

    def __exit__(self, *exc) -> None:
        for proc in reversed(self._procs):
            self._stop(proc)
        for ns in self.ns.values():
            subprocess.run(["ip", "netns", "del", ns], capture_output=True, timeout=10)

    def env(self, host: str, extra: Optional[Dict[str, str]] = None) -> Dict[str, str]:
        """Environment of a ROS process on ``host``: the robot's master, this host's ROS_IP."""
        env = dict(os.environ)
        env.update({"ROS_MASTER_URI": self.master_uri, "ROS_IP": self.ip[host]})
        env.pop("ROS_HOSTNAME", None)
        env.update(extra or {})
        return env

    def start(self, host: str, cmd: List[str], log_path: str,
              extra_env: Optional[Dict[str, str]] = None) -> subprocess.Popen:
        """Start ``cmd`` inside ``host``'s namespace, output to ``log_path``."""
        log = open(log_path, "w")
        proc = subprocess.Popen(["ip", "netns", "exec", self.ns[host]] + cmd, stdout=log,
                                stderr=subprocess.STDOUT, env=self.env(host, extra_env),
                                start_new_session=True)
        self._procs.append(proc)
        return proc

    def run(self, host: str, cmd: List[str], timeout: float = 60.0,
            extra_env: Optional[Dict[str, str]] = None) -> subprocess.CompletedProcess:
        """Run ``cmd`` to completion inside ``host``'s namespace."""
        return subprocess.run(["ip", "netns", "exec", self.ns[host]] + cmd, capture_output=True,
                              text=True, timeout=timeout, env=self.env(host, extra_env))

    def cut(self) -> None:
        """Take the link down (both ends): the hosts cannot reach each other."""
        for host, ns in self.ns.items():
            _ip("-n", ns, "link", "set", self._veth[host], "down")

    def restore(self) -> None:
        for host, ns in self.ns.items():
            _ip("-n", ns, "link", "set", self._veth[host], "up")

    def wait_for_master(self, timeout: float = 30.0) -> None:
        deadline = time.time() + timeout
        while time.time() < deadline:
            res = self.run("station", ["rostopic", "list"], timeout=10)
            if res.returncode == 0:
                return
            time.sleep(0.5)
        raise TimeoutError("no ROS master at %s from the station" % self.master_uri)

    @staticmethod
    def _stop(proc: subprocess.Popen) -> None:
        stop_group(proc, timeout_s=10.0)


def stop_group(proc: subprocess.Popen, sig: int = signal.SIGINT, timeout_s: float = 15.0) -> None:
    """Signal ``proc``'s process group (started with start_new_session) and reap it; SIGKILL
    when it has not ended after ``timeout_s``."""
    if proc.poll() is not None:
        return
    try:
        os.killpg(proc.pid, sig)
        proc.wait(timeout=timeout_s)
    except (subprocess.TimeoutExpired, ProcessLookupError):
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait(timeout=5)
