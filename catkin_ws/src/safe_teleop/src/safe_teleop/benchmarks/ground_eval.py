"""Score a grounding backend on a frozen set (``ground_cases``): masks vs truth, right / wrong.

For every case the backend grounds one phrase (one command) in the scene's rendered frame
(twin head camera, 640x480). The object it grounded is the one most of its mask's pixels show
in the true segmentation (``mixed`` when no object holds half of them). A case is

* right: grounded to the expected object, or not grounded when the phrase must not be;
* wrong: grounded to any other object (or at all, when it must not be): the dangerous case;
* not found: not grounded although it has an expected object.

Mask precision / recall / IoU are measured against the expected object's true mask for every
case grounded to it. Time per command is the wall time of ``grounding.ground`` (segmenting
the frame, describing, matching, mask -> points); ``cpu_per_command`` is the process CPU time
of the same calls (less sensitive to other processes on a shared machine).
"""

import time
from typing import Any, Dict, List, Optional

import numpy as np

from safe_teleop.benchmarks.stats import percentiles
from safe_teleop_eval.grounding import ground_cases

PERSON_KINDS = ("colour", "colour_shape", "position")


def _known(entry: Dict[str, Any]) -> List[Dict[str, Any]]:
    """The known-objects table of a scene: name, description and declared shape of each object
    (what the objects file of a lab declares)."""
    return [{"name": o["name"], "description": o.get("description", ""), "shape": o["shape"]}
            for o in entry["objects"] if o["name"] not in ground_cases.FURNITURE]


def evaluate(split: str, backend: Any, scenes: Optional[int] = None) -> Dict[str, Any]:
    """Run ``backend`` (a loaded grounding backend) on the set ``split``; first ``scenes`` scenes
    only when given (smoke tests). Returns the summary and per-kind figures."""
    from safe_teleop.grounding import ground

    data = ground_cases.load_set(split)
    entries = data["scenes"][:scenes] if scenes else data["scenes"]
    by_scene: Dict[str, List[Dict[str, Any]]] = {}
    for case in data["cases"]:
        by_scene.setdefault(case["scene"], []).append(case)
    rows: List[Dict[str, Any]] = []
    times: List[float] = []
    cpu: List[float] = []
    name = getattr(backend, "name", "?")
    for entry in entries:
        frame = ground_cases.render_entry(entry)
        seg = frame["segmentation"]
        inv = {body: obj for obj, body in frame["ids"].items()}
        table = [{"id": body, "name": obj, "description": next(
            (o.get("description", "") for o in entry["objects"] if o["name"] == obj), "")}
            for obj, body in frame["ids"].items()]
        for case in by_scene.get(entry["name"], []):
            kwargs: Dict[str, Any] = {}
            if name == "oracle":
                kwargs = {"segmentation": seg, "objects": table}
            elif case["kind"] == "name":
                kwargs = {"objects": _known(entry)}
            t0, c0 = time.perf_counter(), time.process_time()
            try:
                result = ground(frame["rgb"], frame["cloud"], [case["phrase"]], backend,
                                min_points=10, **kwargs)
                error = ""
            except Exception as exc:  # a case that cannot run counts as failed
                result, error = None, "%s: %s" % (type(exc).__name__, exc)
            times.append((time.perf_counter() - t0) * 1e3)
            cpu.append((time.process_time() - c0) * 1e3)
            row = {"scene": entry["name"], "kind": case["kind"], "phrase": case["phrase"],
                   "expected": case["expected"], "got": None, "outcome": "not_found"}
            if error:
                row.update(outcome="error", error=error)
            elif result.detections:
                det = result.detections[0]
                ids, counts = np.unique(seg[det.mask], return_counts=True)
                k = int(np.argmax(counts))
                got = inv.get(int(ids[k]), "background") if counts[k] >= 0.5 * det.mask.sum() \
                    else "mixed"
                row["got"] = got
                row["outcome"] = "right" if got == case["expected"] else "wrong"
                if case["expected"] is not None:
                    truth = seg == frame["ids"][case["expected"]]
                    inter = float(np.count_nonzero(truth & det.mask))
                    row["precision"] = inter / max(1.0, float(det.mask.sum()))
                    row["recall"] = inter / max(1.0, float(truth.sum()))
                    row["iou"] = inter / max(1.0, float((truth | det.mask).sum()))
            elif case["expected"] is None:
                row["outcome"] = "right"
            if result is not None and result.notes:
                row["note"] = result.notes[0]
            rows.append(row)
    out = summarize(rows, times, split, name)
    out["cpu_per_command"] = percentiles(cpu, "ms")
    return out


def _fractions(rows: List[Dict[str, Any]]) -> Dict[str, Any]:
    n = len(rows)
    out: Dict[str, Any] = {"n": n}
    for outcome in ("right", "wrong", "not_found", "error"):
        out[outcome] = sum(1 for r in rows if r["outcome"] == outcome)
    out["right_fraction"] = out["right"] / float(n) if n else None
    out["wrong_fraction"] = out["wrong"] / float(n) if n else None
    return out


def summarize(rows: List[Dict[str, Any]], times: List[float], split: str,
              backend: str) -> Dict[str, Any]:
    """Figures per kind, person-like together, all together; masks; time per command."""
    kinds = sorted({r["kind"] for r in rows})
    out: Dict[str, Any] = {"split": split, "backend": backend, "cases": len(rows),
                           "scenes": len({r["scene"] for r in rows}),
                           "all": _fractions(rows),
                           "by_kind": {k: _fractions([r for r in rows if r["kind"] == k])
                                       for k in kinds},
                           "person_like": _fractions([r for r in rows
                                                      if r["kind"] in PERSON_KINDS])}
    rel: Dict[str, List[Dict[str, Any]]] = {}
    for r in rows:
        if r["kind"] == "position":
            key = r["phrase"].replace("the ", "").split()[0]
            rel.setdefault(key, []).append(r)
    masks = [r for r in rows if "iou" in r and r["outcome"] == "right"]
    if masks:
        iou = np.array([r["iou"] for r in masks])
        out["masks"] = {"n": len(masks),
                        "precision_mean": float(np.mean([r["precision"] for r in masks])),
                        "recall_mean": float(np.mean([r["recall"] for r in masks])),
                        "iou_mean": float(iou.mean()), "iou_p10": float(np.percentile(iou, 10)),
                        "iou_min": float(iou.min()),
                        "iou_at_least_0.8_fraction": float(np.mean(iou >= 0.8))}
    out["per_command"] = percentiles(times, "ms")
    out["wrong_cases"] = [{k: r.get(k) for k in ("scene", "kind", "phrase", "expected", "got",
                                                 "note")}
                          for r in rows if r["outcome"] in ("wrong", "error")][:60]
    out["rows"] = rows
    return out
