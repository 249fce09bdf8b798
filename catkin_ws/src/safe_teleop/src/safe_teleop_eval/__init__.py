"""Evaluation and test fixtures of safe_teleop: the frozen evaluation sets and development sets,
their loaders and scorers, and the synthetic scenes and tiny models the tests and benchmarks
build their inputs from.

Only the bench CLI (``safe_teleop.benchmarks``) and the tests import this package; no runtime
module of ``safe_teleop`` (nodes, grounding, meshing, parsing, speech, sim, vr, ...) does
(``tests/core/test_eval_package.py`` checks it).

* ``parsing.suite``: the command suites (development and frozen evaluation sets, tests/data/
  commands), loading and exact-match scoring; ``parsing.calibration``: the semantic resolver's
  threshold and margin chosen on the development set;
* ``grounding.ground_cases`` (+ ``grounding/data/*.json``, the frozen grounding sets),
  ``grounding.synthetic_scene`` (a small rendered pybullet scene), ``grounding.tiny_models``
  (random tiny Grounding DINO + SAM, no download);
* ``meshing.synthetic`` (the virtual depth camera), ``meshing.evalset`` and
  ``meshing.devcases`` (the mesher's evaluation and development cases).
"""

import os
from pathlib import Path
from typing import List

from safe_teleop.errors import BadInput


def data_dir() -> Path:
    """The data sets kept in the source checkout (its ``tests/data``), first match wins:

    1. ``SAFE_TELEOP_TEST_DATA=/path`` (a folder laid out as tests/data);
    2. ``$SAFE_TELEOP_ROOT/tests/data`` (scripts/env.sh sets SAFE_TELEOP_ROOT);
    3. the ``tests/data`` of the checkout that holds the package's share folder
       (``safe_teleop.resources.share_dir()``; a source tree, not an install space).

    BadInput, naming where it looked, when none is there (an install space carries no test
    data: point SAFE_TELEOP_TEST_DATA at a checkout's tests/data).
    """
    looked: List[Path] = []
    override = os.environ.get("SAFE_TELEOP_TEST_DATA")
    if override:
        looked.append(Path(override))
    root = os.environ.get("SAFE_TELEOP_ROOT")
    if root:
        looked.append(Path(root) / "tests" / "data")
    try:
        from safe_teleop import resources

        share = resources.share_dir().resolve()
        looked.extend(folder / "tests" / "data" for folder in share.parents)
    except BadInput:
        pass
    for folder in looked:
        if (folder / "commands").is_dir():
            return folder
    raise BadInput("the test data sets (tests/data of a safe_teleop checkout) are not found: "
                   "looked in %s; set SAFE_TELEOP_TEST_DATA"
                   % ", ".join(str(p) for p in looked[:3]))
