"""Lockstep replay with the C++ controller at 500 Hz, the obstacle pipeline, the support surface,
the reactive operator, the report, CLI and the bench's smoke version."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from safe_teleop.sim.evaluation.replay import ReplayParams, core_available, replay_scene, run_replay
from safe_teleop.sim.scenes.generator import blockers
from safe_teleop.sim.scenes.scene import SpeechEntry, load_scene

SCENES_DIR = Path(__file__).resolve().parents[2] / "catkin_ws/src/safe_teleop/scenes"
SCENE = SCENES_DIR / "pick_place_000.yaml"
needs_core = pytest.mark.skipif(not core_available(), reason="safe_teleop_core is not built")
KEYS = ("collided", "contacts", "min_clearance_m", "tracking_rmse_m", "steps", "solve_us_p50",
        "solve_us_p99")


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "safe_teleop.cli"] + list(args),
                          capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def runs():
    if not core_available():
        pytest.skip("safe_teleop_core is not built")
    scene = load_scene(SCENE)
    with_av = run_replay(scene, avoidance=True)
    without = run_replay(scene, avoidance=False)
    return scene, with_av, without


@needs_core
def test_avoidance_prevents_the_collision_the_operator_would_cause(runs):
    scene, (with_av, _, _), (without, _, _) = runs
    for result in (with_av, without):
        assert result["controller"] == "core" and result["rate_hz"] == 500.0
        assert all(k in result for k in KEYS)
        assert sum(result["controller_status"].values()) >= 500 * scene.operator.duration()
    assert without["collided"] and without["min_clearance_m"] < 0
    assert any(e["object"] in blockers(scene) for e in without["contact_events"])
    # with avoidance: nothing touched, the table (the support surface) included
    assert not with_av["collided"] and with_av["min_clearance_m"] > 0
    assert with_av["support_surface"]["height_m"] == pytest.approx(
        scene.object("table").size[2], abs=0.006)
    assert with_av["solve_us_p50"] > 0 and with_av["solve_us_p99"] >= with_av["solve_us_p50"]
    # far from the obstacles the arm still tracks the operator (mm level)
    from safe_teleop.sim.evaluation.metrics import away_tracking

    track = away_tracking(runs[1][1], runs[2][1], 0.15)
    assert track["instants"] > 100 and track["rmse_m"] < 0.005


@needs_core
def test_pipeline_meshes_every_named_object(runs):
    scene, (with_av, _, _), _ = runs
    utterances = with_av["pipeline"]
    assert [u["text"] for u in utterances] == [s.text for s in scene.speech]
    meshed = [m["object"] for u in utterances for m in u["meshes"]]
    assert sorted(meshed) == sorted(blockers(scene))
    for u in utterances:
        assert u["not_found"] == [] and u["parser"] == "lexicon"
        for mesh in u["meshes"]:
            obj = scene.object(mesh["object"])
            assert mesh["points"] > 100 and not mesh["fallback"]
            # the hull of what the camera sees is at most a few times the object's volume
            true_volume = (np.prod(obj.size) if obj.shape == "box" else
                           np.pi * obj.size[0] ** 2 * obj.size[1] if obj.shape == "cylinder"
                           else 4.0 / 3.0 * np.pi * obj.size[0] ** 3)
            assert 0.3 * true_volume < mesh["volume_m3"] < 4.0 * true_volume, mesh


@needs_core
def test_replay_is_deterministic(runs):
    scene, _, (without, _, _) = runs
    again, _, _ = run_replay(scene, avoidance=False)
    for key in ("collided", "contacts", "min_clearance_m", "tracking_rmse_m", "steps"):
        assert again[key] == without[key], key


@needs_core
def test_unusable_speech_changes_nothing(tmp_path):
    from safe_teleop.sim.evaluation.replay import make_adapter
    from safe_teleop.sim.twin.robot import Twin

    scene = load_scene(SCENE)
    with Twin(scene) as twin:
        adapter = make_adapter("core", scene, twin, avoidance=True)
        report = adapter.hear(SpeechEntry(t=0.1, wav=str(tmp_path / "missing.wav")), twin)
        assert "ASR failed" in report["skipped"] and report["obstacles"] == []
        report = adapter.hear(SpeechEntry(t=0.2, text="avoid the unicorn"), twin)
        assert report["obstacles"] == []


@needs_core
def test_wav_speech_goes_through_the_asr(tmp_path):
    from safe_teleop.speech import audio, espeak

    if not espeak.available():
        pytest.skip("espeak-ng is not installed")
    scene = load_scene(SCENE)
    entries = []
    for i, said in enumerate(scene.speech):
        path = tmp_path / ("utterance_%d.wav" % i)
        audio.write_wav(path, espeak.synthesize(said.text))
        entries.append(SpeechEntry(t=said.t, wav=str(path)))
    texts = [s.text for s in scene.speech]
    scene.speech = entries
    result, _, _ = run_replay(scene, avoidance=True, params=ReplayParams(record_every=3))
    assert [u["transcript"] for u in result["pipeline"]] == texts
    assert sorted(m["object"] for u in result["pipeline"] for m in u["meshes"]) == \
        sorted(blockers(scene))
    assert not result["collided"]


def test_replay_cli_and_bad_input(tmp_path):
    result = _cli("replay", str(SCENE), "--no-avoidance", "--controller", "ik_baseline",
                  "--json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert all(k in data for k in KEYS) and data["collided"] is True
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot: {base: [0, 0]}\n")
    result = _cli("replay", str(bad), "--json")
    assert result.returncode == 2 and "robot.base" in result.stderr and result.stdout == ""
    result = _cli("replay", str(tmp_path / "missing.yaml"), "--json")
    assert result.returncode == 2 and "not found" in result.stderr


def test_generate_scene_cli(tmp_path):
    out = tmp_path / "s.yaml"
    result = _cli("generate-scene", "--seed", "21", "--out", str(out), "--json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    scene = load_scene(out)
    assert data["scene"] == scene.name and scene.operator.duration() > 5
    assert data["failed"] is None and data["meta"]["kind"] == "careful"
    assert _cli("generate-scene", "--seed", "-3", "--out", str(out), "--json").returncode == 2


@needs_core
def test_report_has_plots_and_renders(tmp_path):
    scene = load_scene(SCENE)
    result = replay_scene(scene, avoidance=True, report_dir=tmp_path / "report",
                          params=ReplayParams(record_every=2))
    folder = Path(result["report"]).parent
    plots = ("clearance", "paths", "tracking", "status")
    for name in ("index.html", "scene.png", "head_camera.png", "results.json",
                 "closest_approach_with_avoidance.png", "closest_approach_without_avoidance.png",
                 *("%s.%s" % (p, ext) for p in plots for ext in ("png", "svg"))):
        assert (folder / name).is_file() and (folder / name).stat().st_size > 200, name
    for name in ("scene.png", *("%s.png" % p for p in plots)):
        assert (folder / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
    svg = (folder / "clearance.svg").read_text()  # matplotlib, text kept as text
    assert "with avoidance" in svg and "without avoidance" in svg and "contact (0 m)" in svg
    bridge = yaml.safe_load((SCENES_DIR.parent / "config" / "bridge.yaml").read_text())
    assert "d_s = %.3g m" % bridge["controller"]["d_safety_m"] in svg and "<path" in svg
    status_svg = (folder / "status.svg").read_text()
    assert ">ok<" in status_svg and "no controller status" not in status_svg
    page = (folder / "index.html").read_text()  # opens by itself: the PNGs are embedded
    assert page.startswith("<!DOCTYPE html>") and page.count("data:image/png;base64,") >= 8
    both = json.loads((folder / "results.json").read_text())
    assert both["without avoidance"]["collided"] and not both["with avoidance"]["collided"]


@needs_core
def test_bench_pilot_smoke_two_scenes():
    """The CI smoke version of ``bench pilot`` (the study itself, 32 scenes, runs outside CI)."""
    result = _cli("bench", "pilot", "--pilot-limit", "2", "--json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    summary = data["summary"]
    assert summary["scenes"] == 2 and summary["rate_hz"] == 500.0
    assert summary["rates_seen_hz"] == [500.0] and not summary["full_range"]
    for key in ("goal_no_collision_with_avoidance", "goal_reactive_replayed_without_collide_80pct",
                "goal_task_success_90pct", "tracking_ratio_by_scene", "failed_scenes", "goals"):
        assert key in summary, key
    for row in data["scenes"]:
        assert row["failed"] is None, row["failed"]
        for key in ("name", "collided_with_avoidance", "collided_without_avoidance",
                    "min_clearance_m", "tracking_rmse_m", "task_success", "time_not_ok_s",
                    "finish_time_ratio", "tracking_ratio", "reactive_self_contacts",
                    "careless_collided_with_avoidance", "careless_collided_without_avoidance"):
            assert key in row, key
        # the reactive operator went around what it was held back by, with nothing touched
        assert not row["reactive_collided"], row["reactive_objects_hit"]
        assert row["operator"]["finished"]


@needs_core
def test_operator_poses_of_another_rigid_frame_are_converted():
    from safe_teleop.errors import BadInput
    from safe_teleop.rotations import from_matrix as matrix_to_quat
    from safe_teleop.rotations import pose_matrix
    from safe_teleop.sim.evaluation.core_adapter import rigid_offset

    offsets = {s: rigid_offset("arm_%s_tool_link" % s, "hand_%s_grasping_frame" % s, "t")
               for s in ("left", "right")}
    assert np.linalg.norm(offsets["left"][:3, 3]) == pytest.approx(0.1523, abs=1e-3)
    with pytest.raises(BadInput, match="not rigidly attached"):
        rigid_offset("arm_left_3_link", "hand_left_grasping_frame", "t")
    scene = load_scene(SCENE)
    for side in ("left", "right"):  # the same operator, written as tool-link poses
        inverse = np.linalg.inv(offsets[side])
        for w in scene.operator.track(side):
            M = pose_matrix(w.pose[:3], w.pose[3:]) @ inverse
            w.pose = tuple(M[:3, 3]) + tuple(matrix_to_quat(M[:3, :3]))
        scene.operator.frames[side] = "arm_%s_tool_link" % side
    result, _, _ = run_replay(scene, avoidance=False, params=ReplayParams(record_every=10))
    assert result["collided"] and result["tracking_rmse_m"] < 0.005


@needs_core
def test_you_may_touch_the_table_removes_the_support_surface():
    from safe_teleop.meshing.support_surface import SUPPORT_ID
    from safe_teleop.sim.evaluation.replay import add_support_surface, make_adapter, support_command
    from safe_teleop.sim.twin.robot import Twin

    scene = load_scene(SCENE)
    with Twin(scene) as twin:
        adapter = make_adapter("core", scene, twin, avoidance=True)
        report = add_support_surface(adapter, twin)
        assert report["id"] == SUPPORT_ID and SUPPORT_ID in adapter.controller.obstacle_ids()
        heard = adapter.hear(SpeechEntry(t=1.0, text="you may touch the table"), twin)
        assert support_command(heard) is False
        heard = adapter.hear(SpeechEntry(t=2.0, text="avoid the table"), twin)
        assert support_command(heard) is True
    # in a replay: the utterance takes the support surface out of the controller
    scene.speech.append(SpeechEntry(t=0.2, text="you may touch the table"))
    scene.speech.sort(key=lambda e: e.t)
    result, _, _ = run_replay(scene, avoidance=True, params=ReplayParams(record_every=10))
    said = [u for u in result["pipeline"] if u["text"] == "you may touch the table"]
    assert said and said[0]["support_surface"] == {"removed_at_s": 0.2}
    assert result["support_surface"] == {"removed_at_s": 0.2}


@needs_core
def test_reactive_operator_goes_around_and_its_commands_collide_without_avoidance():
    """The paper's protocol on one scene: the reactive operator (closed loop, avoidance on) is
    held back, goes around and places the object; its recorded commands replayed without
    avoidance drive the arm into the named object."""
    from safe_teleop.sim.scenes.reactive import ReactiveOperator

    scene = load_scene(SCENE)
    source = ReactiveOperator(scene, seed=scene.meta["seed"])
    live, _, _ = run_replay(scene, avoidance=True, source=source)
    assert live["source"] == "reactive" and live["rate_hz"] == 500.0
    assert live["operator"]["finished"] and sum(live["operator"]["retries"].values()) >= 1
    assert not live["collided"], live["contact_events"]
    assert live["task_success"] and live["place_error_m"] <= 0.03
    recording = source.recorded()
    assert recording.rate_hz == 50.0 and recording.duration() > scene.operator.duration()
    replayed, _, _ = run_replay(scene, avoidance=False, operator=recording,
                                params=ReplayParams(record_every=10))
    assert replayed["collided"]
    assert set(replayed["objects_hit"]) & set(blockers(scene))


@needs_core
def test_bench_pilot_counts_a_seed_without_a_row_as_failed(tmp_path):
    rows = tmp_path / "rows.jsonl"
    row = {"name": "pick_place_000", "seed": 0, "failed": None, "rate_hz": 500.0,
           "collided_with_avoidance": False, "careless_collided_with_avoidance": False,
           "collided_without_avoidance": True, "task_success": True, "time_not_ok_s": 0.0,
           "reactive_self_collided": False, "careless_with_self_collided": False,
           "reactive_objects_hit": [], "careless_with_objects_hit": [],
           "careless_collided_without_avoidance": True,
           "careless_task_success_with_avoidance": False}
    rows.write_text(json.dumps(row) + "\n")
    result = _cli("bench", "pilot", "--pilot-seeds", "0,1", "--pilot-from-rows", str(rows),
                  "--json")
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)["summary"]
    assert summary["scenes"] == 2 and summary["task_success"] == 1
    assert summary["failed_scenes"][0]["name"] == "pick_place_001"
    assert "not run" in summary["failed_scenes"][0]["reason"]
    assert not summary["goal_no_collision_with_avoidance"]  # a failed scene fails goal 1 too
    assert not summary["goal_task_success_90pct"]
    # per kind: seed 0 is a reach scene (its row), seed 1 a shelf scene (not run: failed)
    assert summary["by_kind"]["reach"]["scenes"] == 1
    assert summary["by_kind"]["reach"]["task_success"] == 1
    assert summary["by_kind"]["shelf"] == dict(summary["by_kind"]["shelf"], scenes=1, failed=1,
                                               task_success=0)


def _lift_into_the_board(scene):
    """An operator block: the right hand rises from its home pose straight into the shelf's
    board (0.15 m above its under side), the left hand stays home."""
    from safe_teleop.sim.scenes.scene import OperatorSpec, Waypoint

    left, right = scene.operator.left[0], scene.operator.right[0]
    board = scene.object("shelf_top")
    up = board.pose[2] - board.size[2] / 2 + 0.15 - right.pose[2]
    track = [Waypoint(t=round(0.1 * k, 3), pose=(right.pose[0] + 0.1 * min(k, 20) / 20,
                                                 right.pose[1],
                                                 right.pose[2] + up * min(k, 20) / 20)
                      + tuple(right.pose[3:])) for k in range(31)]
    return OperatorSpec(rate_hz=10.0, frames=dict(scene.operator.frames),
                        left=[left, Waypoint(t=3.0, pose=left.pose)], right=track)


@needs_core
def test_shelf_board_is_an_obstacle_switchable_like_the_table():
    """With avoidance the shelf's board and back panel (support_board, support_back, from the
    head cloud) are obstacles with the support surface's small d_s: a hand driven up into the
    board stops under it; without them (replay.furniture false) or after "you may touch the
    shelf" it hits the board."""
    from safe_teleop.meshing.support_surface import SUPPORT_IDS

    scene = load_scene(SCENES_DIR / "pick_place_001.yaml")
    assert scene.meta["kind"] == "shelf"
    scene.speech = []
    op = _lift_into_the_board(scene)
    params = ReplayParams(record_every=10)
    on, _, _ = run_replay(scene, avoidance=True, params=params, operator=op)
    assert set(on["support_surface"]["furniture"]) == set(SUPPORT_IDS[1:])
    assert all(p["d_safety_m"] == pytest.approx(0.01)
               for p in on["support_surface"]["furniture"].values())
    assert not on["collided"] and "shelf_top" not in on["objects_hit"], on["contact_events"]
    off, _, _ = run_replay(scene, avoidance=True, operator=op,
                           params=ReplayParams(record_every=10, furniture=False))
    assert "furniture" not in off["support_surface"]
    assert "shelf_top" in off["objects_hit"]
    scene.speech = [SpeechEntry(t=0.2, text="you may touch the shelf")]
    touch, _, _ = run_replay(scene, avoidance=True, params=params, operator=op)
    assert touch["support_surface"] == {"removed_at_s": 0.2}
    assert "shelf_top" in touch["objects_hit"]


def test_twin_meshes_with_the_mesher_nodes_configuration(tmp_path):
    """The twin's pipeline and parameters are config/mesher.yaml's (what mesher_node runs); an
    unknown pipeline or an unreadable file is a clear error."""
    from safe_teleop.errors import BadInput
    from safe_teleop.sim.evaluation.pipeline import mesher_config

    shipped = yaml.safe_load((SCENES_DIR.parent / "config/mesher.yaml").read_text())
    pipeline, params = mesher_config()
    assert pipeline == shipped["pipeline"]
    for key, value in shipped["mesher"].items():
        assert getattr(params, key) == value, key
    bad = tmp_path / "mesher.yaml"
    bad.write_text("pipeline: poisson\nmesher: {}\n")
    with pytest.raises(BadInput, match="pipeline must be one of"):
        mesher_config(bad)
    with pytest.raises(BadInput, match="cannot read"):
        mesher_config(tmp_path / "missing.yaml")
