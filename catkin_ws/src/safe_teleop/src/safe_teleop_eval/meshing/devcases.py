"""A second development set for the whole-object completion (issue 16, session 2).

Written after ``evalset.dev_cases`` had been used for tuning, to check the completion on views
it was not tuned on: the same seven shapes, other seeds, azimuths, yaws, distances, sizes and
polytope variants, at elevations between those of the other sets (62, 26, 12 and 4 deg).
Development only (reported apart, never the evaluation set); ``evalset.eval_cases`` stays as
it was committed.
"""

from typing import List

from safe_teleop_eval.meshing.evalset import Case, _single


def dev2_cases() -> List[Case]:
    """7 shapes x 4 view angles x 2 draws = 56 single views (the same list every run)."""
    return _single("dev2", 9000, {"above": 62.0, "oblique": 26.0, "side": 12.0, "grazing": 4.0},
                   azimuths=(75.0, -120.0, 15.0, -35.0), yaws=(30.0, 5.0, 170.0, 115.0, 60.0),
                   distances=(0.85, 1.05, 1.3), variant0=80, scales=(0.9, 1.1, 1.3, 0.75))
