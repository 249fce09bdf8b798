"""Generator version 2's checks (docs/sim.md "Generator version 2"): the expected values come
from the geometry of hand-built layouts, not from the code's output."""

import numpy as np
import pytest

from safe_teleop.sim.scenes import generator, layout, operator
from safe_teleop.sim.scenes.scene import (
    ObjectSpec,
    RobotSpec,
    Scene,
    SpeechEntry,
    TaskSpec,
    copy_scene,
)

# a shelf whose top is at z = 0.72 m, board underside at 1.14 m (gap 0.42), 0.50 m deep from
# x = 0.42 (centre 0.67): its back panel's front face at x = 0.92 m
TOP_Z, GAP, DEPTH = 0.72, 0.42, 0.50


def _shelf_scene(named: ObjectSpec, shelf: bool = True) -> Scene:
    cx = 0.42 + DEPTH / 2
    objects = [ObjectSpec("shelf" if shelf else "table", "box", (cx, 0, TOP_Z / 2, 0, 0, 0, 1),
                          (DEPTH, 1.2, TOP_Z))]
    if shelf:
        objects += [ObjectSpec("shelf_top", "box", (cx, 0, TOP_Z + GAP + 0.015, 0, 0, 0, 1),
                               (DEPTH, 1.2, 0.03)),
                    ObjectSpec("shelf_back", "box", (cx + DEPTH / 2 + 0.015, 0, TOP_Z + GAP / 2,
                                                     0, 0, 0, 1), (0.03, 1.2, GAP))]
    objects += [named, ObjectSpec("soda", "cylinder", (0.62, -0.42, TOP_Z + 0.062, 0, 0, 0, 1),
                                  (0.033, 0.123))]
    return Scene(robot=RobotSpec(), objects=objects, task=TaskSpec(arm="right", pick="soda",
                                                                 place=(0.62, 0.0, TOP_Z + 0.07)),
                 meta={"named": [named.name]})


def test_a_tall_object_under_a_shelf_board_leaves_no_passage():
    # thermos r 0.035, 0.24 tall, centre x 0.62: top at 0.96 m
    thermos = ObjectSpec("thermos", "cylinder", (0.62, -0.2, TOP_Z + 0.12, 0, 0, 0, 1),
                         (0.035, 0.24))
    (p,) = generator.carry_passages(_shelf_scene(thermos))
    # over: ceiling = min(0.72 + 0.45, 1.14 - max(0.12, 0.112 + 0.03)) = 0.998 m; the capsule's
    # axis must rise to 0.96 + 0.01 (hull on top) + 0.142 = 1.112 m
    assert p["over_m"] == pytest.approx(0.998 - 1.112, abs=1e-4)
    # in front: 0.62 - 0.035 - 0.142 - 0.45 (nearest reach) = -0.007 m
    assert p["front_m"] == pytest.approx(-0.007, abs=1e-4)
    # behind: back panel 0.92 - 0.15 = 0.77 m against 0.62 + 0.035 + 0.15 (hull) + 0.142
    assert p["behind_m"] == pytest.approx(0.77 - 0.947, abs=1e-4)
    assert p["open"] is False and "over" in p["why"]
    with pytest.raises(generator.SynthesisError):  # (and v1 never asks)
        raise generator.LayoutRejected(p["why"])


def test_a_low_object_or_a_table_leaves_a_passage_over_it():
    # a tea box 0.12 tall under the same board: its top at 0.84, the axis must reach 0.992 m
    tea = ObjectSpec("tea", "box", (0.62, -0.2, TOP_Z + 0.06, 0, 0, 0, 1), (0.07, 0.07, 0.12))
    (p,) = generator.carry_passages(_shelf_scene(tea))
    assert p["over_m"] == pytest.approx(0.998 - 0.992, abs=1e-4) and p["open"] is True
    # the thermos on a table: ceiling 0.72 + 0.45 = 1.17 m > 1.112 m
    thermos = ObjectSpec("thermos", "cylinder", (0.62, -0.2, TOP_Z + 0.12, 0, 0, 0, 1),
                         (0.035, 0.24))
    (p,) = generator.carry_passages(_shelf_scene(thermos, shelf=False))
    assert p["over_m"] == pytest.approx(1.17 - 1.112, abs=1e-4) and p["open"] is True
    # in front: a thermos far enough from the robot (x 0.70): 0.70 - 0.035 - 0.142 - 0.45
    far = ObjectSpec("thermos", "cylinder", (0.70, -0.2, TOP_Z + 0.12, 0, 0, 0, 1),
                     (0.035, 0.24))
    (p,) = generator.carry_passages(_shelf_scene(far))
    assert p["front_m"] == pytest.approx(0.073, abs=1e-4) and p["open"] is True


def test_version_2_keeps_named_objects_clear_of_pick_and_place_with_the_hull_growth():
    clear = generator.HAND_CAPSULE_RADIUS_M + generator.D_SAFETY_M
    assert clear == pytest.approx(0.142)
    assert generator.default_params(1).hand_clear_m == 0.14  # v1 as it was
    assert generator.default_params(2).hand_clear_m == pytest.approx(0.142)
    for seed in range(100, 116):  # development seeds
        for attempt in range(6):
            try:
                scene = generator.generate_scene(seed, version=2, attempt=attempt)
                break
            except generator.SynthesisError:
                continue
        else:
            continue
        assert scene.meta["generator_version"] == 2 and scene.meta["attempt"] == attempt
        for task in scene.task.all():
            y_pick = scene.object(task.pick).pose[1]
            for name in scene.meta["named"]:
                obj = scene.object(name)
                if abs(obj.pose[0] - scene.object(task.pick).pose[0]) > 0.03:
                    continue  # the other arm's carry line
                r = (0.5 * np.hypot(*obj.size[:2]) if obj.shape == "box" else obj.size[0])
                grown = r + {"box": 0.05}.get(obj.shape, 0.025)
                assert abs(obj.pose[1] - y_pick) > grown + clear, (seed, name)
                assert abs(obj.pose[1] - task.place[1]) > grown + clear, (seed, name)
        assert all(p["open"] for p in generator.carry_passages(scene)), seed


def test_version_1_is_unchanged_and_versions_are_explicit():
    a = generator.generate_scene(3)
    assert "generator_version" not in a.meta and "attempt" not in a.meta
    with pytest.raises(generator.BadInput, match="version"):
        generator.generate_scene(3, version=3)
    with pytest.raises(generator.BadInput, match="version"):
        operator.generate_with_operator(3, version=0)


@pytest.fixture(scope="module")
def v2_scene():
    scene = operator.generate_with_operator(103, version=2)  # a development seed
    assert scene.failed is None, scene.failed
    return scene


def test_start_posture_check_sees_an_object_at_the_hand(v2_scene):
    found = layout.sweep(v2_scene)
    assert not layout.violations(v2_scene)  # the layout the generator kept passes
    assert min(d for d, _, _ in found["start"].values()) >= 0.05
    # a ball centred on the right hand's start grasp point (home: x 0.50, y -0.30, 0.26 m over
    # the top): the hand is inside it
    scene = copy_scene(v2_scene)
    top = next(o.pose[2] + o.size[2] / 2 for o in scene.objects if o.name in ("table", "shelf"))
    home = operator.home_positions(scene)["right"]
    assert home == pytest.approx([0.50, -0.30, top + 0.26])
    scene.objects.append(ObjectSpec("ball", "sphere", tuple(home) + (0, 0, 0, 1), (0.04,)))
    found = layout.sweep(scene)
    assert found["start"]["ball"][0] < 0.0 and found["path"] == {}
    assert any(v.startswith("start posture") and "ball" in v for v in layout.violations(scene))


def test_careless_sweep_sees_a_distractor_on_the_carry_line_and_a_named_object_early(v2_scene):
    scene = copy_scene(v2_scene)
    task = scene.task
    pick = scene.object(task.pick)
    # an unnamed brick on the careless path's carry, at a reference point of the scripted
    # track halfway between the pick and the place (the grasp frame passes through it)
    y_mid = 0.5 * (pick.pose[1] + task.place[1])
    carry = [w for w in scene.scripted_operator.track(task.arm) if w.gripper == "closed"]
    mid = tuple(min(carry, key=lambda w: abs(w.pose[1] - y_mid)).pose[:3])
    assert abs(mid[1] - y_mid) < 0.02
    scene.objects.append(ObjectSpec("brick", "box", mid + (0, 0, 0, 1), (0.04, 0.04, 0.04)))
    scene.meta["distractors_far"] = list(scene.meta["distractors_far"]) + ["brick"]
    assert "brick" in layout.distractors(scene)
    found = layout.sweep(scene)
    assert found["path"]["brick"][0] < 0.0
    assert any("unnamed brick" in v for v in layout.violations(scene))
    # the named objects stand on the carry line by design: heard at 0.5 s they are far from
    # the still robot then; heard only after the path went through them, they are violations
    assert not any("before it is named" in v for v in layout.violations(v2_scene))
    late = copy_scene(v2_scene)
    late.speech = [SpeechEntry(t=1000.0, text=e.text) for e in late.speech]
    named = late.meta["named"][0]
    assert any("the %s before it is named" % named in v for v in layout.violations(late))


def test_a_seed_no_version_2_layout_passes_says_why():
    impossible = layout.LayoutChecks(start_clearance_m=5.0)  # nothing is 5 m from the robot
    with pytest.raises(generator.SynthesisError, match="no version-2 layout passes in 2"):
        operator.generate_v2(103, attempts=2, checks=impossible)
