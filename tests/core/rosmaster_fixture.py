"""A real rosmaster on a free port for core tests that read or set parameters (no rospy)."""

import socket
import subprocess
import time
import xmlrpc.client

import pytest

from safe_teleop import robot_model


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@pytest.fixture()
def master(monkeypatch):
    """A real rosmaster on a free port; yields its URI (ROS_MASTER_URI set to it)."""
    port = _free_port()
    proc = subprocess.Popen(["rosmaster", "--core", "-p", str(port)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    uri = "http://127.0.0.1:%d/" % port
    try:
        deadline = time.monotonic() + 20
        while True:
            try:
                xmlrpc.client.ServerProxy(uri).getPid("/t")
                break
            except OSError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.1)
        monkeypatch.setenv("ROS_MASTER_URI", uri)
        monkeypatch.delenv("SAFE_TELEOP_URDF", raising=False)
        monkeypatch.delenv("SAFE_TELEOP_URDF_SOURCE", raising=False)
        robot_model._MASTER_CACHE.clear()
        yield uri
    finally:
        proc.terminate()
        proc.wait(10)
        robot_model._MASTER_CACHE.clear()
