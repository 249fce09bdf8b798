"""``safe-teleop vr-replay``: the JSON of docs/architecture.md on recorded streams; exit 2 on bad
input."""

import json
import os
import subprocess
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
CLI = str(ROOT / ".venv" / "bin" / "safe-teleop")
DATA = ROOT / "tests" / "data" / "vr"
CONFIG = ROOT / "catkin_ws" / "src" / "safe_teleop" / "config"


def cli(*args):
    return subprocess.run([CLI] + [str(a) for a in args], capture_output=True, text=True,
                          env=dict(os.environ), timeout=120)


def test_vr_replay_json_on_a_recorded_stream(tmp_path):
    out = tmp_path / "box.yaml"
    res = cli("vr-replay", DATA / "sweep.csv", "--json", "--mapping", CONFIG / "vr_buttons.yaml",
              "--calibrate", out)
    assert res.returncode == 0, res.stderr
    data = json.loads(res.stdout)
    assert set(data) == {"references", "gripper", "ptt", "haptics", "events", "calibration"}
    assert set(data["references"]) == {"left", "right"}
    rows = (DATA / "sweep.csv").read_text().splitlines()[1:]
    n_left = sum(1 for r in rows if r.split(",")[1] == "left")
    left = data["references"]["left"]
    assert len(left) == n_left
    assert set(left[0]) == {"t", "pose", "engaged"} and len(left[0]["pose"]) == 7
    engaged_t = [r["t"] for r in left if r["engaged"]]
    assert 0.99 < engaged_t[0] < 1.02                      # the clutch is pressed at 1.0 s
    assert [(g["arm"], g["closed"]) for g in data["gripper"] if g["arm"] == "left"] == [
        ("left", True), ("left", False)]
    assert len(data["ptt"]) == 1
    ptt = data["ptt"][0]
    assert abs(ptt["start"] - 12.0) < 0.02 and abs(ptt["end"] - 13.5) < 0.02
    kinds = {e["kind"] for e in data["events"]}
    assert {"engaged", "disengaged", "gripper", "ptt"} <= kinds
    box = yaml.safe_load(out.read_text())
    assert box["frame"] == "world" and box["samples"] > 1000
    assert data["calibration"]["min"] == box["min"]


def test_vr_replay_with_a_workspace_clamps_and_pulses():
    box = yaml.safe_load((CONFIG / "workspace_default.yaml").read_text())
    res = cli("vr-replay", DATA / "clutch_cycles.csv", "--workspace",
              CONFIG / "workspace_default.yaml", "--json")
    assert res.returncode == 0, res.stderr
    data = json.loads(res.stdout)
    for arm in ("left", "right"):
        xs = [r["pose"][0] for r in data["references"][arm]]
        assert max(xs) <= box["max"][0] + 1e-9
        assert max(xs) > box["max"][0] - 1e-6                # it reached the face and held there
    assert data["haptics"] and all(0.0 < h["intensity"] <= 1.0 for h in data["haptics"])
    assert set(data["haptics"][0]) == {"t", "arm", "intensity"}
    assert "clamped" in {e["kind"] for e in data["events"]}


def test_vr_replay_bad_input_exits_2_with_one_line(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("t,device,x,y,z,qx,qy,qz,qw,valid,trigger,grip,menu\n0,left,a,1,0,0,0,0,1,1,0,0,0\n")
    for args in (["vr-replay", tmp_path / "none.csv", "--json"],
                 ["vr-replay", bad, "--json"],
                 ["vr-replay", DATA / "sweep_8s.csv", "--workspace", tmp_path / "none.yaml"]):
        res = cli(*args)
        assert res.returncode == 2, (args, res.stderr)
        assert res.stdout == ""
        assert len(res.stderr.strip().splitlines()) == 1 and "vr-replay" in res.stderr
