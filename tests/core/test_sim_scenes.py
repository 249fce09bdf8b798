"""Scene generator (by design), synthetic operator, the committed scenes (exactly the declared
seed range), and the no-avoidance baseline."""

from pathlib import Path

import numpy as np
import pytest

from safe_teleop.benchmarks.pilot import SEED_RANGE
from safe_teleop.errors import BadInput
from safe_teleop.parsing.parser import parse
from safe_teleop.sim.config import config_from_dict, load_sim_config
from safe_teleop.sim.evaluation.replay import ReplayParams, replay_scene
from safe_teleop.sim.scenes import generator, operator
from safe_teleop.sim.scenes.scene import load_scene, save_scene, scene_to_dict
from safe_teleop.sim.twin.ik_baseline import PinocchioKinematics, base_matrix

SCENES_DIR = Path(__file__).resolve().parents[2] / "catkin_ws/src/safe_teleop/scenes"
SCENE_FILES = sorted(SCENES_DIR.glob("*.yaml"))
FURNITURE = ("table", "shelf", "shelf_top", "shelf_back")
# the declaration (docs/sim.md, "The pilot study's evaluation set and goals"), written out again
DECLARED_KINDS = ("reach", "shelf", "crossing", "both_arms", "reach", "careful", "shelf",
                  "crossing")
DECLARED_LANGUAGES = {4: "es", 9: "fr", 14: "it", 19: "es", 24: "fr", 29: "it"}
# evaluation set v2 (docs/sim.md "Evaluation set v2"), written out again
V2_DIR = SCENES_DIR / "v2"
V2_SEEDS = list(range(32, 64))
V2_LANGUAGES = {34: "es", 39: "fr", 44: "it", 49: "es", 54: "fr", 59: "it"}
V2_FILES = sorted(V2_DIR.glob("*.yaml"))
# evaluation set v3 (docs/sim.md "Evaluation set v3", session 5), written out again
V3_DIR = SCENES_DIR / "v3"
V3_SEEDS = list(range(64, 96))
V3_LANGUAGES = {64: "es", 69: "fr", 74: "it", 79: "es", 84: "fr", 89: "it", 94: "es"}
V3_FILES = sorted(V3_DIR.glob("*.yaml"))


def test_committed_scenes_are_exactly_the_declared_range():
    assert list(SEED_RANGE) == list(range(32))
    assert [p.name for p in SCENE_FILES] == ["pick_place_%03d.yaml" % s for s in SEED_RANGE]


def test_kinds_and_languages_follow_the_declaration():
    kinds = [generator.scene_kind(s) for s in SEED_RANGE]
    assert kinds == [DECLARED_KINDS[s % 8] for s in SEED_RANGE]
    assert {k: kinds.count(k) for k in set(kinds)} == {"reach": 8, "shelf": 8, "crossing": 8,
                                                        "both_arms": 4, "careful": 4}
    assert {s: generator.scene_language(s) for s in SEED_RANGE
            if generator.scene_language(s) != "en"} == DECLARED_LANGUAGES


def _on_line(scene, name):
    """Distance (m, xy) from a named object to the nearest carry line (pick -> place)."""
    c = np.array(scene.object(name).pose[:2])
    return min(generator.segment_distance(c, scene.object(t.pick).pose[:2], t.place[:2])
               for t in scene.task.all())


def test_evaluation_set_v2_is_exactly_seeds_32_to_63_of_generator_version_2():
    from safe_teleop.benchmarks.pilot import DEVELOPMENT_SEEDS_V2, EVALUATION_SETS

    seeds, folder, version = EVALUATION_SETS["v2"]
    assert list(seeds) == V2_SEEDS and folder == V2_DIR and version == 2
    assert EVALUATION_SETS["v1"][0] == SEED_RANGE and EVALUATION_SETS["v1"][2] == 1
    assert not set(DEVELOPMENT_SEEDS_V2) & (set(V2_SEEDS) | set(SEED_RANGE))
    assert [p.name for p in V2_FILES] == ["pick_place_%03d.yaml" % s for s in V2_SEEDS]
    kinds = [generator.scene_kind(s) for s in V2_SEEDS]
    assert {k: kinds.count(k) for k in set(kinds)} == {"reach": 8, "shelf": 8, "crossing": 8,
                                                        "both_arms": 4, "careful": 4}
    assert {s: generator.scene_language(s) for s in V2_SEEDS
            if generator.scene_language(s) != "en"} == V2_LANGUAGES
    for path in V2_FILES:
        assert load_scene(path).meta["generator_version"] == 2, path.stem


def test_evaluation_set_v3_is_exactly_seeds_64_to_95_of_generator_version_2():
    from safe_teleop.benchmarks.pilot import DEVELOPMENT_SEEDS_V2, EVALUATION_SETS

    seeds, folder, version = EVALUATION_SETS["v3"]
    assert list(seeds) == V3_SEEDS and folder == V3_DIR and version == 2
    assert not set(V3_SEEDS) & (set(V2_SEEDS) | set(SEED_RANGE) | set(DEVELOPMENT_SEEDS_V2))
    assert [p.name for p in V3_FILES] == ["pick_place_%03d.yaml" % s for s in V3_SEEDS]
    kinds = [generator.scene_kind(s) for s in V3_SEEDS]
    assert {k: kinds.count(k) for k in set(kinds)} == {"reach": 8, "shelf": 8, "crossing": 8,
                                                        "both_arms": 4, "careful": 4}
    assert {s: generator.scene_language(s) for s in V3_SEEDS
            if generator.scene_language(s) != "en"} == V3_LANGUAGES
    for path in V3_FILES:
        assert load_scene(path).meta["generator_version"] == 2, path.stem


def test_bench_pilot_declares_which_set_it_runs(tmp_path):
    import argparse

    from safe_teleop.benchmarks import pilot

    rows = tmp_path / "rows.jsonl"
    rows.write_text("")
    parser = argparse.ArgumentParser()
    pilot.add_arguments(parser)
    out = pilot.run(parser.parse_args(["--pilot-set", "v2", "--pilot-from-rows", str(rows),
                                       "--pilot-controller", "core"]))["summary"]
    assert out["set"] == "v2" and out["generator_version"] == 2
    assert out["declared_range"] == [32, 63] and out["full_range"] and out["scenes"] == 32
    assert len(out["failed_scenes"]) == 32  # not run: failed, never dropped
    assert not out["goal_task_success_90pct"]
    out = pilot.run(parser.parse_args(["--pilot-from-rows", str(rows),
                                       "--pilot-controller", "core"]))["summary"]
    assert out["set"] == "v1" and out["declared_range"] == [0, 31]
    out = pilot.run(parser.parse_args(["--pilot-set", "v3", "--pilot-from-rows", str(rows),
                                       "--pilot-controller", "core"]))["summary"]
    assert out["set"] == "v3" and out["declared_range"] == [64, 95] and out["scenes"] == 32
    assert len(out["failed_scenes"]) == 32


@pytest.mark.parametrize("path", SCENE_FILES + V2_FILES + V3_FILES,
                         ids=[p.parent.name + "/" + p.stem
                              for p in SCENE_FILES + V2_FILES + V3_FILES])
def test_committed_scene_is_built_by_design(path):
    scene = load_scene(path)
    seed = int(path.stem.split("_")[-1])
    if scene.failed:  # allowed, but then it must say why (the bench counts it as failed)
        assert scene.failed.strip() and scene.meta["seed"] == seed
        return
    meta = scene.meta
    assert meta["seed"] == seed and meta["kind"] == DECLARED_KINDS[seed % 8]
    assert meta["language"] == {**DECLARED_LANGUAGES, **V2_LANGUAGES,
                                **V3_LANGUAGES}.get(seed, "en")
    things = [o for o in scene.objects if o.name not in FURNITURE]
    assert 4 <= len(things) <= 12  # a pick, a named object, a near and a far distractor at least
    assert len({o.shape for o in things}) >= 2 and len({o.color for o in things}) >= 3
    assert any(o.name in ("table", "shelf") for o in scene.objects)
    assert (meta["kind"] == "shelf") == any(o.name == "shelf_top" for o in scene.objects)
    tasks = scene.task.all()
    assert len(tasks) == (2 if meta["kind"] == "both_arms" else 1)
    assert all(t.pick in [o.name for o in things] and t.place is not None for t in tasks)
    # the speech names exactly the objects the generator put on a carry line, in its language,
    # and the parser hears each utterance as that object
    named = meta["named"]
    assert named and len(scene.speech) == len(named)
    known = [{"name": o.name, "description": o.description} for o in scene.objects]
    for entry, name in zip(scene.speech, named):
        assert entry.text == generator.phrase(name, meta["language"],
                                              scene.speech.index(entry) + seed)
        assert parse(entry.text, known, backend="lexicon").enable == [name], entry.text
        assert _on_line(scene, name) < 0.03, name
    # distractors: never named, off the hand paths, some near and some far
    assert meta["distractors_near"] and meta["distractors_far"]
    others = set(o.name for o in things) - set(named) - {t.pick for t in tasks}
    assert set(meta["distractors_near"]) | set(meta["distractors_far"]) == others
    for name in others:
        assert _on_line(scene, name) > 0.06, name
    assert all(o not in named for o in FURNITURE)
    # the operator: long enough, the gripper closes, both blocks present
    for t in tasks:
        track = scene.operator.track(t.arm)
        assert len(track) > 100 and [w.gripper for w in track].count("closed") > 10
    assert scene.scripted_operator is not None and scene.operator.duration() > 5.0
    if meta["kind"] == "crossing":
        idle = "left" if tasks[0].arm == "right" else "right"
        ys = [w.pose[1] for w in scene.scripted_operator.track(idle)]
        assert (min(ys) < 0.05) if idle == "left" else (max(ys) > -0.05)


def test_every_phrase_is_heard_as_its_object():
    known = [{"name": c[0], "description": c[2]} for c in generator.CATALOG]
    known.append({"name": "table", "description": "wooden table"})
    for language in ("en", "es", "fr", "it"):
        for name in generator.BLOCKERS:
            for k in (0, 1):
                text = generator.phrase(name, language, k)
                assert parse(text, known, backend="lexicon").enable == [name], (language, text)


def test_generator_is_deterministic_seeded_and_never_replays(monkeypatch):
    a = scene_to_dict(generator.generate_scene(3))
    b = scene_to_dict(generator.generate_scene(3))
    c = scene_to_dict(generator.generate_scene(4))
    assert a == b and a != c
    with pytest.raises(BadInput, match="seed"):
        generator.generate_scene(-1)
    import safe_teleop.sim.evaluation.replay as replay

    def no_replay(*args, **kwargs):
        raise AssertionError("the generator replayed a path")

    monkeypatch.setattr(replay, "run_replay", no_replay)
    monkeypatch.setattr(replay, "replay_scene", no_replay)
    scene = operator.generate_with_operator(5)
    assert scene.failed is None and scene.speech


def test_a_seed_that_cannot_be_built_says_why(monkeypatch):
    tight = generator.GeneratorParams(hand_clear_m=0.5)  # no carry line is that long
    with pytest.raises(generator.SynthesisError, match="no room for a named object"):
        generator.generate_scene(0, params=tight)
    monkeypatch.setattr(generator, "GeneratorParams", lambda: tight)
    stub = operator.generate_with_operator(0)
    assert stub.failed and "no room" in stub.failed and stub.meta["seed"] == 0
    data = scene_to_dict(stub)
    assert data["failed"] == stub.failed


@pytest.mark.parametrize("seed", [1, 4, 11])
def test_committed_scene_regenerates_from_its_seed(seed, tmp_path):
    committed = load_scene(SCENES_DIR / ("pick_place_%03d.yaml" % seed))
    fresh = load_scene(save_scene(operator.generate_with_operator(seed), tmp_path / "s.yaml"))
    assert scene_to_dict(fresh)["objects"] == scene_to_dict(committed)["objects"]
    assert [s.text for s in fresh.speech] == [s.text for s in committed.speech]
    assert scene_to_dict(fresh)["task"] == scene_to_dict(committed)["task"]
    assert scene_to_dict(fresh)["scripted_operator"] == \
        scene_to_dict(committed)["scripted_operator"]


def test_committed_v2_scene_regenerates_from_its_seed(tmp_path):
    seed = 33  # shelf
    committed = load_scene(V2_DIR / ("pick_place_%03d.yaml" % seed))
    fresh = load_scene(save_scene(operator.generate_with_operator(seed, version=2),
                                  tmp_path / "s.yaml"))
    for key in ("objects", "task", "scripted_operator", "meta", "robot"):
        assert scene_to_dict(fresh).get(key) == scene_to_dict(committed).get(key), key
    assert [s.text for s in fresh.speech] == [s.text for s in committed.speech]


def test_committed_v3_scene_regenerates_from_its_seed(tmp_path):
    seed = 66  # crossing
    committed = load_scene(V3_DIR / ("pick_place_%03d.yaml" % seed))
    fresh = load_scene(save_scene(operator.generate_with_operator(seed, version=2),
                                  tmp_path / "s.yaml"))
    for key in ("objects", "task", "scripted_operator", "meta", "robot"):
        assert scene_to_dict(fresh).get(key) == scene_to_dict(committed).get(key), key
    assert [s.text for s in fresh.speech] == [s.text for s in committed.speech]


def test_minimum_jerk_profile():
    tau = np.linspace(0, 1, 101)
    s = operator.minimum_jerk(tau)
    assert s[0] == 0 and s[-1] == pytest.approx(1.0) and s[50] == pytest.approx(0.5)
    assert np.all(np.diff(s) >= 0)
    v = np.gradient(s, tau)
    assert v[0] == pytest.approx(0, abs=1e-3) and v[-1] == pytest.approx(0, abs=1e-3)


def test_operator_starts_at_the_hands_and_moves_like_a_human():
    scene = operator.synthesize_operator(generator.generate_scene(2), seed=2)
    kin = PinocchioKinematics()
    kin.set_positions(scene.robot.joints)
    for side in ("left", "right"):
        first = np.array(scene.operator.track(side)[0].pose[:3])
        frame = kin.frame_pose(scene.operator.frames[side], base_matrix(scene.robot.base))
        assert np.linalg.norm(frame[:3, 3] - first) < 0.01, side
    track = scene.operator.track(scene.task.arm)
    t = np.array([w.t for w in track])
    p = np.array([w.pose[:3] for w in track])
    speed = np.linalg.norm(np.diff(p, axis=0), axis=1) / np.diff(t)
    assert speed.max() < 0.6  # m/s: smooth reaching, no jumps
    assert speed.max() > 0.1
    # tremor: the path is not a piecewise-straight line (second differences are not all zero)
    assert np.abs(np.diff(p, 2, axis=0)).max() > 1e-4
    with pytest.raises(BadInput, match="pick and place"):
        bare = generator.generate_scene(2)
        bare.task.pick = None
        operator.synthesize_operator(bare)


def _baseline_collisions(paths):
    collided = []
    for path in paths:
        scene = load_scene(path)
        result = replay_scene(scene, avoidance=False,
                              params=ReplayParams(controller="ik_baseline", record_every=10))
        assert result["controller"] == "ik_baseline" and result["steps"] > 200
        assert result["rate_hz"] == 500.0
        if result["collided"]:
            assert result["min_clearance_m"] <= 0.0
            named = generator.blockers(scene)
            assert any(e["object"] in named for e in result["contact_events"]), path.stem
        collided.append(result["collided"])
    return collided


def test_without_any_controller_most_careless_scenes_collide():
    """Straight kinematic tracking (NO-AVOIDANCE BASELINE, pinocchio DLS) of the scripted
    careless path hits the objects the generator put on it."""
    careless = [p for p in SCENE_FILES if load_scene(p).meta.get("style") == "careless"]
    collided = _baseline_collisions(careless[::6])
    assert sum(collided) >= 0.8 * len(collided), collided


@pytest.mark.slow
def test_without_any_controller_most_scenes_collide_all():
    collided = _baseline_collisions(SCENE_FILES)
    assert sum(collided) >= 0.8 * len(collided), collided


def test_baseline_refuses_avoidance():
    scene = load_scene(SCENE_FILES[0])
    with pytest.raises(BadInput, match="no avoidance"):
        replay_scene(scene, avoidance=True, params=ReplayParams(controller="ik_baseline"))


def test_sim_config_loads_and_rejects_bad_values():
    config = load_sim_config()
    assert config.twin.rate_hz > 0 and config.camera.width > 0
    assert config.replay.rate_hz == 500.0  # the bridge's rate
    with pytest.raises(BadInput, match="rate_hz"):
        config_from_dict({"twin": {"rate_hz": -1}})
    with pytest.raises(BadInput, match="rate_hz"):
        config_from_dict({"replay": {"rate_hz": 0}})
    with pytest.raises(BadInput, match="unknown field"):
        config_from_dict({"camera": {"fov": 3}})
    with pytest.raises(BadInput, match="controller"):
        config_from_dict({"replay": {"controller": "magic"}})
