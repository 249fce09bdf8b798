"""The semantic resolver's limits (threshold and margin, and the out-of-vocabulary margin),
chosen on the development command sets (tests/data/commands/suite.yaml and dev*.yaml) only,
never on the evaluation set; the values in use are ``safe_teleop.parsing.semantic``'s defaults
(test_parsing_semantic.py checks them against these calibrations)."""

from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.parsing.parser import parse
from safe_teleop.parsing.semantic import SemanticResolver
from safe_teleop.parsing.types import known_objects
from safe_teleop_eval.parsing import suite


def _names_only(data: Dict[str, Any]) -> Dict[str, Any]:
    out = dict(data)
    out["objects"] = [o.name for o in known_objects(data.get("objects", []))]
    if data.get("object_sets"):
        out["object_sets"] = {k: [o.name for o in known_objects(v)]
                              for k, v in data["object_sets"].items()}
    return out


def calibrate(data: Dict[str, Any], resolver: Optional[SemanticResolver] = None,
              thresholds: Sequence[float] = tuple(np.round(np.arange(0.30, 0.905, 0.02), 2)),
              margins: Sequence[float] = tuple(np.round(np.arange(0.0, 0.405, 0.02), 2))
              ) -> Dict[str, Any]:
    """Choose (threshold, margin) by the whole parser's exact-match accuracy on a suite (the
    development set), run twice: with the objects as given and with the objects by name only
    (so that description-level phrases need the resolver). Of the best values, the middle
    ones (the median threshold, then the median margin at it), not the edge of the region.
    Returns {threshold, margin, accuracy, cases, cases_with_semantic}."""
    base = resolver or SemanticResolver()
    fixed_good = 0
    probe_cases = []
    variants = [data, _names_only(data)]
    never = base.with_limits(2.0, 2.0)
    for variant in variants:
        for case in variant["cases"]:
            objs = suite.case_objects(variant, case)
            r = parse(case["text"], objs, case.get("active", []), last=case.get("last", []),
                      resolver=never)
            if r.extra.get("semantic"):
                probe_cases.append((variant, case, objs))
            else:
                fixed_good += int(suite.correct(case, r))
    total = sum(len(v["cases"]) for v in variants)
    grid: List[Tuple[float, float, float]] = []
    for t in thresholds:
        for m in margins:
            res = base.with_limits(float(t), float(m))
            good = fixed_good
            for _variant, case, objs in probe_cases:
                r = parse(case["text"], objs, case.get("active", []),
                          last=case.get("last", []), resolver=res)
                good += int(suite.correct(case, r))
            grid.append((good / float(total), float(t), float(m)))
    best = max(g[0] for g in grid)
    ts = sorted({g[1] for g in grid if g[0] >= best - 1e-9})
    t_mid = ts[len(ts) // 2]
    ms = sorted(g[2] for g in grid if g[0] >= best - 1e-9 and g[1] == t_mid)
    return {"threshold": round(t_mid, 2), "margin": round(ms[len(ms) // 2], 2),
            "accuracy": best, "cases": total, "cases_with_semantic": len(probe_cases),
            "best_thresholds": [ts[0], ts[-1]]}


def calibrate_oov(data: Dict[str, Any], resolver: Optional[SemanticResolver] = None,
                  margins: Sequence[float] = tuple(np.round(np.arange(0.0, 0.305, 0.02), 2))
                  ) -> Dict[str, Any]:
    """Choose the out-of-vocabulary margin by the whole parser's exact-match accuracy on
    development data (``suite.merge(suite.development_paths())``: the foreign nouns of the
    multilingual dev sets are its positives, dev_unknown_s5.yaml's unknown objects its
    negatives), with the objects as given and by name only, the threshold and margin held.
    Of the best margins, the median. Returns {oov_margin, accuracy, cases, best_margins}."""
    base = resolver or SemanticResolver()
    variants = [data, _names_only(data)]
    runs = [(case, suite.case_objects(v, case)) for v in variants for case in v["cases"]]
    scores: List[Tuple[float, float]] = []
    for m in margins:
        res = base.with_limits(base.threshold, base.margin, float(m))
        good = sum(int(suite.correct(case, parse(case["text"], objs, case.get("active", []),
                                                 last=case.get("last", []), resolver=res)))
                   for case, objs in runs)
        scores.append((good / float(len(runs)), float(m)))
    best = max(a for a, _ in scores)
    ms = sorted(m for a, m in scores if a >= best - 1e-9)
    return {"oov_margin": round(ms[len(ms) // 2], 2), "accuracy": best, "cases": len(runs),
            "best_margins": [ms[0], ms[-1]]}
