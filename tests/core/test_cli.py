"""The safe-teleop CLI: one JSON object on stdout, exit 0 / 2 as docs/architecture.md says."""

import json
import os
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CLI = str(ROOT / ".venv" / "bin" / "safe-teleop")


def cli(*args, env=None):
    full_env = dict(os.environ)
    full_env.update(env or {})
    return subprocess.run([CLI] + list(args), capture_output=True, text=True, env=full_env,
                          timeout=120)


def test_model_json(tmp_path):
    out = tmp_path / "robot.urdf"
    res = cli("model", "--json", "--write", str(out), "--uri-style", "path")
    assert res.returncode == 0, res.stderr
    data = json.loads(res.stdout)  # exactly one JSON object
    assert data["actuated_joints"] == 101
    arm = [j for j in data["joints"] if j["name"] == "arm_left_1_joint"][0]
    assert arm["lower"] < arm["upper"]
    assert out.is_file() and "package://" not in out.read_text()


def test_doctor_json_is_clean_and_ok():
    res = cli("doctor", "--json")
    assert res.returncode == 0, res.stderr + res.stdout
    data = json.loads(res.stdout)
    assert data["ok"] is True
    assert data["messages"]["collision_object_md5"] == "dbba710596087da521c07564160dfccb"
    assert data["model"]["problems"] == []


def test_bad_input_exits_2_with_one_line_reason(tmp_path):
    res = cli("model", "--json", env={"SAFE_TELEOP_URDF": str(tmp_path / "nope.urdf")})
    assert res.returncode == 2
    assert res.stdout == ""
    assert len(res.stderr.strip().splitlines()) == 1
    assert "SAFE_TELEOP_URDF" in res.stderr


def test_unknown_subcommand_and_no_subcommand_exit_2():
    assert cli("no-such-command").returncode == 2
    assert cli().returncode == 2


def test_in_process_main_json_safe(capsys):
    from safe_teleop import cli as cli_module

    assert cli_module._json_safe({"a": float("inf"), "b": [float("nan"), 1.0]}) == \
        {"a": None, "b": [None, 1.0]}
    assert cli_module.main(["model", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["robot"] == "tiago_dual"
