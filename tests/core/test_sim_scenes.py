"""Scene generator, synthetic operator, the committed scenes, and the no-avoidance baseline."""

from pathlib import Path

import numpy as np
import pytest

from safe_teleop.errors import BadInput
from safe_teleop.replay import ReplayParams, replay_scene
from safe_teleop.sim import generator, operator
from safe_teleop.sim.config import config_from_dict, load_sim_config
from safe_teleop.sim.ik_baseline import PinocchioKinematics, base_matrix
from safe_teleop.sim.scene import load_scene, scene_to_dict

SCENES_DIR = Path(__file__).resolve().parents[2] / "catkin_ws/src/safe_teleop/scenes"
SCENE_FILES = sorted(SCENES_DIR.glob("*.yaml"))
FURNITURE = ("table", "shelf", "shelf_top", "shelf_back")


def test_at_least_ten_committed_scenes():
    assert len(SCENE_FILES) >= 10


@pytest.mark.parametrize("path", SCENE_FILES, ids=[p.stem for p in SCENE_FILES])
def test_committed_scene_is_a_cluttered_pick_and_place(path):
    scene = load_scene(path)
    things = [o for o in scene.objects if o.name not in FURNITURE]
    assert 4 <= len(things) <= 8
    assert len({o.shape for o in things}) >= 2 and len({o.color for o in things}) >= 3
    assert any(o.name in ("table", "shelf") for o in scene.objects)
    assert scene.task.pick in [o.name for o in things] and scene.task.place is not None
    assert scene.speech and all(s.text.startswith("avoid the ") for s in scene.speech)
    assert generator.blockers(scene), "the speech names no object of the scene"
    track = scene.operator.track(scene.task.arm)
    assert len(track) > 100 and scene.operator.duration() > 5.0
    assert [w.gripper for w in track].count("closed") > 10
    # narrow: a named object stands on the straight line from the pick to the place (xy, m)
    a = np.array(scene.object(scene.task.pick).pose[:2])
    b = np.array(scene.task.place[:2])
    gaps = []
    for name in generator.blockers(scene):
        c = np.array(scene.object(name).pose[:2])
        s = np.clip(np.dot(c - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
        gaps.append(np.linalg.norm(a + s * (b - a) - c))
    assert min(gaps) < 0.05

def test_generator_is_deterministic_and_seeded():
    a = scene_to_dict(generator.generate_scene(3))
    b = scene_to_dict(generator.generate_scene(3))
    c = scene_to_dict(generator.generate_scene(4))
    assert a == b and a != c
    with pytest.raises(BadInput, match="seed"):
        generator.generate_scene(-1)


def test_committed_scene_regenerates_from_its_seed(tmp_path):
    committed = load_scene(SCENES_DIR / "pick_place_001.yaml")
    fresh = operator.generate_with_operator(1)
    assert scene_to_dict(fresh)["objects"] == scene_to_dict(committed)["objects"]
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
                              params=ReplayParams(controller="ik_baseline", record_every=2))
        assert result["controller"] == "ik_baseline" and result["steps"] > 200
        assert result["tracking_rmse_m"] < 0.06, path.stem
        if result["collided"]:
            assert result["min_clearance_m"] <= 0.0
            named = generator.blockers(scene)
            assert any(e["object"] in named for e in result["contact_events"]), path.stem
        collided.append(result["collided"])
    return collided


def test_without_any_controller_most_scenes_collide():
    """Straight kinematic tracking (NO-AVOIDANCE BASELINE, pinocchio DLS) hits the obstacles."""
    collided = _baseline_collisions(SCENE_FILES[::3])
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
    with pytest.raises(BadInput, match="rate_hz"):
        config_from_dict({"twin": {"rate_hz": -1}})
    with pytest.raises(BadInput, match="unknown field"):
        config_from_dict({"camera": {"fov": 3}})
    with pytest.raises(BadInput, match="controller"):
        config_from_dict({"replay": {"controller": "magic"}})
