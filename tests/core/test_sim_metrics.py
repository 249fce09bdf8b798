"""The "away from obstacles" tracking definitions (sim/metrics.py) on hand-made samples."""

import pytest

from safe_teleop.sim.core_adapter import capsule_group
from safe_teleop.sim.metrics import (
    RunMetrics,
    Sample,
    away_mask,
    away_mask_per_arm,
    link_group,
    paired_away_tracking,
    paired_away_tracking_per_arm,
)

D_I = 0.15
DT = 0.1


def _constraints(tight_left=0, tight_right=0, in_qp_left=0):
    return {"active_self": 0, "active_obstacle": tight_left + tight_right,
            "obstacle_in_qp": in_qp_left, "tight_left": tight_left, "tight_right": tight_right,
            "tight_body": 0, "obstacle_in_qp_left": in_qp_left, "obstacle_in_qp_right": 0,
            "obstacle_in_qp_body": 0}


def _run(rows):
    """rows: (clearance_left, clearance_right, err_left, err_right, constraints) per instant."""
    m = RunMetrics(obstacles=["box"], named=["box"])
    for i, (cl, cr, el, er, c) in enumerate(rows):
        m.samples.append(Sample(
            t=i * DT, clearance_m=min(cl, cr), nearest="box", named_clearance_m=min(cl, cr),
            tracking_error_m={"left": el, "right": er}, positions={}, references={},
            constraints=c, named_clearance_by_group_m={"left": cl, "right": cr, "body": 0.3}))
    return m


def test_whole_robot_mask_needs_both_runs_away_and_no_tight_constraint_for_settle_s():
    free, near = 0.3, 0.05
    without = _run([(free, free, 0.001, 0.001, None)] * 4 + [(near, free, 0.001, 0.001, None)]
                   + [(free, free, 0.001, 0.001, None)] * 5)
    with_rows = [(free, free, 0.001, 0.001, _constraints())] * 2
    with_rows += [(near, free, 0.2, 0.001, _constraints(tight_left=1))]  # held by a blocker
    with_rows += [(free, free, 0.1, 0.001, _constraints())] * 7  # catching up, away
    with_av = _run(with_rows)
    mask = away_mask(without, with_av, D_I, settle_s=0.0)
    assert mask == [True, True, False, True, False, True, True, True, True, True]
    # 0.25 s after the last tight constraint (t = 0.2 s) only t >= 0.5 s counts
    mask = away_mask(without, with_av, D_I, settle_s=0.25)
    assert mask == [True, True, False, False, False, True, True, True, True, True]
    # a controller report is needed; the last sample borrows the one before it
    with_av.samples[-1].constraints = None
    assert away_mask(without, with_av, D_I, 0.0)[-1]
    with_av.samples[0].constraints = None
    assert not away_mask(without, with_av, D_I, 0.0)[0]


def test_paired_away_tracking_compares_the_same_instants():
    free, near = 0.3, 0.05
    without = _run([(free, free, 0.001, 0.001, None)] * 3)
    with_av = _run([(free, free, 0.002, 0.001, _constraints()),
                    (near, free, 0.5, 0.001, _constraints(tight_left=1)),
                    (free, free, 0.002, 0.001, _constraints())])
    out = paired_away_tracking(without, with_av, D_I, settle_s=0.0)
    assert out["instants"] == 2 and out["samples"] == 4
    assert out["without_m"] == pytest.approx(0.001)
    assert out["with_m"] == pytest.approx((0.5 * (0.002 ** 2 + 0.001 ** 2)) ** 0.5, abs=1e-5)
    assert out["ratio"] == pytest.approx(out["with_m"] / out["without_m"], abs=1e-3)
    empty = paired_away_tracking(without, _run([(near, near, 0.1, 0.1, _constraints())] * 3),
                                 D_I, 0.0)
    assert empty["instants"] == 0 and empty["ratio"] is None and empty["with_m"] is None


def test_per_arm_mask_ignores_the_other_arms_distance_but_not_its_tight_rows():
    free, near = 0.3, 0.05
    without = _run([(near, free, 0.001, 0.001, None)] * 3)
    with_av = _run([(near, free, 0.001, 0.001, _constraints(in_qp_left=1)),
                    (near, free, 0.3, 0.002, _constraints(tight_left=1, in_qp_left=1)),
                    (near, free, 0.3, 0.001, _constraints(in_qp_left=1))])
    assert away_mask(without, with_av, D_I, 0.0) == [False, False, False]
    assert away_mask_per_arm(without, with_av, D_I, 0.0, "left") == [False, False, False]
    # the right arm: away; a tight row on the left arm counts unless local
    assert away_mask_per_arm(without, with_av, D_I, 0.0, "right") == [True, False, True]
    assert away_mask_per_arm(without, with_av, D_I, 0.0, "right", local=True) == [True] * 3
    out = paired_away_tracking_per_arm(without, with_av, D_I, 0.0, local=True)
    assert out["samples"] == 3 and out["with_m"] > out["without_m"]


def test_link_and_capsule_groups():
    assert link_group("arm_left_4_link") == "left"
    assert link_group("hand_right_index_1_link") == "right"
    assert link_group("torso_lift_link") == "body" and link_group("") == "body"
    assert capsule_group("hand_left_safety_box") == "left"
    assert capsule_group("arm_right_6_link") == "right"
    assert capsule_group("torso_lift_link_2") == "body"
    assert capsule_group("obstacle:tea") == "body"
