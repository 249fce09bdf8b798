"""``bench pipeline --stage ground``: grounding accuracy on the frozen sets, and time per command.

Accuracy (``eval`` and ``dev``, reported apart; ``ground_cases`` / ``ground_eval``): every
phrase of the frozen evaluation set and of the development set, one command each, on the twin's
rendered head camera (640x480), for the ``pixels`` backend (no weights) and, for diagnosis, the
``oracle`` (the renderer's segmentation: not perception). Per kind of phrase: the fraction
grounded to the right object, grounded WRONG, not found; mask precision / recall / IoU against
the true segmentation; time per command p50 / p99.

Time to ground one command (3 phrases) on a small rendered scene (``grounding.synthetic_scene``,
320x240):

* ``pixels``: the backend without weights, CPU;
* ``oracle``: the simulation backend, CPU;
* ``transformers_tiny_random``: the Grounding DINO + SAM code path on tiny *randomly
  initialised* models built from configs (no download). Plumbing overhead only: NOT a
  real-model figure, and its detections are random;
* ``transformers``: real models, only when ``--ground-detector-model`` (and
  ``--ground-mask-model``) name a local directory or a cached hub id, e.g. on a GPU machine.
"""

import argparse
import importlib.util
import tempfile
import time
from typing import Any, Dict, List

from safe_teleop.benchmarks.stats import percentiles
from safe_teleop.errors import BadInput

PHRASES = ["ketchup", "yellow box", "blue ball"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--ground-repeats", type=int, default=30,
                        help="ground: timed commands per backend (default 30)")
    parser.add_argument("--ground-no-tiny", action="store_true",
                        help="ground: skip the tiny random transformers models")
    parser.add_argument("--ground-detector-model", default=None,
                        help="ground: also time a real Grounding DINO (hub id or directory)")
    parser.add_argument("--ground-mask-model", default="facebook/sam-vit-base",
                        help="ground: SAM for the real-model run (default facebook/sam-vit-base)")
    parser.add_argument("--ground-device", default="auto", choices=("auto", "cpu", "cuda"),
                        help="ground: device of the transformers runs (default auto)")
    parser.add_argument("--ground-sets", default="eval,dev",
                        help="ground: frozen sets to score, comma-separated among eval, dev, "
                             "dev2, dev3, or none (default eval,dev)")
    parser.add_argument("--ground-scenes", type=int, default=0,
                        help="ground: score only the first N scenes of each set (0: all)")
    parser.add_argument("--ground-set-backends", default="pixels,oracle",
                        help="ground: backends scored on the sets (default pixels,oracle)")
    parser.add_argument("--ground-report", default=None,
                        help="ground: write every case's outcome to this JSON file")
    parser.add_argument("--backend", "--ground-backend", dest="ground_backend", default=None,
                        choices=("pixels",),
                        help="ground: time this backend per command (CPU and wall p50 / p99, "
                             "per-stage CPU) on every case of --ground-time-set, side by side "
                             "with --ground-baseline-src when given")
    parser.add_argument("--ground-baseline-src", default=None,
                        help="ground: a directory holding an older safe_teleop package (e.g. "
                             "catkin_ws/src/safe_teleop/src of a `git archive` export): timed "
                             "in the same run, each command alternately on both")
    parser.add_argument("--ground-time-set", default="eval",
                        help="ground: the set whose frames and phrases --backend times "
                             "(eval, dev, dev2, dev3; default eval: time only, not scored)")


def _time_backend(backend: Any, frame: Any, repeats: int) -> Dict[str, Any]:
    from safe_teleop.grounding import ground

    samples: List[float] = []
    detect: List[float] = []
    result = None
    for _ in range(max(1, repeats)):
        t0 = time.perf_counter()
        result = ground(frame.rgb, frame.cloud, PHRASES, backend,
                        segmentation=frame.segmentation, objects=frame.object_table(),
                        min_points=1)
        samples.append((time.perf_counter() - t0) * 1e3)
        detect.append(result.timings["detect"] * 1e3)
    assert result is not None
    out: Dict[str, Any] = {"backend": result.backend, "phrases": len(PHRASES),
                           "image": [int(frame.rgb.shape[1]), int(frame.rgb.shape[0])],
                           "found": [d.phrase for d in result.detections],
                           "not_found": result.not_found, "notes": result.notes,
                           "per_command": percentiles(samples, "ms"),
                           "detect_and_masks": percentiles(detect, "ms")}
    return out


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.grounding import GroundingParams, make_backend
    from safe_teleop_eval.grounding.synthetic_scene import render_scene

    repeats = int(getattr(args, "ground_repeats", 30))
    if repeats < 1:
        raise BadInput("--ground-repeats must be >= 1, got %d" % repeats)
    frame = render_scene()
    out: Dict[str, Any] = {"scene": "grounding.synthetic_scene (pybullet TinyRenderer)"}
    pixels = make_backend(GroundingParams(backend="pixels"))
    out["pixels"] = _time_backend(pixels, frame, repeats)
    out["pixels"]["device"] = "cpu"
    out["pixels"]["note"] = "no learned weights: support plane, segments, descriptions"
    oracle = make_backend(GroundingParams(backend="oracle"), frame.object_table())
    out["oracle"] = _time_backend(oracle, frame, repeats)
    out["oracle"]["device"] = "cpu"
    out["oracle"]["note"] = "simulation oracle: the renderer's segmentation, not perception"

    device = getattr(args, "ground_device", "auto")
    if not getattr(args, "ground_no_tiny", False):
        missing = [m for m in ("torch", "transformers") if importlib.util.find_spec(m) is None]
        if missing:
            out["transformers_tiny_random"] = {
                "skipped": "%s not installed (pip install -r requirements/grounding.txt)"
                           % ", ".join(missing)}
        else:
            from safe_teleop_eval.grounding.tiny_models import save_tiny_models

            with tempfile.TemporaryDirectory() as tmp:
                paths = save_tiny_models(tmp)
                params = GroundingParams(backend="transformers", detector_model=paths["detector"],
                                         mask_model=paths["sam"], device=device,
                                         box_threshold=0.0, text_threshold=0.0, min_points=1)
                backend = make_backend(params)
                res = _time_backend(backend, frame, repeats)
            res.update(device=backend.device, load_seconds=backend.load_seconds,
                       note="tiny randomly initialised models: plumbing overhead only, "
                            "NOT a real-model figure; detections are random")
            out["transformers_tiny_random"] = res
    model = getattr(args, "ground_detector_model", None)
    if model:
        params = GroundingParams(backend="transformers", detector_model=model,
                                 mask_model=args.ground_mask_model, device=device)
        backend = make_backend(params)
        res = _time_backend(backend, frame, repeats)
        res.update(device=backend.device, load_seconds=backend.load_seconds,
                   detector_model=model, mask_model=params.mask_model,
                   note="real models on a rendered (synthetic) scene")
        out["transformers"] = res
    out.update(_score_sets(args))
    if getattr(args, "ground_backend", None):
        out["side_by_side"] = side_by_side(args)
    return out


def _worker(backend: str, package_dir: str) -> Any:
    """A timing worker process (``ground_timing_worker``) importing safe_teleop from
    ``package_dir`` (the folder holding the ``safe_teleop`` package)."""
    import json
    import os
    import subprocess
    import sys

    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([package_dir] + [
        p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ground_timing_worker.py")
    proc = subprocess.Popen([sys.executable, script, backend], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, env=env, universal_newlines=True)
    hello = json.loads(proc.stdout.readline() or "{}")
    if not hello.get("ready"):
        proc.kill()
        raise BadInput("the grounding timing worker for %s did not start" % package_dir)
    return proc, hello["package"]


def side_by_side(args: argparse.Namespace) -> Dict[str, Any]:
    """Time one backend per command on every case of a set (one phrase = one command, the
    set's 640x480 frames), in worker processes: the current package and, with
    ``--ground-baseline-src``, the older one, each command on both in turn (which goes first
    alternates), so both see the same machine load. Reports CPU and wall time per command
    (p50 / p99), the current code's per-stage CPU time, and whether both answered the same
    (detections with their masks and points, phrases not found, notes): a speed-up must not
    change an answer. Times only: no answer is scored against the truth here."""
    import json
    import os
    import shutil

    import numpy as np

    from safe_teleop.benchmarks.ground_eval import _known
    from safe_teleop_eval.grounding import ground_cases

    backend = args.ground_backend
    split = str(getattr(args, "ground_time_set", "eval"))
    data = ground_cases.load_set(split)
    scenes = int(getattr(args, "ground_scenes", 0) or 0)
    entries = data["scenes"][:scenes] if scenes else data["scenes"]
    here = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    versions = [("current", here)]
    base = getattr(args, "ground_baseline_src", None)
    if base:
        if not os.path.isdir(os.path.join(base, "safe_teleop")):
            raise BadInput("--ground-baseline-src %s holds no safe_teleop package" % base)
        versions.append(("baseline", os.path.abspath(base)))
    workers = {name: _worker(backend, path) for name, path in versions}
    cpu: Dict[str, List[float]] = {name: [] for name, _ in versions}
    wall: Dict[str, List[float]] = {name: [] for name, _ in versions}
    stages: Dict[str, List[float]] = {}
    loaded = {name: 0 for name, _ in versions}
    same, n = 0, 0
    load = [os.getloadavg()]
    tmp = tempfile.mkdtemp(prefix="ground_time_")
    scene_names: List[str] = []
    t_start = time.time()
    try:
        by_scene: Dict[str, List[Dict[str, Any]]] = {}
        for case in data["cases"]:
            by_scene.setdefault(case["scene"], []).append(case)
        for k, entry in enumerate(entries):
            frame = ground_cases.render_entry(entry)
            path = os.path.join(tmp, "frame_%04d.npz" % k)   # a new name: workers reload
            np.savez(path, rgb=frame["rgb"], cloud=frame["cloud"])
            for case in by_scene.get(entry["name"], []):
                req = json.dumps({"frame": path, "phrase": case["phrase"],
                                  "objects": _known(entry) if case["kind"] == "name"
                                  else None}) + "\n"
                order = [name for name, _ in versions]
                if n % 2:
                    order.reverse()
                answers = {}
                for name in order:
                    proc = workers[name][0]
                    proc.stdin.write(req)
                    proc.stdin.flush()
                    rep = json.loads(proc.stdout.readline())
                    cpu[name].append(rep["cpu_ms"])
                    wall[name].append(rep["wall_ms"])
                    answers[name] = rep["answer"]
                    loaded[name] = rep["frames_loaded"]
                    if name == "current":
                        for key, value in rep["stages_cpu_ms"].items():
                            stages.setdefault(key, []).append(value)
                n += 1
                same += int(len(versions) == 1 or answers["current"] == answers["baseline"])
            load.append(os.getloadavg())
            os.remove(path)
            scene_names.append(entry["name"])
    finally:
        for proc, _ in workers.values():
            try:
                proc.stdin.write("\n")
                proc.stdin.close()
                proc.wait(timeout=30)
            except Exception:  # a worker that will not stop is killed, never left behind
                proc.kill()
        shutil.rmtree(tmp, ignore_errors=True)
    out: Dict[str, Any] = {
        "backend": backend, "set": split, "commands": n, "phrases_per_command": 1,
        "scenes": len(scene_names),
        "image": [ground_cases.WIDTH, ground_cases.HEIGHT],
        "order": "each command on every version in turn, the first alternating",
        "seconds": round(time.time() - t_start, 1),
        "load_average_1min": {"start": round(load[0][0], 2), "end": round(load[-1][0], 2),
                              "max": round(max(x[0] for x in load), 2)},
        "note": "timed only: answers are compared between versions, never scored"}
    for name, _ in versions:
        out[name] = {"package": workers[name][1], "frames_loaded": loaded[name],
                     "cpu_per_command": percentiles(cpu[name], "ms"),
                     "per_command": percentiles(wall[name], "ms")}
    out["current"]["stages_cpu"] = {k: percentiles(v, "ms") for k, v in stages.items()}
    if len(versions) > 1:
        out["answers_identical"] = {"same": same, "of": n}
    return out


def _score_sets(args: argparse.Namespace) -> Dict[str, Any]:
    """Accuracy on the frozen sets (``ground_eval.evaluate``), per set and backend."""
    import json

    from safe_teleop.benchmarks.ground_eval import evaluate
    from safe_teleop.grounding import GroundingParams, make_backend

    sets = [x.strip() for x in str(getattr(args, "ground_sets", "none")).split(",")
            if x.strip() and x.strip() != "none"]
    backends = [x.strip() for x in str(getattr(args, "ground_set_backends",
                                               "pixels,oracle")).split(",") if x.strip()]
    for name in sets:
        if name not in ("eval", "dev", "dev2", "dev3"):
            raise BadInput("--ground-sets: unknown set %r (eval, dev, dev2, dev3, none)" % name)
    for name in backends:
        if name not in ("pixels", "oracle"):
            raise BadInput("--ground-set-backends: %r cannot be scored (pixels, oracle)" % name)
    scenes = int(getattr(args, "ground_scenes", 0) or 0)
    out: Dict[str, Any] = {}
    report: Dict[str, Any] = {}
    for split in sets:
        out["set_" + split] = {}
        for name in backends:
            res = evaluate(split, make_backend(GroundingParams(backend=name)),
                           scenes=scenes or None)
            report["%s/%s" % (split, name)] = res.pop("rows")
            if name == "oracle":
                res["note"] = "simulation oracle: the renderer's segmentation, not perception"
            out["set_" + split][name] = res
    path = getattr(args, "ground_report", None)
    if path and report:
        with open(path, "w") as handle:
            json.dump(report, handle, indent=1)
    return out
