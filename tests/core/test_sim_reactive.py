"""The reactive operator's policy pieces on the real twin (no controller needed): the carry
follows the OBJECT's plan when the hand closed off the grasp point."""

from pathlib import Path

import numpy as np
import pytest

from safe_teleop.sim.scenes.reactive import ReactiveOperator
from safe_teleop.sim.scenes.scene import load_scene
from safe_teleop.sim.twin.robot import Twin

SCENES = Path(__file__).resolve().parents[2] / "catkin_ws/src/safe_teleop/scenes"
SCENE = SCENES / "pick_place_000.yaml"  # one arm, one pick and place


def _closed_off_the_grasp(offset):
    """The operator of SCENE with its hand closed on the picked object, the object placed
    ``offset`` (m, world) away from where the plan has it relative to the hand; returns
    (operator, arm, twin, index of the grasp target, object - hand at the grasp)."""
    scene = load_scene(SCENE)
    op = ReactiveOperator(scene, seed=int(scene.meta["seed"]))
    task = scene.task.all()[0]
    arm = op.arms[task.arm]
    close = next(i for i, (_, act) in enumerate(arm.targets) if act == "close")
    twin = Twin(scene)
    hand, _ = twin.link_pose(op.frames[task.arm])
    planned = arm.targets[close][0] - np.array(scene.object(task.pick).pose[:3])
    obj = np.asarray(hand) - planned + np.asarray(offset, float)
    pose = scene.object(task.pick).pose
    twin.p.resetBasePositionAndOrientation(twin.object_ids[task.pick], list(obj), list(pose[3:]),
                                           physicsClientId=twin.client)
    twin.set_gripper(task.arm, 1.0)
    arm.close_index, arm.index = close, close + 1
    return op, arm, twin, close, obj - np.asarray(hand), task


def test_carry_is_shifted_so_that_the_object_lands_on_its_place():
    offset = np.array([0.012, -0.03, 0.004])
    op, arm, twin, close, obj_in_hand, task = _closed_off_the_grasp(offset)
    with twin:
        assert twin.held[task.arm][0] == task.pick
        before = [p.copy() for p, _ in arm.targets]
        op._shift_carry(arm, 1.0, twin)
    place = next(i for i, (_, act) in enumerate(arm.targets) if act == "open")
    for i, (p, _) in enumerate(arm.targets):
        expected = before[i] - offset if close < i <= place else before[i]
        np.testing.assert_allclose(p, expected, atol=1e-6)
    # the hand at the shifted place puts the object (carried rigidly) exactly on its place
    np.testing.assert_allclose(arm.targets[place][0] + obj_in_hand, task.place, atol=1e-6)
    assert arm.close_index is None and len(arm.carry_shifts) == 1
    assert op.report()["carry_shifts"][task.arm][0]["seen_m"] == pytest.approx(
        float(np.linalg.norm(offset)), abs=1e-4)


def test_carry_shift_is_bounded_and_needs_a_held_object():
    op, arm, twin, close, _, task = _closed_off_the_grasp([0.0, 0.0, 0.09])
    with twin:
        before = [p.copy() for p, _ in arm.targets]
        op._shift_carry(arm, 1.0, twin)
    shift = arm.targets[close + 1][0] - before[close + 1]
    assert np.linalg.norm(shift) == pytest.approx(3 * op.prm.grasp_tol_m, abs=1e-9)
    # nothing attached (the object out of the hand's reach): the plan is kept
    op, arm, twin, close, _, task = _closed_off_the_grasp([0.0, 0.5, 0.0])
    with twin:
        assert task.arm not in twin.held
        before = [p.copy() for p, _ in arm.targets]
        op._shift_carry(arm, 1.0, twin)
    assert all(np.allclose(p, b) for (p, _), b in zip(arm.targets, before))
    assert not arm.carry_shifts and arm.close_index is None
