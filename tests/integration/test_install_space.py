"""The catkin install space: built into a temp folder, then the CLI and the nodes run from it alone.

``catkin_make install`` of catkin_ws/ with its own build folder, CATKIN_DEVEL_PREFIX and
CMAKE_INSTALL_PREFIX under pytest's tmp_path (the shared catkin_ws/build and catkin_ws/devel are
never touched: a second catkin_make into the same devel space would rewrite its scripts). Every
package is built, the C++ bridge (safe_teleop_bridge) included, at ``-O1`` to keep the build
short (the optimisation level changes nothing the install target installs); the temp build
folder is deleted before anything runs, so nothing can come from it. The pybind module
``safe_teleop_core`` is built by the bridge package too and installed beside the Python packages.

What is checked, from what the install target promises (CMakeLists.txt):
  * every node script, the bridge node and its libeiquadprog.so, the pybind module, the launch
    files, the config (the rviz config included), the committed scenes, the package data, the
    message definitions and the ``safe-teleop`` CLI are in the install space;
  * in a shell with only ROS, the .venv and ``<install>/setup.bash`` (no devel space, no
    scripts/env.sh): ``safe_teleop``, ``safe_teleop_eval``, ``safe_teleop_core``,
    ``safe_teleop_msgs`` and the package's share folder come from the install space;
    ``rospack find safe_teleop`` names it;
  * ``safe-teleop doctor --json`` exits 0 with every check ok;
  * ``safe-teleop replay <install>/share/safe_teleop/scenes/pick_place_000.yaml --json`` (a
    reach around the thermos the speech names) runs the C++ controller without a collision;
  * one rostest (tests/integration/install_space.test) on a real roscore: sim.launch and
    bridge.launch of the install space, the twin's /joint_states and the bridge's
    /safe_teleop/controller_status checked by rostest's hztest.
"""

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
WS = ROOT / "catkin_ws"
PKG = WS / "src" / "safe_teleop"
VENV = ROOT / ".venv"
pytestmark = pytest.mark.slow


def _bash(script: str, timeout: float) -> subprocess.CompletedProcess:
    """Run ``script`` in bash with a bare environment: ROS (Noetic's setup when present) and
    the .venv only (no devel space, no SAFE_TELEOP_ROOT, no PYTHONPATH)."""
    env = {k: os.environ[k] for k in ("HOME", "LANG", "LC_ALL", "TMPDIR") if k in os.environ}
    env["PATH"] = "/usr/local/bin:/usr/bin:/bin"
    prelude = ("set -e\n[ -f /opt/ros/noetic/setup.bash ] && source /opt/ros/noetic/setup.bash\n"
               "source '%s/bin/activate'\n" % VENV)
    return subprocess.run(["bash", "-c", prelude + script], env=env, capture_output=True,
                          text=True, timeout=timeout)


@pytest.fixture(scope="module")
def install(tmp_path_factory) -> Path:
    if not (VENV / "bin" / "activate").is_file():
        pytest.skip("no .venv: run scripts/setup.sh")
    top = tmp_path_factory.mktemp("install_space")
    devel_setup = WS / "devel" / "setup.bash"
    before = devel_setup.stat().st_mtime if devel_setup.exists() else None
    result = _bash(
        "cd '%s'\ncatkin_make --build '%s/build' -DCATKIN_DEVEL_PREFIX='%s/devel' "
        "-DCMAKE_INSTALL_PREFIX='%s/install' -DPYTHON_EXECUTABLE='%s/bin/python' "
        "-DCATKIN_ENABLE_TESTING=OFF -DCMAKE_BUILD_TYPE=Release "
        "-DCMAKE_CXX_FLAGS_RELEASE='-O1 -DNDEBUG' install -j2\n" % (WS, top, top, top, VENV),
        timeout=900)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    after = devel_setup.stat().st_mtime if devel_setup.exists() else None
    assert before == after, "the shared devel space was rewritten"
    shutil.rmtree(str(top / "build"))  # nothing may come from the build folder
    shutil.rmtree(str(top / "devel"))
    return top / "install"


def test_install_space_holds_what_the_nodes_and_cli_need(install):
    share = install / "share" / "safe_teleop"
    for script in sorted((PKG / "scripts").iterdir()):
        assert (install / "lib" / "safe_teleop" / script.name).is_file(), script.name
    assert os.access(install / "bin" / "safe-teleop", os.X_OK)
    for folder, pattern in (("launch", "*.launch"), ("config", "*.yaml"), ("scenes", "*.yaml")):
        wanted = sorted(p.name for p in (PKG / folder).glob(pattern))
        assert wanted and sorted(p.name for p in (share / folder).glob(pattern)) == wanted, folder
    assert (share / "config" / "safe_teleop.rviz").is_file()
    assert (share / "package.xml").is_file()
    assert sorted(p.name for p in (share / "scenes" / "v2").glob("*.yaml")) == sorted(
        p.name for p in (PKG / "scenes" / "v2").glob("*.yaml"))
    assert os.access(install / "lib" / "safe_teleop_bridge" / "safe_teleop_bridge_node", os.X_OK)
    assert (install / "lib" / "libeiquadprog.so").is_file()
    assert list((install / "lib" / "python3" / "dist-packages").glob("safe_teleop_core*.so"))
    msgs = WS / "src" / "safe_teleop_msgs"
    for folder in ("msg", "srv"):
        wanted = sorted(p.name for p in (msgs / folder).iterdir())
        assert sorted(p.name for p in (install / "share" / "safe_teleop_msgs" / folder).iterdir()
                      ) == wanted, folder
    data = install / "lib" / "python3" / "dist-packages" / "safe_teleop_eval" / "grounding" / "data"
    assert sorted(p.name for p in data.glob("*.json")) == sorted(
        p.name for p in (PKG / "src" / "safe_teleop_eval" / "grounding" / "data").glob("*.json"))


def _json(text: str) -> dict:
    """The first JSON object printed on its own line(s) (pybullet prints a banner too)."""
    start = 0 if text.startswith("{") else text.index("\n{") + 1
    return json.JSONDecoder().raw_decode(text[start:])[0]


def _from_install(install: Path, command: str, timeout: float) -> subprocess.CompletedProcess:
    return _bash("source '%s/setup.bash'\n%s" % (install, command), timeout=timeout)


def test_python_and_resources_come_from_the_install_space(install):
    result = _from_install(install, "python -c 'import json, safe_teleop, safe_teleop_msgs.msg\n"
                           "import safe_teleop_core, safe_teleop_eval\n"
                           "from safe_teleop import resources\n"
                           "print(json.dumps([safe_teleop.__file__, safe_teleop_msgs.msg.__file__,"
                           " str(resources.share_dir()), safe_teleop_core.__file__,"
                           " safe_teleop_eval.__file__]))'\n"
                           "command -v rospack >/dev/null && rospack find safe_teleop || true",
                           timeout=120)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.strip().splitlines()
    module, msgs, share, core, fixtures = json.loads(lines[0])
    for path in (module, msgs, share, core, fixtures):
        assert str(Path(path).resolve()).startswith(str(install.resolve()) + os.sep), path
    assert Path(share) == install / "share" / "safe_teleop"
    if len(lines) > 1:
        assert Path(lines[1]) == install / "share" / "safe_teleop"


def test_doctor_from_the_install_space(install):
    result = _from_install(install, "safe-teleop doctor --json", timeout=300)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    report = _json(result.stdout)
    assert report["ok"] is True, report


def test_replay_from_the_install_space(install):
    scene = install / "share" / "safe_teleop" / "scenes" / "pick_place_000.yaml"
    result = _from_install(install, "nice safe-teleop replay '%s' --json" % scene, timeout=600)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    out = _json(result.stdout)
    assert out["controller"] == "core", out.get("controller")
    assert out["collided"] is False, out.get("contact_events")
    assert out["steps"] > 0


def test_rostest_from_the_install_space(install):
    """sim.launch + bridge.launch of the install space on a real roscore (rostest), the
    bridge node's libraries resolved without the build folder."""
    test_file = Path(__file__).resolve().parent / "install_space.test"
    for binary in [install / "lib" / "safe_teleop_bridge" / "safe_teleop_bridge_node"] + list(
            (install / "lib" / "python3" / "dist-packages").glob("safe_teleop_core*.so")):
        ldd = _from_install(install, "ldd '%s'" % binary, timeout=60)
        assert ldd.returncode == 0 and "not found" not in ldd.stdout, ldd.stdout
        assert "libeiquadprog.so => %s/lib/libeiquadprog.so" % install in ldd.stdout, ldd.stdout
    result = _from_install(install, "export ROS_HOME='%s/ros_home'\n"
                           "xvfb-run -a rostest --text --pkgdir='%s' --package=safe_teleop '%s'"
                           % (install.parent, install / "share" / "safe_teleop", test_file),
                           timeout=300)
    out = result.stdout + result.stderr
    assert result.returncode == 0, out[-4000:]
    # rostest starts the graph afresh for each <test> and prints a summary for each
    assert out.count("* RESULT: SUCCESS") == 2, out[-4000:]
    assert "* RESULT: FAIL" not in out, out[-4000:]
