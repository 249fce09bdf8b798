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
    from safe_teleop.grounding.synthetic_scene import render_scene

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
            from safe_teleop.grounding.tiny_models import save_tiny_models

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
