"""The command suites: the development set (tests/data/commands/suite.yaml) and the frozen
evaluation set (tests/data/commands/eval.yaml); load one and score a parser on it."""

from pathlib import Path
from typing import Any, Dict, List, Optional

import yaml

from safe_teleop.errors import BadInput
from safe_teleop.parsing.parser import ParserConfig, parse
from safe_teleop_eval import data_dir


def default_path() -> Path:
    """tests/data/commands/suite.yaml of the source checkout (``safe_teleop_eval.data_dir``)."""
    return data_dir() / "commands" / "suite.yaml"


def eval_path() -> Path:
    """tests/data/commands/eval.yaml: the frozen evaluation set (never-seen commands)."""
    return default_path().with_name("eval.yaml")


def development_paths() -> List[Path]:
    """Every development file: suite.yaml and tests/data/commands/dev*.yaml (never eval.yaml)."""
    here = default_path()
    return [here] + sorted(p for p in here.parent.glob("dev*.yaml"))


def merge(paths: List[Path]) -> Dict[str, Any]:
    """Several suites as one: each file's objects (and object sets) become object sets of the
    merged suite, and each case names its own file's set."""
    out: Dict[str, Any] = {"objects": [], "object_sets": {}, "cases": []}
    for i, path in enumerate(paths):
        data = load(path)
        out["object_sets"]["f%d" % i] = list(data.get("objects", []))
        for key, value in (data.get("object_sets") or {}).items():
            out["object_sets"]["f%d:%s" % (i, key)] = list(value)
        for case in data["cases"]:
            case = dict(case)
            own = case.get("objects")
            case["objects"] = "f%d:%s" % (i, own) if own else "f%d" % i
            out["cases"].append(case)
    return out


def case_objects(data: Dict[str, Any], case: Dict[str, Any]) -> List[Any]:
    """The known objects of one case: ``objects`` names an entry of ``object_sets`` (default:
    the file's ``objects``). BadInput for an unknown set name."""
    name = case.get("objects")
    if name is None:
        return list(data.get("objects", []))
    sets = data.get("object_sets") or {}
    if name not in sets:
        raise BadInput("case %r names unknown object set %r" % (case.get("text"), name))
    return list(sets[name])


def load(path: Optional[Path] = None) -> Dict[str, Any]:
    """{objects: [...], cases: [{text, active, last, enable, disable, tags}]}."""
    path = Path(path) if path else default_path()
    if not path.is_file():
        raise BadInput("command suite not found: %s" % path)
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    if not isinstance(data, dict) or not isinstance(data.get("cases"), list):
        raise BadInput("%s: expected a mapping with objects and cases" % path)
    return data


def correct(case: Dict[str, Any], result: Any) -> bool:
    """Exact match of a parse result with a case: enable and disable compared as sets."""
    return (set(result.enable) == set(case["enable"])
            and set(result.disable) == set(case["disable"]))


def evaluate(data: Dict[str, Any], backend: str = "lexicon",
             config: Optional[ParserConfig] = None) -> Dict[str, Any]:
    """Exact-match accuracy (enable and disable compared as sets) and the failures."""
    failures: List[Dict[str, Any]] = []
    seconds: List[float] = []
    answered_by: List[str] = []
    correct_by: Dict[str, int] = {}
    by_tag: Dict[str, List[int]] = {}
    for case in data["cases"]:
        result = parse(case["text"], case_objects(data, case), case.get("active", []),
                       backend=backend, config=config, last=case.get("last", []))
        seconds.append(result.seconds)
        answered_by.append(result.backend)
        correct_by.setdefault(result.backend, 0)
        good = correct(case, result)
        correct_by[result.backend] += int(good)
        for tag in case.get("tags", []):
            by_tag.setdefault(tag, [0, 0])
            by_tag[tag][0] += int(good)
            by_tag[tag][1] += 1
        if not good:
            failures.append({"text": case["text"], "active": case.get("active", []),
                             "expected": {"enable": case["enable"], "disable": case["disable"]},
                             "got": {"enable": result.enable, "disable": result.disable},
                             "backend": result.backend})
    n = len(data["cases"])
    backends: Dict[str, int] = {}
    for name in answered_by:
        backends[name] = backends.get(name, 0) + 1
    return {"cases": n, "answered_by": backends, "correct_by": correct_by,
            "correct": n - len(failures),
            "accuracy": (n - len(failures)) / n if n else 0.0,
            "by_tag": {t: {"correct": c, "cases": k} for t, (c, k) in sorted(by_tag.items())},
            "failures": failures, "seconds": seconds}


#: Scene speech lines are "VERB the PHRASE" with PHRASE an object's name or description.
SCENE_VERBS = (("avoid the ", "enable"), ("stop avoiding the ", "disable"),
               ("remove the ", "disable"))


def scene_intent(text: str, objects: List[Dict[str, Any]]) -> Dict[str, List[str]]:
    """The command a scene's speech line intends, from the scene itself (never from a parser):
    "avoid the <name or description of one scene object>" enables that object, "remove the /
    stop avoiding the ..." disables it. BadInput when the line is not of that form (such a line
    cannot be judged and counts as failed)."""
    said = " ".join(text.lower().split())
    for prefix, intent in SCENE_VERBS:
        if said.startswith(prefix):
            phrase = said[len(prefix):]
            hits = [o["name"] for o in objects
                    if phrase in (str(o["name"]).lower(),
                                  str(o.get("description", "") or "").lower())]
            if len(hits) == 1:
                other = "disable" if intent == "enable" else "enable"
                return {intent: hits, other: []}
    raise BadInput("scene line %r does not name exactly one scene object" % text)
