"""The second development set of the whole-object completion (``meshing.devcases``): a fixed
list, apart from the evaluation set and from the first development set."""

from safe_teleop_eval.meshing import devcases, evalset


def test_dev2_cases_are_fixed_and_apart():
    dev2 = devcases.dev2_cases()
    assert len(dev2) == 56
    assert {c.shape for c in dev2} == set(evalset.EVAL_SHAPES)
    names = [c.name for c in dev2]
    assert len(set(names)) == len(names) and all(n.startswith("dev2/") for n in names)
    others = (evalset.eval_cases() + evalset.dev_cases() + evalset.multiview_cases()
              + evalset.dev_multiview_cases())
    taken = {(c.shape, v) for c in others for v in c.views}
    assert not taken & {(c.shape, v) for c in dev2 for v in c.views}
    assert devcases.dev2_cases() == dev2  # the same list every run
