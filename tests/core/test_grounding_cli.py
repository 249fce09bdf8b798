"""``safe-teleop ground`` and ``bench pipeline --stage ground`` through the CLI entry point."""

import json

import numpy as np
import pytest
from PIL import Image

from safe_teleop.cli import main
from safe_teleop.grounding.cloud_io import load_cloud, load_pcd, save_pcd
from safe_teleop_eval.grounding.synthetic_scene import render_scene


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("ground_cli")
    frame = render_scene()
    Image.fromarray(frame.rgb).save(str(d / "rgb.png"))
    np.save(str(d / "cloud.npy"), frame.cloud)
    save_pcd(d / "cloud.pcd", frame.cloud)
    np.save(str(d / "seg.npy"), frame.segmentation)
    (d / "objects.json").write_text(json.dumps(frame.object_table()))
    return d, frame


def run_cli(capsys, argv):
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


def test_ground_oracle_json(files, capsys):
    d, frame = files
    code, out, err = run_cli(capsys, [
        "ground", str(d / "rgb.png"), "--cloud", str(d / "cloud.pcd"), "--phrase", "ketchup",
        "--phrase", "green mug", "--backend", "oracle", "--segmentation", str(d / "seg.npy"),
        "--objects", str(d / "objects.json"), "--json"])
    assert code == 0, err
    result = json.loads(out)          # exactly one JSON object on stdout
    assert result["backend"] == "oracle"
    assert result["not_found"] == ["green mug"]
    det, = result["detections"]
    assert det["phrase"] == "ketchup" and det["score"] == 1.0 and len(det["box"]) == 4
    pts = np.asarray(det["points"])
    expected = frame.cloud[frame.segmentation == 2]
    assert pts.shape == expected.shape
    np.testing.assert_allclose(pts, expected, atol=1e-5)


def test_ground_inline_objects_and_npy(files, capsys):
    d, _ = files
    code, out, err = run_cli(capsys, [
        "ground", str(d / "rgb.png"), "--cloud", str(d / "cloud.npy"), "--phrase", "blue ball",
        "--segmentation", str(d / "seg.npy"), "--no-points", "--json",
        "--objects", '[{"id": 3, "name": "ball", "description": "blue ball"}]'])
    assert code == 0, err
    result = json.loads(out)
    assert result["detections"][0]["point_count"] > 300
    assert "points" not in result["detections"][0]


@pytest.mark.parametrize("extra,reason", [
    ([], "needs --segmentation"),                                       # oracle without seg
    (["--segmentation", "SEG", "--objects", "[]"], "object table"),
    (["--segmentation", "SEG", "--objects", "OBJ", "--box-threshold", "2"], "box_threshold"),
    (["--segmentation", "SEG", "--objects", "OBJ", "--phrase", " "], "no words"),
])
def test_ground_bad_input_exits_2(files, capsys, extra, reason):
    d, _ = files
    extra = [str(d / "seg.npy") if a == "SEG" else str(d / "objects.json") if a == "OBJ" else a
             for a in extra]
    code, out, err = run_cli(capsys, ["ground", str(d / "rgb.png"), "--cloud",
                                      str(d / "cloud.npy"), "--phrase", "ketchup",
                                      "--backend", "oracle"] + extra)
    assert code == 2 and out == ""
    assert reason in err and err.count("\n") == 1


def test_ground_pixels_cli(files, capsys):
    d, _ = files
    code, out, err = run_cli(capsys, ["ground", str(d / "rgb.png"), "--cloud",
                                      str(d / "cloud.npy"), "--phrase", "the blue ball",
                                      "--phrase", "ketchup", "--objects",
                                      '[{"name": "ketchup", "description": "red sauce bottle"}]',
                                      "--no-points", "--json"])
    assert code == 0, err
    result = json.loads(out)
    assert result["backend"] == "pixels" and result["not_found"] == []
    assert [d["label"].split(" #")[0] for d in result["detections"]] == [
        "pixels:blue sphere", "pixels:red cylinder"]


def test_ground_bad_files_exit_2(files, capsys, tmp_path):
    d, _ = files
    (tmp_path / "bad.npy").write_bytes(b"garbage")
    (tmp_path / "bad.png").write_bytes(b"garbage")
    np.save(str(tmp_path / "small.npy"), np.zeros((4, 4, 3), np.float32))
    for rgb, cloud, why in [(d / "rgb.png", tmp_path / "bad.npy", "cannot read"),
                            (tmp_path / "bad.png", d / "cloud.npy", "cannot read image"),
                            (d / "rgb.png", tmp_path / "none.pcd", "does not exist"),
                            (d / "rgb.png", tmp_path / "small.npy", "registered")]:
        code, out, err = run_cli(capsys, ["ground", str(rgb), "--cloud", str(cloud), "--phrase",
                                          "ketchup", "--segmentation", str(d / "seg.npy"),
                                          "--objects", str(d / "objects.json")])
        assert code == 2 and why in err, err


def test_pcd_round_trip_and_ascii(tmp_path):
    cloud = np.arange(2 * 3 * 3, dtype=np.float32).reshape(2, 3, 3)
    cloud[1, 2] = np.nan
    save_pcd(tmp_path / "c.pcd", cloud)
    np.testing.assert_array_equal(load_pcd(tmp_path / "c.pcd"), cloud)
    text = ("VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
            "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3 0\nnan nan nan 0\n")
    (tmp_path / "a.pcd").write_text(text)
    got = load_cloud(tmp_path / "a.pcd")
    assert got.shape == (1, 2, 3) and np.all(np.isnan(got[0, 1]))
    np.testing.assert_array_equal(got[0, 0], [1, 2, 3])


def test_bench_stage_ground(capsys):
    pytest.importorskip("torch")
    code, out, err = run_cli(capsys, ["bench", "pipeline", "--stage", "ground",
                                      "--ground-repeats", "3", "--ground-sets", "none",
                                      "--json"])
    assert code == 0, err
    stage = json.loads(out)["stages"]["ground"]
    assert stage["pixels"]["backend"] == "pixels"
    assert stage["pixels"]["found"] == ["ketchup", "yellow box", "blue ball"]
    assert stage["oracle"]["backend"] == "oracle"
    assert stage["oracle"]["found"] == ["ketchup", "yellow box", "blue ball"]
    assert stage["oracle"]["per_command"]["count"] == 3
    tiny = stage["transformers_tiny_random"]
    assert "NOT a real-model figure" in tiny["note"] and tiny["per_command"]["p50_ms"] > 0
    assert "transformers" not in stage   # no real model configured


def test_bench_stage_ground_scores_the_sets(capsys, tmp_path):
    """Smoke: one scene of each frozen set, both scored backends (full figures: the bench)."""
    report = tmp_path / "cases.json"
    code, out, err = run_cli(capsys, ["bench", "pipeline", "--stage", "ground",
                                      "--ground-repeats", "1", "--ground-no-tiny",
                                      "--ground-scenes", "1", "--ground-report", str(report),
                                      "--json"])
    assert code == 0, err
    stage = json.loads(out)["stages"]["ground"]
    for split in ("eval", "dev"):
        pix = stage["set_" + split]["pixels"]
        assert pix["backend"] == "pixels" and pix["scenes"] == 1 and pix["cases"] > 5
        assert pix["per_command"]["count"] == pix["cases"]
        assert set(pix["by_kind"]) >= {"description", "colour", "position"}
        assert "not perception" in stage["set_" + split]["oracle"]["note"]
    rows = json.loads(report.read_text())
    assert set(rows) == {"eval/pixels", "eval/oracle", "dev/pixels", "dev/oracle"}
    code, out, err = run_cli(capsys, ["bench", "pipeline", "--stage", "ground",
                                      "--ground-sets", "test", "--json"])
    assert code == 2 and "unknown set" in err


def test_stage_module_imports_no_torch():
    """The bench CLI builds every stage's options at start-up: that must not load torch."""
    import subprocess
    import sys
    code = ("import sys, argparse; from safe_teleop.benchmarks import stage_ground; "
            "stage_ground.add_arguments(argparse.ArgumentParser()); "
            "import safe_teleop.grounding, safe_teleop.commands.ground; "
            "print('torch' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_bench_ground_side_by_side(capsys, tmp_path):
    """``--backend pixels --ground-baseline-src``: both packages time every command of the set
    in their own worker process, in turn; a copy of this very package must answer every
    command the same, and a folder without a package is refused."""
    import shutil
    from pathlib import Path

    from safe_teleop.benchmarks import stage_ground
    pkg = Path(stage_ground.__file__).resolve().parents[1]     # the safe_teleop package
    shutil.copytree(str(pkg), str(tmp_path / "old" / "safe_teleop"),
                    ignore=shutil.ignore_patterns("__pycache__"))
    code, out, err = run_cli(capsys, ["bench", "pipeline", "--stage", "ground", "--backend",
                                      "pixels", "--ground-baseline-src", str(tmp_path / "old"),
                                      "--ground-time-set", "dev", "--ground-scenes", "2",
                                      "--ground-sets", "none", "--ground-no-tiny",
                                      "--ground-repeats", "1", "--json"])
    assert code == 0, err
    sbs = json.loads(out)["stages"]["ground"]["side_by_side"]
    n = sbs["commands"]
    assert n > 5 and sbs["set"] == "dev" and sbs["image"] == [640, 480]
    assert sbs["scenes"] == 2
    assert sbs["baseline"]["package"].startswith(str(tmp_path / "old"))
    assert sbs["current"]["package"].startswith(str(pkg))
    for name in ("current", "baseline"):
        assert sbs[name]["cpu_per_command"]["count"] == n
        assert sbs[name]["per_command"]["count"] == n
        assert sbs[name]["frames_loaded"] == 2       # each scene's own frame
        cpu = sbs[name]["cpu_per_command"]
        assert 0 < cpu["p50_ms"] <= cpu["p99_ms"]
    assert set(sbs["current"]["stages_cpu"]) == {"plane", "segments", "describe", "match"}
    assert sbs["answers_identical"] == {"same": n, "of": n}
    code, out, err = run_cli(capsys, ["bench", "pipeline", "--stage", "ground", "--backend",
                                      "pixels", "--ground-baseline-src", str(tmp_path),
                                      "--ground-sets", "none", "--ground-no-tiny",
                                      "--ground-repeats", "1", "--json"])
    assert code == 2 and "no safe_teleop package" in err
