"""The one tracking metric (sim/evaluation/metrics.py ``away_tracking``) on hand-made samples."""

import pytest

from safe_teleop.sim.evaluation.metrics import RunMetrics, Sample, away_tracking

D_I = 0.15
DT = 0.1


def _run(rows):
    """rows per instant: (ref clearance left, ref clearance right, err left, err right)."""
    m = RunMetrics(obstacles=["box"], named=["box"])
    for i, (cl, cr, el, er) in enumerate(rows):
        m.samples.append(Sample(
            t=i * DT, clearance_m=0.3, nearest="box", named_clearance_m=0.3,
            tracking_error_m={"left": el, "right": er}, positions={},
            references={"left": (0.5, 0.3, 1.0), "right": (0.5, -0.3, 1.0 + i * 0.01)},
            reference_clearance_m={"left": cl, "right": cr}))
    return m


def test_instants_are_those_where_the_reference_is_away_per_arm():
    far, near = 0.3, 0.05
    # the right reference passes near an obstacle at instants 2-4; the left never does
    clear = [(far, far), (far, far), (far, near), (far, near), (far, near), (far, far)]
    with_av = _run([(cl, cr, 0.001, 0.2 if cr < D_I else 0.002) for cl, cr in clear])
    without = _run([(cl, cr, 0.001, 0.001) for cl, cr in clear])
    out = away_tracking(with_av, without, D_I)
    assert out["left"]["instants"] == 6 and out["right"]["instants"] == 3
    assert out["left"]["ratio"] == pytest.approx(1.0)
    # the held-back instants (error 0.2 m) are not counted: the reference was near there
    assert out["right"]["rmse_m"] == pytest.approx(0.002) and out["right"]["ratio"] == 2.0
    assert out["instants"] == 9
    assert out["rmse_m"] == pytest.approx(((6 * 0.001 ** 2 + 3 * 0.002 ** 2) / 9) ** 0.5,
                                          rel=1e-3)


def test_a_property_of_the_reference_not_of_either_run():
    far, near = 0.3, 0.05
    with_av = _run([(far, far, 0.01, 0.01)] * 3)
    without = _run([(far, far, 0.01, 0.01), (far, near, 0.01, 0.01), (far, far, 0.01, 0.01)])
    # where the two runs disagree on the reference's clearance, the instant does not count
    assert away_tracking(with_av, without, D_I)["right"]["instants"] == 2
    # different references at the same instant (another operator): not compared
    without.samples[0].references["right"] = (0.9, 0.0, 0.0)
    assert away_tracking(with_av, without, D_I)["right"]["instants"] == 1


def test_nothing_away_reports_none_not_zero():
    near = 0.01
    out = away_tracking(_run([(near, near, 0.1, 0.1)] * 4), _run([(near, near, 0.0, 0.0)] * 4),
                        D_I)
    assert out["instants"] == 0 and out["ratio"] is None and out["rmse_m"] is None
    # a run without errors of an arm (disengaged) does not count that arm
    a = _run([(0.3, 0.3, 0.001, 0.001)] * 2)
    b = _run([(0.3, 0.3, 0.001, 0.001)] * 2)
    for s in b.samples:
        s.tracking_error_m.pop("left")
    assert away_tracking(a, b, D_I)["left"]["instants"] == 0
